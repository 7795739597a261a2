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

# A domain integration a plugin registers runs in a built-in app, chosen by name in [method]:
# the EFG cantilever with the plugin's Gauss rule of gauss_points + 1 = 4 per direction gives the
# built-in 4-point run's status line, bit for bit, and summary.json names the plugin's rule.
add_test(NAME plugin.domain_integration COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/domain_integration.sh
  $<TARGET_FILE:xefg> ${PLUGIN_PATH} ${PROJECT_SOURCE_DIR}/apps/cantilever/efg.toml
  ${CMAKE_BINARY_DIR}/plugin-out-integration)
set_tests_properties(plugin.domain_integration PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "\nSAME")

# run.json records the --plugin libraries; a restart without them is refused (exit 2), loading
# nothing by itself.
add_test(NAME plugin.restart_needs_the_plugin COMMAND bash -c "$<TARGET_FILE:xefg> --plugin ${PLUGIN_PATH} run \
${CMAKE_CURRENT_SOURCE_DIR}/bar.toml --out ${CMAKE_BINARY_DIR}/plugin-out-restart > /dev/null && \
$<TARGET_FILE:xefg> run --restart ${CMAKE_BINARY_DIR}/plugin-out-restart; echo exit $?")
set_tests_properties(plugin.restart_needs_the_plugin PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "the run used the plugin '[^']*libxefg_plugin_bar.so'; pass --plugin [^ ]*libxefg_plugin_bar.so again[^\n]*\nexit 2")

# --- The stiffened-gas equation of state (example/stiffened_gas_eos.cpp) ---
# A hydrostatic column with the plugin's EOS: the mean pressure at y = 0.25 m over t >= 0.1 s
# against rho0 g (H - y) = 2452.5 Pa within 3 % (the built-in Tait column's tolerance in
# SphScenes.EveryOptionHoldsTheHydrostaticColumn); the script prints PASS only then.
set(STIFFENED_GAS ${pbuild}/libxefg_plugin_stiffened_gas.so)
add_test(NAME plugin.eos_hydrostatic COMMAND bash -c "$<TARGET_FILE:xefg> --plugin ${STIFFENED_GAS} run \
${CMAKE_CURRENT_SOURCE_DIR}/hydrostatic_stiffened_gas.toml --out ${CMAKE_BINARY_DIR}/plugin-out-eos --force && \
grep -q '\"status\": \"ok\"' ${CMAKE_BINARY_DIR}/plugin-out-eos/summary.json && \
awk -F, 'NR == 1 { for (k = 1; k <= NF; ++k) { if ($k == \"t_s\") t = k; if ($k == \"p_y0.25_Pa\") p = k } next } \
$t >= 0.1 { sum += $p; ++n } END { r = sum / n / 2452.5; printf \"stiffened-gas column: mean p %.1f Pa over %d rows, ratio %.4f %s\\n\", \
sum / n, n, r, (n >= 5 && r > 0.97 && r < 1.03) ? \"PASS\" : \"FAIL\" }' ${CMAKE_BINARY_DIR}/plugin-out-eos/probes.csv")
set_tests_properties(plugin.eos_hydrostatic PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "stiffened-gas column: mean p [0-9.]+ Pa over [0-9]+ rows, ratio [0-9.]+ PASS")
# Without the plugin the scene's EOS is unknown: an input error at its line, naming the known ones.
add_test(NAME plugin.eos_needs_the_plugin COMMAND bash -c "$<TARGET_FILE:xefg> run \
${CMAKE_CURRENT_SOURCE_DIR}/hydrostatic_stiffened_gas.toml --out ${CMAKE_BINARY_DIR}/plugin-out-eos-none --force; echo exit $?")
set_tests_properties(plugin.eos_needs_the_plugin PROPERTIES LABELS plugin
  PASS_REGULAR_EXPRESSION "hydrostatic_stiffened_gas.toml:19:7: unknown equation of state 'stiffened-gas'. known: hjc_compaction, linear, mie_gruneisen, tait[^\n]*\n(.*\n)*exit 2")
