# The framework library: core, mesh, approximations, quadrature, fields, assembly, materials,
# solvers, io, plugins and studies. Shared, so that the CLI and dlopen-ed plugins see one copy
# of the registries. CGAL and VTK are private; CGAL's TUs (the polygon mesher, the Delaunay
# neighbours) are an object library of their own because CGAL imposes -frounding-math on what
# it compiles.
file(GLOB XEFG_FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
set(XEFG_CGAL_SOURCES mesh/polygon_mesher.cpp mesh/delaunay_neighbours.cpp)
foreach(source IN LISTS XEFG_CGAL_SOURCES)
  list(REMOVE_ITEM XEFG_FRAMEWORK_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${source})
endforeach()
# PETSc (XEFG_PETSC): its headers reach only the solvers' translation units, and the registration
# of its entries is built with it; memory_guard and register_framework learn whether it is there.
set(XEFG_PETSC_SOURCES solvers/petsc_solver.cpp solvers/petsc_distributed.cpp solvers/petsc_internal.cpp
                        solvers/petsc_partitioner.cpp plugin/register_petsc_solvers.cpp)
if(NOT XEFG_PETSC)
  foreach(source IN LISTS XEFG_PETSC_SOURCES)
    list(REMOVE_ITEM XEFG_FRAMEWORK_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${source})
  endforeach()
endif()
set(xefg_petsc_isystem)
foreach(dir IN LISTS XEFG_PETSC_PKG_INCLUDE_DIRS)
  list(APPEND xefg_petsc_isystem -isystem ${dir})
endforeach()
set_source_files_properties(solvers/petsc_solver.cpp solvers/petsc_distributed.cpp solvers/petsc_internal.cpp
  solvers/petsc_partitioner.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON COMPILE_OPTIONS "${xefg_petsc_isystem}")
if(XEFG_PETSC)
  set(xefg_have_petsc 1)
else()
  set(xefg_have_petsc 0)
endif()
set_source_files_properties(core/memory_guard.cpp core/parallel.cpp plugin/register_framework.cpp PROPERTIES
  SKIP_PRECOMPILE_HEADERS ON
  COMPILE_DEFINITIONS XEFG_HAVE_PETSC=${xefg_have_petsc})
add_library(xefg_cgal_mesher OBJECT ${XEFG_CGAL_SOURCES})
set_target_properties(xefg_cgal_mesher PROPERTIES UNITY_BUILD OFF)
target_include_directories(xefg_cgal_mesher PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(xefg_cgal_mesher PRIVATE Eigen3::Eigen CGAL::CGAL)

find_library(XEFG_GMP gmp REQUIRED)
find_library(XEFG_MPFR mpfr REQUIRED)
set(XEFG_GMP_LIBRARIES ${XEFG_MPFR} ${XEFG_GMP})

add_library(xefg_framework SHARED ${XEFG_FRAMEWORK_SOURCES} $<TARGET_OBJECTS:xefg_cgal_mesher>)
# Per-thread scratch (thread_local) in the assembly hot loops: the initial-exec model makes
# each access one %fs-relative load instead of a __tls_get_addr call (the library is loaded at
# start-up or by a process that links it, never by dlopen alone).
target_compile_options(xefg_framework PRIVATE -ftls-model=initial-exec)
add_library(xefg::framework ALIAS xefg_framework)
set_target_properties(xefg_framework PROPERTIES OUTPUT_NAME xefg EXPORT_NAME framework)
# The ABI version is a generated header, not a compile definition: a bump then recompiles the
# plugin loader and the checkpoint id only, not every object.
configure_file(core/abi_version.hpp.in ${PROJECT_BINARY_DIR}/generated/framework/core/abi_version.hpp @ONLY)
target_include_directories(xefg_framework PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include/xefg>)
# The scripts folder is an absolute path: only the one file that needs it sees it (outside the
# precompiled header), so the other objects stay identical across checkouts (ccache hits).
set_source_files_properties(study/study.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
  COMPILE_DEFINITIONS XEFG_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
target_link_libraries(xefg_framework
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus Threads::Threads ${CMAKE_DL_LIBS}
  PRIVATE xefg_suitesparse ${XEFG_GMP_LIBRARIES} VTK::CommonCore VTK::CommonDataModel VTK::IOXML
    ${XEFG_MUPARSER_LIBRARY} SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared)
target_include_directories(xefg_framework SYSTEM PRIVATE ${XEFG_MUPARSER_INCLUDE_DIR})
# Gmsh in a module of its own, dlopen-ed by the first gmsh_mesh call (framework/geometry/
# gmsh_module.hpp): a run that does not mesh with Gmsh does not load it. Built next to libxefg.so
# (CMAKE_LIBRARY_OUTPUT_DIRECTORY) and installed beside it; every target that runs xefg depends
# on it (xefg_runs_with_modules).
add_library(xefg_gmsh MODULE geometry/gmsh/gmsh_module.cpp)
target_link_libraries(xefg_gmsh PRIVATE xefg_framework ${XEFG_GMSH_LIBRARY})
target_include_directories(xefg_gmsh SYSTEM PRIVATE ${XEFG_GMSH_INCLUDE_DIR})
function(xefg_runs_with_modules target)
  add_dependencies(${target} xefg_gmsh)
endfunction()
if(XEFG_PETSC)
  # PT-Scotch (PETSc's partitioner): petsc_partitioner.cpp seeds its random generator.
  find_library(XEFG_PTSCOTCH ptscotch REQUIRED)
  find_library(XEFG_SCOTCH scotch REQUIRED)
  target_link_libraries(xefg_framework PRIVATE ${XEFG_PETSC_PKG_LINK_LIBRARIES} ${XEFG_PTSCOTCH} ${XEFG_SCOTCH})
endif()
xefg_precompile(xefg_framework)
