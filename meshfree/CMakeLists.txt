# Meshfree methods: kernels (shared by EFG and SPH), neighbour search, EFG (MLS, supports,
# nodal integration, BC transformation), later SPH. Depends on the framework only.
file(GLOB XEFG_MESHFREE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(xefg_meshfree SHARED ${XEFG_MESHFREE_SOURCES})
target_link_libraries(xefg_meshfree PUBLIC xefg_framework)
add_library(xefg::meshfree ALIAS xefg_meshfree)
set_target_properties(xefg_meshfree PROPERTIES EXPORT_NAME meshfree)
