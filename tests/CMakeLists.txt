# Test layers: unit (fast, also built with sanitizers in CI), convergence (measured rates
# against exact solutions), regression (reduced quantities of whole runs), plugin (an
# out-of-tree plugin built against the installed package and loaded by the CLI), bench.
find_package(GTest REQUIRED)
include(GoogleTest)

# The source folder reaches the tests through one object (support/source_dir.cpp).
set_source_files_properties(support/source_dir.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
  COMPILE_DEFINITIONS XEFG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(xefg_test_layer layer)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/test_petsc_[^/]*\\.cpp$")  # their own binary, below
  if(NOT sources)
    return()
  endif()
  add_executable(xefg_${layer}_tests ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/source_dir.cpp)
  target_link_libraries(xefg_${layer}_tests PRIVATE xefg_framework xefg_apps GTest::gtest_main)
  xefg_runs_with_modules(xefg_${layer}_tests)
  xefg_precompile(xefg_${layer}_tests)
  gtest_discover_tests(xefg_${layer}_tests TEST_PREFIX "${layer}." PROPERTIES LABELS ${layer}
    DISCOVERY_TIMEOUT 60)
endfunction()

xefg_test_layer(unit)
xefg_test_layer(convergence)
xefg_test_layer(regression)

# The PETSc solvers' unit tests (XEFG_PETSC), in a binary of their own that building
# xefg_unit_tests also builds: Open MPI keeps what MPI_Init allocated until exit, some of it in
# components it would dlclose by then (OMPI_MCA_mca_base_component_disable_dlclose=1, set by
# scripts/run_tests.sh for the sanitizer run, keeps them loaded so their frames have names), and
# LeakSanitizer (the sanitizer build) suppresses leaks
# whose stacks pass through Open MPI or hwloc, not PETSc (tests/lsan_mpi.supp) with the slow
# unwinder, which sees those libraries; in this binary only, every other leak still fails.
if(XEFG_PETSC)
  file(GLOB petsc_unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_petsc_*.cpp)
  add_executable(xefg_unit_petsc_tests ${petsc_unit_sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/source_dir.cpp)
  target_link_libraries(xefg_unit_petsc_tests PRIVATE xefg_framework xefg_apps GTest::gtest_main)
  xefg_runs_with_modules(xefg_unit_petsc_tests)
  xefg_precompile(xefg_unit_petsc_tests)
  # DISCOVERY_TIMEOUT before PROPERTIES: after it, it would end the property list (and with it
  # the ENVIRONMENT).
  gtest_discover_tests(xefg_unit_petsc_tests TEST_PREFIX "unit." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_mpi.supp:fast_unwind_on_malloc=0")
  add_dependencies(xefg_unit_tests xefg_unit_petsc_tests)
endif()

add_subdirectory(plugin)
if(XEFG_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Bad scenes through the CLI: each must fail with its message, file:line:column first.
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/scenes/cli)
set(xefg_bad_scenes
  "unknown_key|unknown_key.toml:5:1: unknown key 'nxx' in \\[mesh\\]. did you mean 'nx'\\?"
  "wrong_type|wrong_type.toml:5:5: key 'material.E' must be a number \\(double\\), got string"
  "out_of_range|out_of_range.toml:5:6: key 'material.nu' = 0.7 is out of range .0, 0.5\\)"
  "unknown_method|unknown_method.toml:5:8: unknown method 'fem-q5'. known: efg, fem-q4, fem-q9, fem-t3, fem-t6. did you mean 'fem-q4'\\?"
  "unknown_app|unknown_app.toml:2:7: unknown app 'cantilevr'. known: .*did you mean 'cantilever'\\?"
  "unknown_choice|unknown_choice.toml:3:9: key 'model' = 'plane_stres' is not one of .*did you mean 'plane_stress'\\?"
  "unknown_eos|unknown_eos.toml:8:7: unknown equation of state 'taitt'. known: hjc_compaction, linear, mie_gruneisen, tait. did you mean 'tait'\\?"
  "unknown_sph_form|unknown_sph_form.toml:6:8: key 'sph.form' = 'symetric' is not one of .*did you mean 'symmetric'\\?"
  "sph_strength_contradiction|sph_strength_contradiction.toml:9:12: key 'material\\[0\\].strength' is 'elastic', but shear_modulus must be > 0 for the strength model 'elastic'"
  "malformed|malformed.toml:5:[0-9]+: malformed TOML")
foreach(entry IN LISTS xefg_bad_scenes)
  string(FIND "${entry}" "|" bar)
  string(SUBSTRING "${entry}" 0 ${bar} name)
  math(EXPR rest "${bar} + 1")
  string(SUBSTRING "${entry}" ${rest} -1 regex)
  add_test(NAME scene.bad.${name} COMMAND $<TARGET_FILE:xefg> run ${name}.toml --out ${CMAKE_BINARY_DIR}/bad-out
    WORKING_DIRECTORY ${bad})
  set_tests_properties(scene.bad.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}" LABELS regression)
endforeach()

# Every app's sample scenes are smoke tests; the studies run end to end (csv, rates, chart).
file(GLOB xefg_app_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/*/*.toml)
list(FILTER xefg_app_scenes EXCLUDE REGEX "study[^/]*\\.toml$")
# The regression tests run these (SphScenes) with the same settings: no second run here.
# taylor-green, oscillating-plate: their regression tests run them.
list(FILTER xefg_app_scenes EXCLUDE REGEX "apps/sph/(dam-break|rubber-rings|shear-wave|taylor-green|taylor-bar|taylor-bar-quarter|oscillating-plate)\\.toml$")
# slab-perforation-quarter*: papers/ runs (15-25 min each); cli.impact_slab_reduced runs the HJC
# scene on a reduced slab. spall-1d: cli.impact_spall_plane runs it.
list(FILTER xefg_app_scenes EXCLUDE REGEX "apps/sph/(slab-perforation-quarter[^/]*|spall-1d)\\.toml$")
# impact_fe/slab-perforation-quarter: papers/lsdyna-meshfree-2009/fe_slab.sh runs it (about 1 min at
# 10 mm); cli.impact_fe_reduced runs it on a reduced slab.
list(FILTER xefg_app_scenes EXCLUDE REGEX "apps/impact_fe/slab-perforation-quarter\\.toml$")
# wheel-forging: its full scene is a papers/ run (about 18 min); WheelForging runs it coarse.
list(FILTER xefg_app_scenes EXCLUDE REGEX "apps/forging/wheel-forging\\.toml$")
# A scene's "# smoke-test: --set key=value ..." line shortens its smoke run (a long explicit run
# to a fraction of its end time); the full scene stays a papers/ or bench run.
foreach(scene IN LISTS xefg_app_scenes)
  get_filename_component(app_dir ${scene} DIRECTORY)
  get_filename_component(app ${app_dir} NAME)
  get_filename_component(stem ${scene} NAME_WE)
  file(STRINGS ${scene} smoke REGEX "^# smoke-test: " LIMIT_COUNT 1)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${scene})  # re-read when it changes
  set(smoke_args "")
  if(smoke)
    string(REGEX REPLACE "^# smoke-test: " "" smoke "${smoke}")
    separate_arguments(smoke_args UNIX_COMMAND "${smoke}")
  endif()
  add_test(NAME app.${app}.${stem} COMMAND $<TARGET_FILE:xefg> run ${scene} --out ${CMAKE_BINARY_DIR}/app-out/${app}-${stem}
                                           ${smoke_args})
  set_tests_properties(app.${app}.${stem} PROPERTIES PASS_REGULAR_EXPRESSION "status ok" LABELS regression)
endforeach()
foreach(study study distortion_study)
  add_test(NAME app.cantilever.${study} COMMAND $<TARGET_FILE:xefg> study ${PROJECT_SOURCE_DIR}/apps/cantilever/${study}.toml
    --out ${CMAKE_BINARY_DIR}/app-out/cantilever-${study})
  set_tests_properties(app.cantilever.${study} PROPERTIES LABELS regression
    PASS_REGULAR_EXPRESSION "work_precision.png \\([0-9]+ runs, 0 failed\\)")
endforeach()

add_test(NAME app.griffith.study COMMAND $<TARGET_FILE:xefg> study ${PROJECT_SOURCE_DIR}/apps/griffith/study.toml
  --out ${CMAKE_BINARY_DIR}/app-out/griffith-study)
set_tests_properties(app.griffith.study PROPERTIES LABELS regression
  PASS_REGULAR_EXPRESSION "work_precision.png \\([0-9]+ runs, 0 failed\\)")

# CLI cases (tests/cli/*.sh): exit codes, messages and leftovers of hostile input. Each script
# holds its cases as `  name)` labels of one case statement; every label is a test cli.name.
file(GLOB cli_scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
list(REMOVE_ITEM cli_scripts ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_lib.sh)
foreach(script ${cli_scripts})
  file(STRINGS ${script} labels REGEX "^  [a-z0-9_]+\\)")
  foreach(label ${labels})
    string(REGEX REPLACE "^  ([a-z0-9_]+)\\).*" "\\1" case "${label}")
    add_test(NAME cli.${case} COMMAND bash ${script} $<TARGET_FILE:xefg> ${PROJECT_SOURCE_DIR}
      ${CMAKE_BINARY_DIR}/cli-out ${case})
    set_tests_properties(cli.${case} PROPERTIES LABELS regression PASS_REGULAR_EXPRESSION "^1 passed, 0 failed|\n1 passed, 0 failed"
      SKIP_REGULAR_EXPRESSION "^SKIPPED: ")
  endforeach()
endforeach()

# The include check (scripts/check_includes.py): no folder loop inside framework/ and no include
# that runs upward (framework < meshfree, enrichment, adaptivity < apps < cli).
add_test(NAME scripts.check_includes COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_includes.py
  ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.check_includes PROPERTIES LABELS unit)
