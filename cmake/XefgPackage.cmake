# Installs the framework library, its headers and a CMake package so that out-of-tree code
# (plugins) can do find_package(xefg) and link xefg::framework.
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)
install(TARGETS xefg_framework xefg_meshfree xefg_enrichment xefg_adaptivity EXPORT xefgTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS xefg_apps xefg_gmsh LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS xefg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# petsc_internal.hpp includes PETSc's headers: internal to the solvers' translation units.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/framework/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/xefg/framework
  FILES_MATCHING PATTERN "*.hpp" PATTERN "petsc_internal.hpp" EXCLUDE)
install(FILES ${PROJECT_BINARY_DIR}/generated/framework/core/abi_version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/xefg/framework/core)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/meshfree/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/xefg/meshfree
  FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/enrichment/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/xefg/enrichment
  FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/adaptivity/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/xefg/adaptivity
  FILES_MATCHING PATTERN "*.hpp")
install(EXPORT xefgTargets NAMESPACE xefg:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/xefg)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/xefgConfig.cmake.in
  ${CMAKE_BINARY_DIR}/xefgConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/xefg)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/xefgConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/xefgConfig.cmake ${CMAKE_BINARY_DIR}/xefgConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/XefgDependencies.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/xefg)
