# Meshfree methods: kernels (shared by EFG and SPH), neighbour search, EFG (MLS, supports,
# nodal integration, BC transformation), later SPH. Depends on the framework only.
file(GLOB XEFG_MESHFREE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(xefg_meshfree SHARED ${XEFG_MESHFREE_SOURCES})
# Per-thread scratch (thread_local) in the assembly hot loops: the initial-exec model makes
# each access one %fs-relative load instead of a __tls_get_addr call (the library is loaded at
# start-up or by a process that links it, never by dlopen alone).
target_compile_options(xefg_meshfree PRIVATE -ftls-model=initial-exec)
target_link_libraries(xefg_meshfree PUBLIC xefg_framework)
add_library(xefg::meshfree ALIAS xefg_meshfree)
set_target_properties(xefg_meshfree PROPERTIES EXPORT_NAME meshfree)
xefg_precompile(xefg_meshfree)
