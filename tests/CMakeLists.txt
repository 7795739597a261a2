# Test layers: unit (fast, also built with sanitizers in CI), convergence (measured rates
# against exact solutions), regression (reduced quantities of whole runs), plugin (an
# out-of-tree plugin built against the installed package and loaded by the CLI), bench.
find_package(GTest REQUIRED)
include(GoogleTest)

function(xefg_test_layer layer)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(xefg_${layer}_tests ${sources})
  target_link_libraries(xefg_${layer}_tests PRIVATE xefg_framework xefg_apps GTest::gtest_main)
  target_compile_definitions(xefg_${layer}_tests PRIVATE
    XEFG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" XEFG_REFERENCES_DIR="${PROJECT_SOURCE_DIR}/../shared/references")
  gtest_discover_tests(xefg_${layer}_tests TEST_PREFIX "${layer}." PROPERTIES LABELS ${layer}
    DISCOVERY_TIMEOUT 60)
endfunction()

xefg_test_layer(unit)
xefg_test_layer(convergence)
xefg_test_layer(regression)

add_subdirectory(plugin)
if(XEFG_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
