# Plugin tests: install xefg into a scratch prefix, build tests/plugin/example against the
# installed package with find_package(xefg), load it with `xefg --plugin` and run its app;
# then the loader's three failure cases (missing file, no entry point, wrong ABI).
set(prefix ${CMAKE_BINARY_DIR}/plugin-prefix)
set(pbuild ${CMAKE_BINARY_DIR}/plugin-build)
set(PLUGIN_PATH ${pbuild}/libxefg_plugin_bar.so)
add_test(NAME plugin.install COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${prefix})
add_test(NAME plugin.configure COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/example -B ${pbuild}
  -G ${CMAKE_GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
add_test(NAME plugin.build COMMAND ${CMAKE_COMMAND} --build ${pbuild})
set_tests_properties(plugin.install PROPERTIES FIXTURES_SETUP plugin_installed LABELS plugin)
set_tests_properties(plugin.configure PROPERTIES FIXTURES_REQUIRED plugin_installed FIXTURES_SETUP plugin_configured LABELS plugin)
set_tests_properties(plugin.build PROPERTIES FIXTURES_REQUIRED plugin_configured FIXTURES_SETUP plugin_built LABELS plugin)

add_test(NAME plugin.load_and_run COMMAND $<TARGET_FILE:xefg> --plugin ${pbuild}/libxefg_plugin_bar.so
  run ${CMAKE_CURRENT_SOURCE_DIR}/bar.toml --out ${CMAKE_BINARY_DIR}/plugin-out)
set_tests_properties(plugin.load_and_run PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "status ok  method fem-q4  dofs [0-9]+  tip_rel [0-9.]+e-1[0-9]")
add_test(NAME plugin.listed COMMAND $<TARGET_FILE:xefg> --plugin ${pbuild}/libxefg_plugin_bar.so list)
set_tests_properties(plugin.listed PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "plugin-bar +bar under axial tension")
add_test(NAME plugin.missing_file COMMAND $<TARGET_FILE:xefg> --plugin ${pbuild}/does_not_exist.so list)
set_tests_properties(plugin.missing_file PROPERTIES LABELS plugin PASS_REGULAR_EXPRESSION "no such file")
add_test(NAME plugin.no_entry_point COMMAND $<TARGET_FILE:xefg> --plugin ${pbuild}/libnot_a_plugin.so list)
set_tests_properties(plugin.no_entry_point PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "has no entry point 'xefg_plugin_[a-z_]+'")
add_test(NAME plugin.wrong_abi COMMAND $<TARGET_FILE:xefg> --plugin ${pbuild}/libwrong_abi_plugin.so list)
set_tests_properties(plugin.wrong_abi PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "built for xefg plugin ABI 99, this xefg has ABI ${XEFG_PLUGIN_ABI_VERSION}")

# A scene that names its plugin (plugins = [...]) is refused without --plugin, naming the key
# and the option (a scene never loads code), and runs with it.
add_test(NAME plugin.scene_key COMMAND $<TARGET_FILE:xefg> run ${CMAKE_CURRENT_SOURCE_DIR}/bar_with_plugin_key.toml
  --out ${CMAKE_BINARY_DIR}/plugin-out-scene)
set_tests_properties(plugin.scene_key PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "bar_with_plugin_key.toml:4:[0-9]+: key 'plugins' names the plugin 'libxefg_plugin_bar.so', which is not loaded: pass --plugin")
add_test(NAME plugin.scene_key_with_plugin COMMAND $<TARGET_FILE:xefg> --plugin ${pbuild}/libxefg_plugin_bar.so
  run ${CMAKE_CURRENT_SOURCE_DIR}/bar_with_plugin_key.toml --out ${CMAKE_BINARY_DIR}/plugin-out-twice)
set_tests_properties(plugin.scene_key_with_plugin PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "status ok  method fem-q4")

# The plugin app uses the installed scene sections and run path, so every registered method and
# BC method reaches it: EFG with Lagrange multipliers here.
add_test(NAME plugin.any_method COMMAND $<TARGET_FILE:xefg> --plugin ${pbuild}/libxefg_plugin_bar.so
  run ${CMAKE_CURRENT_SOURCE_DIR}/bar.toml --out ${CMAKE_BINARY_DIR}/plugin-out-efg --set method.type=efg
  --set bc.method=lagrange)
set_tests_properties(plugin.any_method PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "status ok  method efg  dofs [0-9]+  tip_rel [0-9.]+e-0[4-9]")

# A solver a plugin registers runs in a built-in app, chosen by name in [solver].
add_test(NAME plugin.solver COMMAND bash -c "$<TARGET_FILE:xefg> --plugin ${pbuild}/libxefg_plugin_bar.so run \
${PROJECT_SOURCE_DIR}/apps/cantilever/fem-q4.toml --out ${CMAKE_BINARY_DIR}/plugin-out-solver \
--set solver.type=plugin-umfpack && grep '\"solver\": \"plugin-umfpack\"' ${CMAKE_BINARY_DIR}/plugin-out-solver/summary.json")
set_tests_properties(plugin.solver PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "\"solver\": \"plugin-umfpack\"")

# An essential-BC method a plugin registers runs in a built-in app, chosen by name in [bc]; its
# reactions balance the load like the built-in Nitsche's.
add_test(NAME plugin.bc_method COMMAND bash -c "$<TARGET_FILE:xefg> --plugin ${pbuild}/libxefg_plugin_bar.so run \
${PROJECT_SOURCE_DIR}/apps/cantilever/efg.toml --out ${CMAKE_BINARY_DIR}/plugin-out-bc --force \
--set bc.method=plugin-nitsche && grep -q '\"status\": \"ok\"' ${CMAKE_BINARY_DIR}/plugin-out-bc/summary.json \
&& grep '\"bc_method\"' ${CMAKE_BINARY_DIR}/plugin-out-bc/summary.json")
set_tests_properties(plugin.bc_method PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "\"bc_method\": \"plugin-nitsche\"")

# run.json records the --plugin libraries; a restart without them is refused (exit 2), loading
# nothing by itself.
add_test(NAME plugin.restart_needs_the_plugin COMMAND bash -c "$<TARGET_FILE:xefg> --plugin ${PLUGIN_PATH} run \
${CMAKE_CURRENT_SOURCE_DIR}/bar.toml --out ${CMAKE_BINARY_DIR}/plugin-out-restart > /dev/null && \
$<TARGET_FILE:xefg> run --restart ${CMAKE_BINARY_DIR}/plugin-out-restart; echo exit $?")
set_tests_properties(plugin.restart_needs_the_plugin PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "the run used the plugin '[^']*libxefg_plugin_bar.so'; pass --plugin [^ ]*libxefg_plugin_bar.so again[^\n]*\nexit 2")

# The finite-strain material plugin (example/hencky_material.cpp, Hencky elasticity) through the
# built-in material-point app: (a) uniaxial stress and uniaxial strain of a homogeneous block to
# half its length against the closed forms typed in tests/cli/finite_strain_closed_form.py;
# (b) its dual tangent against central differences of its stress (below 1e-6).
set(HENCKY_PLUGIN ${pbuild}/libxefg_hencky_material.so)
set(material_point_scene ${PROJECT_SOURCE_DIR}/apps/material_point/neo-hookean-compression.toml)
foreach(mode uniaxial_stress uniaxial_strain)
  add_test(NAME plugin.hencky_${mode}_closed_form COMMAND bash -c "$<TARGET_FILE:xefg> --plugin ${HENCKY_PLUGIN} run \
${material_point_scene} --out ${CMAKE_BINARY_DIR}/plugin-out-hencky-${mode} --force --set material.type=hencky \
--set loading.mode=${mode} --set loading.steps=20 && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/cli/finite_strain_closed_form.py \
${CMAKE_BINARY_DIR}/plugin-out-hencky-${mode}/summary.json hencky ${mode} 200e3 0.3")
  set_tests_properties(plugin.hencky_${mode}_closed_form PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
    PASS_REGULAR_EXPRESSION "hencky ${mode}: 20 states, closed-form max relative error [0-9.e+-]+ within 1e-09")
endforeach()
add_test(NAME plugin.hencky_tangent COMMAND $<TARGET_FILE:xefg> --plugin ${HENCKY_PLUGIN} run ${material_point_scene}
  --out ${CMAKE_BINARY_DIR}/plugin-out-hencky-tangent --force --set material.type=hencky --set loading.mode=uniaxial_stress)
set_tests_properties(plugin.hencky_tangent PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "status ok  tangent_fd_deviation [0-9.]+e-(0[7-9]|[1-9][0-9])")
