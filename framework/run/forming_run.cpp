#include "framework/run/forming_run.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>

#include "framework/assembly/cell_visitor.hpp"
#include "framework/core/error.hpp"
#include "framework/core/timer.hpp"
#include "framework/field/field_output.hpp"
#include "framework/io/csv_writer.hpp"
#include "framework/io/vtk_output.hpp"
#include "framework/run/forming_checkpoint.hpp"

namespace xefg {

namespace {

/// Linear interpolation of y(x) on increasing x; NaN outside the range.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.empty() || at < x.front() - 1e-12 || at > x.back() + 1e-12) return std::numeric_limits<double>::quiet_NaN();
  const auto it = std::lower_bound(x.begin(), x.end(), at - 1e-12);
  const std::size_t i = static_cast<std::size_t>(it - x.begin());
  if (i == 0) return y.front();
  if (i >= x.size()) return y.back();
  const double s = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + s * (y[i] - y[i - 1]);
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

/// Σ_q w_q of a per-point quantity of the committed history (measure included).
template <class F>
double integrate_history(const FormingDiscretisation& s, const FiniteStrainSolid<2>& solid, F&& f) {
  double total = 0.0;
  const QuadratureState& state = s.solver->state(0);
  for_each_cell_context<2>(*s.scheme, *s.approximation, *s.dofs, s.solver->u(), &state, [&](const CellContext<2>& ctx) {
    for (int q = 0; q < ctx.pv.n_points(); ++q)
      total += ctx.pv.JxW(q) * measure_factor(solid.model(), ctx.pv.x(q)[0]) *
               f(ctx.history.data() + static_cast<std::size_t>(q * solid.state_size()));
  });
  return total;
}

/// The run's record so far: what force.csv, the .pvd series and the summary show, and what a
/// checkpoint carries to a restart (counters over the whole run).
struct FormingRecord {
  std::vector<std::vector<double>> rows;  ///< force.csv's rows (exact, for a checkpoint)
  std::vector<std::pair<double, std::string>> pvd_entries;
  nlohmann::json remaps = nlohmann::json::array(), snapshots = nlohmann::json::array();
  std::vector<std::vector<double>> residual_histories;
  /// Per converged Newton step: its linear solves (the times of each stage, the Krylov
  /// iterations, what the solver set up) and the solver objects made for it.
  nlohmann::json linear_solves = nlohmann::json::array();
  std::vector<double> strokes{0.0}, forces{0.0};
  double assembly = 0.0, contact = 0.0, solve = 0.0, output = 0.0, bc = 0.0;
  double max_kinetic_ratio = 0.0;  ///< explicit dynamics: E_kin / E_int past 10 % of the stroke
  int global_step = 0, iterations = 0, cutbacks = 0, steps_since_remap = 0, last_vtu = -1;
};

std::vector<std::string> force_columns(const FormingSpec& spec) {
  std::vector<std::string> columns{"step", "time", "stroke", "force"};
  for (const auto& n : spec.motion_names) columns.push_back("force_" + n);
  for (const auto& t : spec.tools) columns.push_back("force_" + t.tool->name());
  columns.insert(columns.end(), {"iterations", "cutbacks", "max_radius", "min_radius", "n_nodes",
                                 "min_boundary_spacing", "max_boundary_spacing", "max_spacing", "mean_spacing"});
  if (spec.driving.explicit_dynamics)
    columns.insert(columns.end(), {"kinetic_energy", "internal_energy", "external_work"});
  return columns;
}

/// The state the stages of a forming run pass on: the physics, the current discretisation, the
/// record, the outputs and the stepping.
struct FormingRun {
  FormingRun(const FormingSpec& s, const std::filesystem::path& out)
      : spec(s), physics(s), out_dir(out), write(!out.empty()), table(force_columns(s)) {}
  const FormingSpec& spec;
  FormingPhysics physics;
  std::filesystem::path out_dir;
  bool write;
  FormingDiscretisation body;
  FormingRecord record;
  CsvTable table;
  std::unique_ptr<PvdSeries> pvd;
  std::vector<Vec<2>> probe_positions;  ///< material points, in the current reference
  StepControl steps;
  std::vector<double> snapshot_times;
  double t_end = 0.0;
  double planned_step = 0.0;  ///< the step size the stepping tries next
  bool halted = false;        ///< stopped at max_steps
  LoadStepReport total;
  double setup_seconds = 0.0;
};

void check_forming_spec(const FormingSpec& spec, bool write, const FormingRediscretisation& rediscretise) {
  if (!spec.method.make_2d || !spec.method.make_scheme_2d)
    throw InputError("method '" + spec.method.name + "' has no 2D form");
  if (spec.motion_names.size() != spec.motions.size()) throw Error("run_forming: one name per motion");
  if (spec.remap.active() && !(spec.remap.spacing > 0.0))
    throw InputError("re-discretisation needs a positive target spacing");
  if (spec.remap.active() && !rediscretise) throw Error("run_forming: re-discretisation needs its function");
  if (spec.driving.explicit_dynamics && !(spec.driving.options.seconds_per_load_time > 0.0))
    throw InputError("dynamics.duration must be positive for the explicit driver (this app has no punch speed)");
  if (spec.restart && !write) throw Error("run_forming: a restart needs the run folder");
}

/// The discretisation of the initial mesh, or the checkpoint's with the solver's state; the
/// probes' material points. An explicit run checks its step count first.
void set_up_body(FormingRun& run, const Mesh<2>& initial_mesh, FormingCheckpoint& saved) {
  const FormingSpec& spec = run.spec;
  run.body = spec.restart ? make_forming_discretisation(std::move(saved.mesh), run.physics, saved.t_ref)
                          : make_forming_discretisation(initial_mesh, run.physics, 0.0);
  if (spec.restart) {
    try {
      run.body.solver->restore(saved.solver);
    } catch (const InputError& e) {  // the solver knows what does not fit, the run which file
      throw InputError(std::string(e.what()) + " (" + (run.out_dir / "checkpoint.bin").string() +
                       ": a checkpoint of another scene or app)");
    }
  }
  if (run.body.dynamics && !spec.restart) {
    const ExplicitDynamicsOptions& o = spec.driving.options;
    check_explicit_step_count(
        spec.steps.end_time * o.seconds_per_load_time,
        o.integrator.fixed_step > 0.0 ? o.integrator.fixed_step : run.body.dynamics->stable_step(), "dynamics.duration",
        "shorten dynamics.duration, raise dynamics.mass_scaling or use driver = \"implicit\"");
  }
}

void set_up_probes(FormingRun& run, const FormingCheckpoint& saved) {
  for (const auto& p : run.spec.probes) run.probe_positions.push_back(p.second);
  if (run.spec.restart) {
    if (saved.probes.size() != run.probe_positions.size()) throw InputError("restart: the checkpoint has other probes");
    run.probe_positions = saved.probes;
  }
}

/// The cell data of the deformed body on a mesh whose cells are the integration cells: the
/// cell means of ε_p, the von Mises stress and the pressure.
void add_stress_cell_data(const FormingRun& run, VtkGrid& grid) {
  const FormingDiscretisation& body = run.body;
  VtkDataArray ep{"equivalent_plastic_strain", 1, {}}, vm{"von_mises", 1, {}}, p{"pressure", 1, {}};
  const QuadratureState& state = body.solver->state(0);
  const PlasticStrainOf plastic_strain(*run.spec.material);
  std::vector<Mat<3>> sigma;
  for_each_cell_context<2>(
      *body.scheme, *body.approximation, *body.dofs, body.solver->u(), &state, [&](const CellContext<2>& ctx) {
        run.physics.solid.cauchy_stress(ctx, sigma);
        double e = 0.0, v = 0.0, pr = 0.0;
        const Index n = state.n_points(ctx.cell);
        for (Index q = 0; q < n; ++q) {
          e += plastic_strain(ctx.history.data() + static_cast<std::size_t>(q * run.physics.solid.state_size()));
          const Mat<3>& s = sigma[static_cast<std::size_t>(q)];
          const double mean = s.trace() / 3.0;
          v += von_mises<double>(Mat<3>(s - mean * Mat<3>::Identity()));
          pr -= mean;
        }
        ep.values.push_back(e / n), vm.values.push_back(v / n), p.values.push_back(pr / n);
      });
  grid.cell_data.push_back(std::move(ep));
  grid.cell_data.push_back(std::move(vm));
  grid.cell_data.push_back(std::move(p));
}

/// forming_<step>.vtu of the deformed body, added to the .pvd series (when there is one).
void write_frame(FormingRun& run) {
  if (!run.pvd) return;
  const FormingDiscretisation& body = run.body;
  VtkGrid grid = mesh_grid(*body.mesh);
  const auto x = body.node_positions();
  VtkDataArray disp{"displacement_since_remap", 3, {}};
  for (Index i = 0; i < body.mesh->n_nodes(); ++i) {
    auto& p = grid.points[static_cast<std::size_t>(i)];
    const Vec<2> d = x[static_cast<std::size_t>(i)] - body.mesh->nodes[static_cast<std::size_t>(i)];
    p[0] += d[0], p[1] += d[1];
    disp.values.insert(disp.values.end(), {d[0], d[1], 0.0});
  }
  grid.point_data.push_back(std::move(disp));
  if (body.scheme->n_cells() == body.mesh->n_cells()) add_stress_cell_data(run, grid);
  const auto file = run.out_dir / ("forming_" + std::to_string(run.record.global_step) + ".vtu");
  write_vtu(file, grid);
  const double stroke = run.spec.stroke(body.solver->time());
  run.pvd->add(stroke, file);
  run.pvd->write();
  run.record.pvd_entries.emplace_back(stroke, file.string());
}

/// A restart's record up to its checkpoint (the table and the .pvd series refilled from it).
void restore_record(FormingRun& run, const FormingCheckpoint& saved) {
  FormingRecord& r = run.record;
  const nlohmann::json& rec = saved.record;
  r.global_step = static_cast<int>(saved.step), r.steps_since_remap = static_cast<int>(saved.steps_since_remap);
  r.last_vtu = static_cast<int>(saved.last_vtu), r.iterations = static_cast<int>(saved.iterations);
  r.rows = rec.at("rows").get<std::vector<std::vector<double>>>();
  for (const auto& row : r.rows) run.table.add_row_values(row);
  r.pvd_entries = rec.at("pvd").get<std::vector<std::pair<double, std::string>>>();
  if (run.pvd)
    for (const auto& [stroke, file] : r.pvd_entries) run.pvd->add(stroke, file);
  r.remaps = rec.at("remaps"), r.snapshots = rec.at("snapshots");
  r.residual_histories = rec.at("residuals").get<std::vector<std::vector<double>>>();
  if (rec.contains("linear_solves")) r.linear_solves = rec.at("linear_solves");  // older checkpoints: none
  r.strokes = rec.at("strokes").get<std::vector<double>>(), r.forces = rec.at("forces").get<std::vector<double>>();
  const auto& t = rec.at("timings");
  r.assembly = t.at(0), r.contact = t.at(1), r.solve = t.at(2), r.output = t.at(3), r.bc = t.at(4);
  r.cutbacks = rec.at("cutbacks");
  r.max_kinetic_ratio = rec.value("max_kinetic_ratio", 0.0);
}

void save_checkpoint(const FormingRun& run, double next_step, bool remap_pending) {
  if (!run.write) return;
  const FormingRecord& r = run.record;
  FormingCheckpoint c;
  c.mesh = *run.body.mesh, c.t_ref = run.body.t_ref, c.solver = run.body.solver->snapshot(), c.next_step = next_step;
  c.step = r.global_step, c.steps_since_remap = r.steps_since_remap, c.last_vtu = r.last_vtu,
  c.iterations = r.iterations;
  c.remap_pending = remap_pending;
  c.probes = run.probe_positions;
  c.record = {{"rows", r.rows},
              {"pvd", r.pvd_entries},
              {"remaps", r.remaps},
              {"snapshots", r.snapshots},
              {"residuals", r.residual_histories},
              {"linear_solves", r.linear_solves},
              {"strokes", r.strokes},
              {"forces", r.forces},
              {"timings", {r.assembly, r.contact, r.solve, r.output, r.bc}},
              {"cutbacks", r.cutbacks},
              {"max_kinetic_ratio", r.max_kinetic_ratio}};
  write_forming_checkpoint(run.out_dir / "checkpoint.bin", c);
}

/// The stepping: stops at the snapshot strokes; a restart continues with the saved step size.
void plan_stepping(FormingRun& run, const FormingCheckpoint& saved) {
  const FormingSpec& spec = run.spec;
  run.t_end = spec.steps.end_time;
  run.steps = spec.steps;
  if (!spec.snapshot_strokes.empty() && !spec.time_of_stroke)
    throw Error("run_forming: snapshot strokes need time_of_stroke");
  for (const double s : spec.snapshot_strokes) run.snapshot_times.push_back(spec.time_of_stroke(s));
  std::sort(run.snapshot_times.begin(), run.snapshot_times.end());
  run.steps.stop_times = run.snapshot_times;
  // Each segment continues with the step size the stepping had planned (a re-discretisation
  // does not restart it from initial_step), a restart with the saved one.
  if (spec.restart) run.steps.initial_step = saved.next_step;
  run.planned_step = run.steps.initial_step;
}

/// The step's counters and timings added to the record.
void count_step(FormingRun& run, const StepRecord& step) {
  FormingRecord& r = run.record;
  ++r.global_step, ++r.steps_since_remap, r.cutbacks += step.cutbacks;
  run.planned_step = step.next_step;
  r.assembly += step.newton.assembly_seconds, r.contact += step.newton.contact_seconds;
  r.solve += step.newton.solve_seconds, r.iterations += step.newton.iterations;
  r.bc += step.newton.bc_seconds;
  r.residual_histories.push_back(step.newton.residuals);
  if (step.newton.linear.empty() && step.newton.linear_solvers_made == 0) return;  // explicit dynamics
  nlohmann::json solves = nlohmann::json::array();
  for (const NewtonIterationRecord& it : step.newton.linear)
    solves.push_back({{"assembly_s", it.assembly_seconds},
                      {"setup_s", it.setup_seconds},
                      {"solve_s", it.solve_seconds},
                      {"krylov_iterations", it.linear_iterations},
                      {"pattern_setup", it.pattern_setup},
                      {"preconditioner_setup", it.preconditioner_setup}});
  r.linear_solves.push_back({{"step", r.global_step},
                             {"solver", step.newton.linear_solver},
                             {"solvers_made", step.newton.linear_solvers_made},
                             {"iterations", solves}});
  if (!step.newton.linear_fallback.empty()) r.linear_solves.back()["fallback"] = step.newton.linear_fallback;
}

/// The linear solves of the Newton steps: totals (solver objects made, pattern and
/// preconditioner set-ups, Krylov iterations, set-up and solve times) and the per-iteration list.
nlohmann::json linear_solves_summary(const FormingRecord& r) {
  int made = 0, patterns = 0, preconditioners = 0, solves = 0;
  long krylov = 0;
  double setup = 0.0, solve = 0.0;
  for (const auto& step : r.linear_solves) {
    made += step.at("solvers_made").get<int>();
    for (const auto& it : step.at("iterations")) {
      ++solves, krylov += it.at("krylov_iterations").get<long>();
      patterns += it.at("pattern_setup").get<bool>() ? 1 : 0;
      preconditioners += it.at("preconditioner_setup").get<bool>() ? 1 : 0;
      setup += it.at("setup_s").get<double>(), solve += it.at("solve_s").get<double>();
    }
  }
  return {{"solvers_made", made},
          {"solves", solves},
          {"pattern_setups", patterns},
          {"preconditioner_setups", preconditioners},
          {"krylov_iterations", krylov},
          {"setup_s", setup},
          {"solve_s", solve},
          {"steps", r.linear_solves}};
}

/// The force.csv row of a converged step and the measures the summary takes from it.
struct StepRow {
  std::vector<double> values;
  double press = 0.0;  ///< the press force (column "force")
  double max_boundary_spacing = 0.0, max_spacing = 0.0, mean_spacing = 0.0;
};

StepRow force_row(FormingRun& run, const StepRecord& step) {
  const FormingSpec& spec = run.spec;
  FormingDiscretisation& body = run.body;
  StepRow out;
  std::vector<double>& row = out.values;
  row = {static_cast<double>(run.record.global_step), step.time, spec.stroke(step.time), 0.0};
  double press = 0.0;
  for (std::size_t m = 0; m < spec.motions.size(); ++m) {
    const double f = -body.solver->reactions()[m][1];
    row.push_back(f);
    if (contains(spec.press_parts, spec.motion_names[m])) press += f;
  }
  for (std::size_t k = 0; k < spec.tools.size(); ++k) {
    double f = 0.0;
    for (const std::size_t term : body.tool_terms[k]) f -= body.solver->term_force(term)[1];
    row.push_back(f);
    if (contains(spec.press_parts, spec.tools[k].tool->name())) press += f;
  }
  row[3] = out.press = press;
  const auto [h_min, h_max] = boundary_spacing(body);
  const auto [cell_max, cell_mean] = cell_spacing(body);
  const auto [r_max, r_min] = radius_range(body);
  row.insert(row.end(), {static_cast<double>(step.newton.iterations), static_cast<double>(step.cutbacks), r_max, r_min,
                         static_cast<double>(body.mesh->n_nodes()), h_min, h_max, cell_max, cell_mean});
  out.max_boundary_spacing = h_max, out.max_spacing = cell_max, out.mean_spacing = cell_mean;
  if (body.dynamics) {
    const ExplicitEnergies& e = body.dynamics->energies();
    row.insert(row.end(), {e.kinetic, e.internal, e.external});
    if (spec.stroke(step.time) >= 0.1 * spec.stroke(run.t_end) && e.internal > 0.0)
      run.record.max_kinetic_ratio = std::max(run.record.max_kinetic_ratio, e.kinetic / e.internal);
  }
  return out;
}

/// At a snapshot stroke: the summary's entry (spacing, largest ε_p, its .vtu). Whether it was one.
bool record_snapshot(FormingRun& run, const StepRecord& step, const StepRow& row) {
  const bool snapshot = std::any_of(run.snapshot_times.begin(), run.snapshot_times.end(),
                                    [&](double ts) { return std::abs(ts - step.time) <= 1e-12 * run.t_end; });
  if (!snapshot) return false;
  double ep_max = 0.0;
  const QuadratureState& state = run.body.solver->state(0);
  const PlasticStrainOf plastic_strain(*run.spec.material);
  for (Index p = 0; p < state.n_points(); ++p)
    ep_max = std::max(ep_max, plastic_strain(state.committed_point(p).data()));
  run.record.snapshots.push_back({{"stroke", run.spec.stroke(step.time)},
                                  {"step", run.record.global_step},
                                  {"max_spacing", row.max_spacing},
                                  {"mean_spacing", row.mean_spacing},
                                  {"max_boundary_spacing", row.max_boundary_spacing},
                                  {"n_nodes", run.body.mesh->n_nodes()},
                                  {"max_equivalent_plastic_strain", ep_max},
                                  {"vtu", "forming_" + std::to_string(run.record.global_step) + ".vtu"}});
  return true;
}

void print_progress(const FormingRun& run, const StepRecord& step, double press, const Stopwatch& total_clock) {
  const double elapsed = total_clock.elapsed(), fraction = step.time / run.t_end;
  std::cerr << "\rstep " << run.record.global_step << "  stroke " << std::setprecision(4) << run.spec.stroke(step.time)
            << "  force " << press << "  iterations " << step.newton.iterations << "  ETA " << std::setprecision(3)
            << elapsed * (1.0 - fraction) / std::max(fraction, 1e-9) << " s   " << std::flush;
}

/// Re-discretise now? (by step count or by distortion, within max_remaps)
bool remap_due(const FormingRun& run) {
  const RemapSpec& remap = run.spec.remap;
  return remap.active() && static_cast<int>(run.record.remaps.size()) < remap.max_remaps &&
         ((remap.every_steps > 0 && run.record.steps_since_remap >= remap.every_steps) ||
          (remap.max_stretch > 0.0 && max_stretch_ratio(run.body, run.physics.solid) > remap.max_stretch));
}

/// After each converged step: the record, force.csv, the frame, a checkpoint when due.
/// Whether the stepping goes on (not at max_steps, no re-discretisation due).
bool on_converged_step(FormingRun& run, const StepRecord& step, const Stopwatch& total_clock) {
  count_step(run, step);
  const Stopwatch out_clock;
  const StepRow row = force_row(run, step);
  run.table.add_row_values(row.values);
  run.record.rows.push_back(row.values);
  run.record.strokes.push_back(run.spec.stroke(step.time)), run.record.forces.push_back(row.press);
  const bool snapshot = record_snapshot(run, step, row);
  if (run.write) {
    run.table.write(run.out_dir / "force.csv");
    if (run.spec.vtk_every > 0 && (run.record.global_step % run.spec.vtk_every == 0 || snapshot))
      write_frame(run), run.record.last_vtu = run.record.global_step;
  }
  run.record.output += out_clock.elapsed();
  if (run.spec.show_progress) print_progress(run, step, row.press, total_clock);
  const bool remap = remap_due(run);
  const bool last = step.time >= run.t_end * (1.0 - 1e-12);
  run.halted = run.spec.max_steps > 0 && run.record.global_step >= run.spec.max_steps && !last;
  if ((run.spec.checkpoint_every > 0 && run.record.global_step % run.spec.checkpoint_every == 0) || run.halted)
    save_checkpoint(run, step.next_step, remap && !last);
  return !(run.halted || remap);
}

/// The next discretisation of the deformed body (rediscretise), the probes carried to the new
/// reference; the record's remap entry with the changes of volume and plastic work.
void re_discretise(FormingRun& run, const FormingRediscretisation& rediscretise) {
  const Stopwatch remap_clock;
  const FormingSpec& spec = run.spec;
  const FiniteStrainSolid<2>& solid = run.physics.solid;
  const double t = run.body.solver->time();
  nlohmann::json r{{"step", run.record.global_step},
                   {"stroke", spec.stroke(t)},
                   {"nodes_before", run.body.mesh->n_nodes()},
                   {"stretch_ratio", max_stretch_ratio(run.body, solid)}};
  auto volume = [&] {
    return deformed_volume(solid, *run.body.scheme, *run.body.approximation, *run.body.dofs, run.body.solver->u());
  };
  const double volume_before = volume();
  // The plastic work per unit of stress-free volume, w_p / J₀ per unit of the reference volume
  // (J₀ of the reference each side of the remap carries, FiniteStrainMaterial).
  auto work_per_reference_volume = [&](const double* h) {
    return spec.material->plastic_work(h) / spec.material->reference_volume_ratio(h);
  };
  const double work_before = integrate_history(run.body, solid, work_per_reference_volume);
  for (auto& p : run.probe_positions) p += run.body.value_at(p, run.body.solver->u());
  FormingDiscretisation next = rediscretise(run.body, run.physics, r);
  run.body.solver.reset();  // before the mesh it refers to
  run.body = std::move(next);
  const double volume_after = volume();
  // A law that stores no plastic work (an elastic law, possibly without history) has nothing to
  // compare.
  const double work_after = work_before > 0.0 ? integrate_history(run.body, solid, work_per_reference_volume) : 0.0;
  r["nodes_after"] = run.body.mesh->n_nodes();
  r["volume_change"] = volume_after / volume_before - 1.0;
  r["plastic_work_change"] = work_before > 0.0 ? work_after / work_before - 1.0 : 0.0;
  r["seconds"] = remap_clock.elapsed();
  run.record.remaps.push_back(r);
  run.record.steps_since_remap = 0;
  if (spec.show_progress)
    std::cerr << "\nre-discretised at stroke " << spec.stroke(t) << ": " << r["nodes_before"] << " -> "
              << run.body.mesh->n_nodes() << " nodes, volume " << r["volume_change"] << "\n";
}

/// The load stepping to the end of the stroke, segment by segment (a re-discretisation between
/// two), then the last checkpoint and frame.
void step_to_end(FormingRun& run, bool remap_now, const FormingRediscretisation& rediscretise,
                 const Stopwatch& total_clock) {
  const auto on_step = [&](const StepRecord& step) { return on_converged_step(run, step, total_clock); };
  for (;;) {
    if (remap_now) re_discretise(run, rediscretise);
    const LoadStepReport report = run.body.solver->run_steps(run.steps, on_step);
    run.steps.initial_step = run.planned_step;
    run.total.time_reached = run.body.solver->time();
    if (!report.stopped) {
      run.total.completed = report.completed, run.total.failure = report.failure;
      if (!run.total.completed) save_checkpoint(run, run.planned_step, false);  // the last converged state
      break;
    }
    if (run.halted) break;
    remap_now = true;
  }
  if (run.total.completed && run.spec.checkpoint_every > 0) save_checkpoint(run, run.planned_step, false);
  if (run.spec.show_progress) std::cerr << "\n";
  if (run.write && run.spec.vtk_every > 0 && run.record.last_vtu != run.record.global_step) write_frame(run);
}

nlohmann::json explicit_summary(const FormingRun& run) {
  const ExplicitEnergies& e = run.body.dynamics->energies();
  const ExplicitDynamicsOptions& o = run.spec.driving.options;
  nlohmann::json summary = {{"integrator", to_string(o.integrator.method)},
                            {"steps", run.record.iterations},
                            {"duration_s", o.seconds_per_load_time},
                            {"mass_scaling", o.mass_scaling},
                            {"damping_per_s", o.damping},
                            {"stable_step_s", run.body.dynamics->current_stable_step()},
                            {"kinetic_energy", e.kinetic},
                            {"internal_energy", e.internal},
                            {"damping_energy", e.damping},
                            {"external_work", e.external},
                            {"energy_balance_error", e.balance_error()},
                            {"max_kinetic_to_internal", run.record.max_kinetic_ratio}};
  if (const FixedSpdSolve* constraints = run.body.dynamics->constraint_solver()) {
    summary["constraint_solver"] = constraints->name();
    summary["constraint_krylov_iterations"] = constraints->iterations();
  }
  return summary;
}

/// The forces at the report strokes and ε_p at the probes.
void summarise_results(const FormingRun& run, nlohmann::json& summary) {
  const FormingSpec& spec = run.spec;
  const FormingRecord& r = run.record;
  nlohmann::json at = nlohmann::json::array();
  for (const double s : spec.report_strokes)
    if (const double f = interpolate(r.strokes, r.forces, s); std::isfinite(f))
      at.push_back({{"stroke", s}, {"force", f}});
  summary["forces"] = at;
  summary["final_force"] = r.forces.back();
  const auto [r_max, r_min] = radius_range(run.body);
  summary["max_radius"] = r_max;
  summary["min_radius"] = r_min;
  nlohmann::json probes = nlohmann::json::object();
  const PlasticStrainOf plastic_strain(*spec.material);
  for (std::size_t i = 0; i < spec.probes.size(); ++i) {
    const Index p = run.body.nearest_point(run.probe_positions[i]);
    probes[spec.probes[i].first] = {
        {"equivalent_plastic_strain", plastic_strain(run.body.solver->state(0).committed_point(p).data())},
        {"point", {run.body.points[static_cast<std::size_t>(p)][0], run.body.points[static_cast<std::size_t>(p)][1]}}};
  }
  summary["probes"] = probes;
}

nlohmann::json timings_summary(const FormingRun& run, double total_seconds) {
  const FormingRecord& r = run.record;
  const double per = r.iterations > 0 ? 1.0 / r.iterations : 0.0;
  return {{"setup_s", run.setup_seconds},
          {"assembly_s", r.assembly},
          {"contact_s", r.contact},
          {"solve_s", r.solve},
          {"bc_s", r.bc},
          {"bc_per_iteration_s", r.bc * per},
          {"output_s", r.output},
          {"total_s", total_seconds},
          {"assembly_per_iteration_s", r.assembly * per},
          {"contact_per_iteration_s", r.contact * per},
          {"solve_per_iteration_s", r.solve * per}};
}

nlohmann::json summarise(const FormingRun& run, const Stopwatch& total_clock) {
  const FormingSpec& spec = run.spec;
  const FormingRecord& r = run.record;
  nlohmann::json summary;
  summary["method"] = spec.method.name;
  summary["driver"] = spec.driving.explicit_dynamics ? "explicit" : "implicit";
  if (run.body.dynamics) summary["explicit"] = explicit_summary(run);
  summary["method_options"] = spec.method.options;
  summary["volumetric"] = spec.volumetric == VolumetricTreatment::CellMean ? "f_bar" : "none";
  summary["n_dofs"] = run.body.dofs->n_field_dofs();
  summary["n_integration_points"] = run.body.points.size();
  summary["completed"] = run.total.completed;
  if (run.halted) summary["stopped_at_max_steps"] = r.global_step;
  summary["stroke_reached"] = spec.stroke(run.total.time_reached);
  summary["steps"] = r.global_step;
  summary["iterations"] = r.iterations;
  summary["cutbacks"] = r.cutbacks;
  summary["remaps"] = r.remaps;
  summary["snapshots"] = r.snapshots;
  if (!run.total.completed && !run.halted) {
    summary["status"] = "failed";
    summary["error"] = "the load stepping stopped at stroke " + std::to_string(spec.stroke(run.total.time_reached)) +
                       ": " + run.total.failure +
                       " (force.csv and the .pvd series hold every converged step; checkpoint.bin the last one, "
                       "for xefg run --restart with other step settings)";
  }
  summarise_results(run, summary);
  summary["newton_residuals"] = r.residual_histories;
  if (!r.linear_solves.empty()) summary["linear_solves"] = linear_solves_summary(r);
  summary["timings"] = timings_summary(run, total_clock.elapsed());
  return summary;
}

}  // namespace

nlohmann::json run_forming(const Mesh<2>& initial_mesh, const FormingSpec& spec, const std::filesystem::path& out_dir,
                           const FormingRediscretisation& rediscretise) {
  const Stopwatch total_clock;
  Stopwatch clock;
  check_forming_spec(spec, !out_dir.empty(), rediscretise);
  FormingRun run(spec, out_dir);
  FormingCheckpoint saved;
  if (spec.restart) saved = read_forming_checkpoint(out_dir / "checkpoint.bin");
  set_up_body(run, initial_mesh, saved);
  run.setup_seconds = clock.lap();
  set_up_probes(run, saved);
  if (run.write && spec.vtk_every > 0) run.pvd = std::make_unique<PvdSeries>(out_dir / "forming.pvd");
  if (spec.restart) {
    restore_record(run, saved);
  } else if (run.write) {
    write_frame(run), run.record.last_vtu = 0;
  }
  plan_stepping(run, saved);
  step_to_end(run, spec.restart && saved.remap_pending, rediscretise, total_clock);
  return summarise(run, total_clock);
}

}  // namespace xefg
