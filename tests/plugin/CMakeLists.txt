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

# Enrichment plugin (step_enrichment.cpp): the family "step", selected by name in a [[crack]] of
# the solid app, passes its patch test (step_crack.toml: a rigid motion of one strip across a
# through crack, which the enriched space contains) to round-off in the relative L2 norm; an
# unknown family name is an input error naming the key (here the --set that changed it), with a suggestion.
set(STEP_PLUGIN ${pbuild}/libxefg_step_enrichment.so)
add_test(NAME plugin.enrichment_patch COMMAND bash -c "$<TARGET_FILE:xefg> --plugin ${STEP_PLUGIN} run \
${CMAKE_CURRENT_SOURCE_DIR}/step_crack.toml --out ${CMAKE_BINARY_DIR}/plugin-out-step --force > /dev/null && \
/usr/bin/python3 -c \"import json; s = json.load(open('${CMAKE_BINARY_DIR}/plugin-out-step/summary.json')); \
e = s['errors']; ok = s['status'] == 'ok' and s['crack']['heaviside_nodes'] > 0 and e['l2_rel'] < 1e-10 \
and e['energy_abs'] < 1e-10; print('step patch', 'ok' if ok else 'FAILED', e['l2_rel'], e['energy_abs'])\"")
set_tests_properties(plugin.enrichment_patch PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "step patch ok")
add_test(NAME plugin.enrichment_listed COMMAND $<TARGET_FILE:xefg> --plugin ${STEP_PLUGIN} list)
set_tests_properties(plugin.enrichment_listed PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "step +one-sided Heaviside")
add_test(NAME plugin.enrichment_unknown COMMAND $<TARGET_FILE:xefg> --plugin ${STEP_PLUGIN} run
  ${CMAKE_CURRENT_SOURCE_DIR}/step_crack.toml --out ${CMAKE_BINARY_DIR}/plugin-out-step-typo --force
  --set "crack[0].enrichments=[\"stpe\"]")
set_tests_properties(plugin.enrichment_unknown PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "key 'crack\\[0\\].enrichments'[^\n]*unknown enrichment family 'stpe'[^\n]*did you mean 'step'")
# The same patch with the built-in Heaviside (the space is the same span): no plugin needed.
add_test(NAME plugin.enrichment_patch_builtin COMMAND bash -c "$<TARGET_FILE:xefg> run \
${CMAKE_CURRENT_SOURCE_DIR}/step_crack.toml --out ${CMAKE_BINARY_DIR}/plugin-out-heaviside --force \
--set 'crack[0].enrichments=[\"heaviside\"]' > /dev/null && /usr/bin/python3 -c \"import json; \
e = json.load(open('${CMAKE_BINARY_DIR}/plugin-out-heaviside/summary.json'))['errors']; \
print('heaviside patch', 'ok' if e['l2_rel'] < 1e-10 and e['energy_abs'] < 1e-10 else 'FAILED', e['l2_rel'])\"")
set_tests_properties(plugin.enrichment_patch_builtin PROPERTIES LABELS plugin PASS_REGULAR_EXPRESSION "heaviside patch ok")
