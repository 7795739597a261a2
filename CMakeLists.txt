# xefg: partition-of-unity methods (FEM, EFG, SPH, X-FEM) on one field/integration core.
cmake_minimum_required(VERSION 3.20)
project(xefg VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Plugin ABI: bumped whenever a plugin built against older headers would break (see
# framework/plugin/plugin_loader.hpp).
set(XEFG_PLUGIN_ABI_VERSION 16)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")

option(XEFG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(XEFG_BUILD_TESTS "Build the test suite" ON)
option(XEFG_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# Parsing Eigen, nlohmann/json and the standard headers costs about 2.5 s per translation unit
# (measured, -O3 and the sanitizer build alike); one precompiled header per target saves most
# of it on two cores. The CGAL object libraries (their own -frounding-math) do without.
option(XEFG_PRECOMPILED_HEADERS "Precompile the common heavy headers once per target" ON)
function(xefg_precompile target)
  if(XEFG_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE <Eigen/Dense> <Eigen/SparseCore> <nlohmann/json.hpp> <algorithm>
      <filesystem> <functional> <map> <memory> <string> <vector>)
  endif()
endfunction()

# Unity builds of the five libraries: batches of 8 sources compiled as one translation unit, so
# the headers and the shared template instantiations (Eigen's) are compiled once per batch, not
# once per file (measured, cold ASan build: the framework's objects 379 s of CPU against 672 s);
# a cold build on two cores is the bulk of CI. Off for an edit-compile loop (one changed file
# recompiles its batch). A library's sources keep their file-local names unique across it; the
# CGAL object libraries (their own -frounding-math), the tests and the CLI build file by file.
option(XEFG_UNITY_BUILD "Compile the libraries' sources in batches (faster cold builds)" ON)

# -Wno-psabi: GCC notes that a function returning a 4-double pack "changes the ABI" without AVX;
# the wide-pack code (framework/core/simd.hpp, the kernels' pack overloads) is always inlined
# into run_wide's AVX2 code and never called across a boundary, so the note concerns calls that
# cannot happen. It showed or not with how the unity build batched the sources that meet it.
add_compile_options(-Wall -Wextra -Wpedantic -Wno-psabi)
if(XEFG_SANITIZE)
  # Four UBSan checks made the Eigen-heavy MLS and SPH kernels take 180-250 s each to compile at
  # -O1 (79 s without them, the same as ASan alone; dropping any one or two of them saves
  # little): alignment, null and object-size, which ASan's shadow memory and SEGV reports cover
  # for this code, and vptr. The other UBSan checks (overflow, shift, bounds, float casts,
  # return, enum/bool values, division, pointer overflow) stay on.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=alignment,null,object-size,vptr
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(XefgDependencies)

add_subdirectory(framework)
add_subdirectory(meshfree)
add_subdirectory(enrichment)
add_subdirectory(adaptivity)
add_subdirectory(apps)
add_subdirectory(cli)
if(XEFG_UNITY_BUILD)
  set_target_properties(xefg_framework xefg_meshfree xefg_enrichment xefg_adaptivity xefg_apps
                        PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
endif()
if(XEFG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(XefgPackage)
