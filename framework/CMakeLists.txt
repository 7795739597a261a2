# The framework library: core, mesh, approximations, quadrature, fields, assembly, materials,
# solvers, io, plugins and studies. Shared, so that the CLI and dlopen-ed plugins see one copy
# of the registries. CGAL and VTK are private and included by a few .cpp files only.
file(GLOB XEFG_FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(xefg_framework SHARED ${XEFG_FRAMEWORK_SOURCES})
add_library(xefg::framework ALIAS xefg_framework)
set_target_properties(xefg_framework PROPERTIES OUTPUT_NAME xefg EXPORT_NAME framework)
target_include_directories(xefg_framework PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/xefg>)
target_compile_definitions(xefg_framework PUBLIC XEFG_ABI_VERSION=1)
target_link_libraries(xefg_framework
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus Threads::Threads ${CMAKE_DL_LIBS}
  PRIVATE xefg_suitesparse CGAL::CGAL VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_compile_definitions(xefg_framework PRIVATE XEFG_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
