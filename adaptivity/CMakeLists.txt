# Adaptivity: error estimators, marking, and the refinement of node sets and meshes (H by
# bisection or node insertion, R by relocation) and the MLS transfer of point data between
# discretisations. Depends on the framework and meshfree (the transfer's MLS fit).
file(GLOB XEFG_ADAPTIVITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(xefg_adaptivity SHARED ${XEFG_ADAPTIVITY_SOURCES})
target_link_libraries(xefg_adaptivity PUBLIC xefg_framework xefg_meshfree PRIVATE xefg_suitesparse)
add_library(xefg::adaptivity ALIAS xefg_adaptivity)
set_target_properties(xefg_adaptivity PROPERTIES EXPORT_NAME adaptivity)
xefg_precompile(xefg_adaptivity)