# xefg describe and xefg list show the plugin's entry (with its key) among the built-ins.
add_test(NAME plugin.eos_described COMMAND $<TARGET_FILE:xefg> --plugin ${STIFFENED_GAS} describe stiffened-gas)
set_tests_properties(plugin.eos_described PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "gamma \\(double, default 4.4")
add_test(NAME plugin.eos_listed COMMAND $<TARGET_FILE:xefg> --plugin ${STIFFENED_GAS} list)
set_tests_properties(plugin.eos_listed PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "equations of state:\n  hjc_compaction [^\n]*\n  linear [^\n]*\n  mie_gruneisen [^\n]*\n  stiffened-gas +stiffened gas [^\n]*\n  tait ")
# The gradient-jump error estimator plugin (example/gradient_jump_estimator.cpp): listed and
# described by name; the adaptive L-shape driven by it (l-shape-gradient-jump.toml, T3,
# Doerfler 0.3) recovers the optimal rate, >= 0.45 in dofs over the last three cycles, fitted by
# adaptive_rate.py from cycles.csv; a meshfree method is refused on the estimator key (exit 2),
# and a misspelt name gets did-you-mean.
set(GRADIENT_JUMP_PLUGIN ${pbuild}/libxefg_plugin_gradient_jump.so)
add_test(NAME plugin.estimator_listed COMMAND $<TARGET_FILE:xefg> --plugin ${GRADIENT_JUMP_PLUGIN} list)
set_tests_properties(plugin.estimator_listed PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "gradient-jump +jumps of the traction")
add_test(NAME plugin.estimator_l_shape_rate COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/adaptive_rate.py
  $<TARGET_FILE:xefg> ${GRADIENT_JUMP_PLUGIN} ${CMAKE_CURRENT_SOURCE_DIR}/l-shape-gradient-jump.toml
  ${CMAKE_BINARY_DIR}/plugin-out-gradient-jump gradient-jump 0.45 3)
set_tests_properties(plugin.estimator_l_shape_rate PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "PASS")
add_test(NAME plugin.estimator_refuses_meshfree COMMAND bash -c "$<TARGET_FILE:xefg> --plugin ${GRADIENT_JUMP_PLUGIN} \
run ${CMAKE_CURRENT_SOURCE_DIR}/l-shape-gradient-jump.toml --out ${CMAKE_BINARY_DIR}/plugin-out-gradient-jump-efg \
--force --set method.type=efg --set bc.method=transformation; echo exit $?")
set_tests_properties(plugin.estimator_refuses_meshfree PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "l-shape-gradient-jump.toml:[0-9]+:[0-9]+: key 'adaptivity.estimator' the gradient-jump indicator[^\n]*method 'efg'[^\n]*\nexit 2")
add_test(NAME plugin.estimator_did_you_mean COMMAND $<TARGET_FILE:xefg> --plugin ${GRADIENT_JUMP_PLUGIN}
  run ${CMAKE_CURRENT_SOURCE_DIR}/l-shape-gradient-jump.toml --out ${CMAKE_BINARY_DIR}/plugin-out-gradient-jump-typo
  --force --set adaptivity.estimator=gradient-jmp)
set_tests_properties(plugin.estimator_did_you_mean PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "key 'estimator': unknown error estimator 'gradient-jmp'; known: gradient-jump, recovery, residual; did you mean 'gradient-jump'\\?")
# The plugin's own key (edge_points) is described and taken with its estimator, and refused
# with another one (a key belongs to the estimator that declares it).
add_test(NAME plugin.estimator_own_key COMMAND bash -c "$<TARGET_FILE:xefg> --plugin ${GRADIENT_JUMP_PLUGIN} \
describe gradient-jump && $<TARGET_FILE:xefg> --plugin ${GRADIENT_JUMP_PLUGIN} run \
${CMAKE_CURRENT_SOURCE_DIR}/l-shape-gradient-jump.toml --out ${CMAKE_BINARY_DIR}/plugin-out-gradient-jump-key --force \
--set adaptivity.edge_points=1 --set adaptivity.max_cycles=2 && $<TARGET_FILE:xefg> --plugin ${GRADIENT_JUMP_PLUGIN} \
run ${CMAKE_CURRENT_SOURCE_DIR}/l-shape-gradient-jump.toml --out ${CMAKE_BINARY_DIR}/plugin-out-gradient-jump-key \
--force --set adaptivity.estimator=recovery --set adaptivity.edge_points=1; echo exit $?")
set_tests_properties(plugin.estimator_own_key PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "edge_points \\(int, default 2, range \\[1, 5\\]\\)[^\n]*\n.*status ok  method fem-t3.*unknown key 'edge_points' in \\[adaptivity\\][^\n]*\n(.*\n)?exit 2")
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

# Open seams of issue 28, the Hencky and step plugins: (a) hencky_material.cpp (an outside law
# without history) in a forging scene: the frictionless ring compression (homogeneous uniaxial
# stress) against its closed form typed in tests/cli/forming_closed_form.py (measured 1.05e-4,
# the penalty's penetration); (b) step_enrichment.cpp's own key `value` in a [[crack.options]]
# table: the patch test with value = 2.5 (the same span), a misspelt key of the family (an input
# error naming the key, with the suggestion), value = 0 (the family's own check, at its key),
# and `xefg describe step` listing the key.
add_test(NAME plugin.hencky_ring_closed_form COMMAND bash -c "grep -Ev '^(yield_stress|hardening) ' \
${PROJECT_SOURCE_DIR}/apps/forging/ring-compression.toml | sed '/^\\[material\\]/a type = \"hencky\"' \
> ${CMAKE_BINARY_DIR}/plugin-hencky-ring.toml && $<TARGET_FILE:xefg> --plugin ${HENCKY_PLUGIN} run \
${CMAKE_BINARY_DIR}/plugin-hencky-ring.toml --out ${CMAKE_BINARY_DIR}/plugin-out-hencky-ring --force \
--set geometry.friction=0 --set geometry.reduction=0.3 --set geometry.penalty_factor=1e4 --set mesh.nr=4 \
--set mesh.nz=3 --set output.vtk=false > /dev/null && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/cli/forming_closed_form.py \
${CMAKE_BINARY_DIR}/plugin-out-hencky-ring/summary.json hencky 200e3 0.3 30 15 10 2e-4")
set_tests_properties(plugin.hencky_ring_closed_form PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "hencky ring: [0-9]+ forces, .* within")
add_test(NAME plugin.enrichment_option_patch COMMAND bash -c "$<TARGET_FILE:xefg> --plugin ${STEP_PLUGIN} run \
${CMAKE_CURRENT_SOURCE_DIR}/step_crack.toml --out ${CMAKE_BINARY_DIR}/plugin-out-step-value --force \
--set 'crack[0].options=[{family = \"step\", value = 2.5}]' > /dev/null && /usr/bin/python3 -c \"import json; \
s = json.load(open('${CMAKE_BINARY_DIR}/plugin-out-step-value/summary.json')); e = s['errors']; \
ok = s['status'] == 'ok' and s['crack']['heaviside_nodes'] > 0 and e['l2_rel'] < 1e-10 and e['energy_abs'] < 1e-10; \
print('step value patch', 'ok' if ok else 'FAILED', e['l2_rel'], e['energy_abs'])\"")
set_tests_properties(plugin.enrichment_option_patch PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "step value patch ok")
add_test(NAME plugin.enrichment_option_typo COMMAND bash -c "$<TARGET_FILE:xefg> --plugin ${STEP_PLUGIN} run \
${CMAKE_CURRENT_SOURCE_DIR}/step_crack.toml --out ${CMAKE_BINARY_DIR}/plugin-out-step-typo2 --force \
--set 'crack[0].options=[{family = \"step\", valeu = 2.5}]'; echo exit $?")
set_tests_properties(plugin.enrichment_option_typo PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "unknown key 'valeu' in \\[crack\\[0\\]\\.options\\[0\\]\\][^\n]*did you mean 'value'(.*\n)*exit 2")
add_test(NAME plugin.enrichment_option_zero COMMAND bash -c "$<TARGET_FILE:xefg> --plugin ${STEP_PLUGIN} run \
${CMAKE_CURRENT_SOURCE_DIR}/step_crack.toml --out ${CMAKE_BINARY_DIR}/plugin-out-step-zero --force \
--set 'crack[0].options=[{family = \"step\", value = 0.0}]'; echo exit $?")
set_tests_properties(plugin.enrichment_option_zero PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "key 'crack\\[0\\]\\.options\\[0\\]\\.value' must not be 0(.*\n)*exit 2")
add_test(NAME plugin.enrichment_option_described COMMAND $<TARGET_FILE:xefg> --plugin ${STEP_PLUGIN} describe step)
set_tests_properties(plugin.enrichment_option_described PROPERTIES FIXTURES_REQUIRED plugin_built LABELS plugin
  PASS_REGULAR_EXPRESSION "value \\(double, default 1")
