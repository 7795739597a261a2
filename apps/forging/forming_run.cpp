#include "apps/forging/forming_run.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>

#include "adaptivity/remesh/deformed_boundary.hpp"
#include "adaptivity/transfer/mls_transfer.hpp"
#include "apps/forging/forming_checkpoint.hpp"
#include "framework/assembly/cell_visitor.hpp"
#include "framework/contact/tool_contact.hpp"
#include "framework/core/error.hpp"
#include "framework/core/timer.hpp"
#include "framework/io/csv_writer.hpp"
#include "framework/io/field_output.hpp"
#include "framework/io/vtk_output.hpp"
#include "framework/mesh/reference_element.hpp"

namespace xefg::apps {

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

/// One discretisation of the body: its mesh (the reference configuration since the last
/// re-discretisation, at load time t_ref), the method on it, the contact terms and the solver.
struct Segment {
  std::unique_ptr<Mesh<2>> mesh;  ///< on the heap: the approximation and schemes refer to it
  std::unique_ptr<Approximation<2>> approximation;
  std::unique_ptr<QuadratureScheme<2>> scheme;
  std::unique_ptr<DofMap> dofs;
  std::vector<std::unique_ptr<FacetGauss<2>>> contact_schemes;
  std::vector<std::vector<std::size_t>> tool_terms;  ///< per tool: its terms in the solver
  std::unique_ptr<SolidSolver<2>> solver;
  ExplicitSolidSolver<2>* dynamics = nullptr;  ///< the solver, when it is explicit dynamics
  std::vector<Vec<2>> points;                  ///< integration points (reference)
  double t_ref = 0.0;

  /// Current positions of the mesh nodes.
  [[nodiscard]] std::vector<Vec<2>> node_positions() const {
    std::vector<Vec<2>> x(static_cast<std::size_t>(mesh->n_nodes()));
    const bool nodal = approximation->is_interpolating() && approximation->n_basis() == mesh->n_nodes();
    const Vector& u = solver->u();
    for (Index i = 0; i < mesh->n_nodes(); ++i) {
      const Vec<2>& X = mesh->nodes[static_cast<std::size_t>(i)];
      x[static_cast<std::size_t>(i)] = X + (nodal ? Vec<2>(u[2 * i], u[2 * i + 1]) : value_at(X, u));
    }
    return x;
  }
  [[nodiscard]] Vec<2> value_at(const Vec<2>& X, const Vector& u) const {
    return field_value_at(*approximation, *dofs, X, u);
  }
  [[nodiscard]] Index nearest_point(const Vec<2>& X) const {
    Index best = 0;
    for (Index p = 1; p < static_cast<Index>(points.size()); ++p)
      if ((points[static_cast<std::size_t>(p)] - X).squaredNorm() <
          (points[static_cast<std::size_t>(best)] - X).squaredNorm())
        best = p;
    return best;
  }
};

Segment make_segment(Mesh<2> mesh, const FormingSpec& spec, const FiniteStrainSolid<2>& solid,
                     const std::vector<std::unique_ptr<ToolContact<2>>>& contacts, double t_ref) {
  Segment s;
  s.mesh = std::make_unique<Mesh<2>>(std::move(mesh));
  s.t_ref = t_ref;
  s.approximation = spec.method.make_2d(*s.mesh);
  s.scheme = spec.method.make_scheme_2d(*s.mesh);
  s.dofs = std::make_unique<DofMap>(s.approximation->n_basis(), 2);
  std::vector<NonlinearTerm<2>> terms{{s.scheme.get(), &solid, "solid"}};
  s.tool_terms.resize(spec.tools.size());
  for (std::size_t k = 0; k < spec.tools.size(); ++k)
    for (const std::string& b : spec.tools[k].boundaries) {
      if (!s.mesh->boundaries.contains(b))
        throw InputError("tool '" + spec.tools[k].tool->name() + "': the body has no boundary '" + b + "'");
      s.contact_schemes.push_back(
          std::make_unique<FacetGauss<2>>(*s.mesh, b, vertex_rule(face_type(s.mesh->cell_type))));
      s.tool_terms[k].push_back(terms.size());
      terms.push_back({s.contact_schemes.back().get(), contacts[k].get(), "contact"});
    }
  std::vector<PrescribedMotion<2>> motions = spec.motions;
  if (t_ref > 0.0)  // continue as increments from the re-discretisation (translations only)
    for (auto& m : motions)
      m.value = [g = m.value, t_ref](const Vec<2>& X, double t) { return Vec<2>(g(X, t) - g(X, t_ref)); };
  if (spec.driving.explicit_dynamics) {
    auto dynamics = std::make_unique<ExplicitSolidSolver<2>>(*s.approximation, *s.mesh, *s.scheme, *s.dofs, spec.model,
                                                             terms, motions, spec.driving.options);
    s.dynamics = dynamics.get();
    s.solver = std::move(dynamics);
  } else {
    s.solver = std::make_unique<QuasiStaticSolver<2>>(*s.approximation, *s.mesh, *s.scheme, *s.dofs, spec.model,
                                                      spec.elastic, terms, motions, spec.bc, spec.solver, spec.newton);
  }
  s.solver->set_u(Vector::Zero(s.dofs->n_field_dofs()), t_ref);
  std::vector<QuadraturePoint<2>> cell;
  for (Index c = 0; c < s.scheme->n_cells(); ++c) {
    s.scheme->cell_points(c, cell);
    for (const auto& p : cell) s.points.push_back(p.x);
  }
  return s;
}

/// f applied to a symmetric 3 × 3 tensor stored as (xx, yy, zz, yz, xz, xy), in place, through
/// its eigen-decomposition. The transfer carries ln b_e, so the transferred b_e = exp(·) is
/// symmetric positive definite by construction (an MLS fit of b_e's components need not be).
void map_symmetric(double* s, double (*f)(double)) {
  Mat<3> m;
  m << s[0], s[5], s[4], s[5], s[1], s[3], s[4], s[3], s[2];
  const Eigen::SelfAdjointEigenSolver<Mat<3>> eig(m);
  const Mat<3> r = eig.eigenvectors() * eig.eigenvalues().unaryExpr(f).asDiagonal() * eig.eigenvectors().transpose();
  s[0] = r(0, 0), s[1] = r(1, 1), s[2] = r(2, 2), s[3] = r(1, 2), s[4] = r(0, 2), s[5] = r(0, 1);
}

/// Largest principal stretch ratio λ_max / λ_min of F over the integration points.
double max_stretch_ratio(const Segment& s, const FiniteStrainSolid<2>& solid) {
  double worst = 1.0;
  for_each_cell_context<2>(*s.scheme, *s.approximation, *s.dofs, s.solver->u(), nullptr,
                           [&](const CellContext<2>& ctx) {
                             for (int q = 0; q < ctx.pv.n_points(); ++q) {
                               const Eigen::JacobiSVD<Mat<3>> svd(solid.deformation_gradient(ctx.pv, q, ctx.u));
                               const Vec<3> sv = svd.singularValues();
                               worst = std::max(worst, sv.maxCoeff() / sv.minCoeff());
                             }
                           });
  return worst;
}

/// Σ_q w_q of a per-point quantity of the committed history (measure included).
template <class F>
double integrate_history(const Segment& s, const FiniteStrainSolid<2>& solid, F&& f) {
  double total = 0.0;
  const QuadratureState& state = s.solver->state(0);
  for_each_cell_context<2>(*s.scheme, *s.approximation, *s.dofs, s.solver->u(), &state, [&](const CellContext<2>& ctx) {
    for (int q = 0; q < ctx.pv.n_points(); ++q)
      total += ctx.pv.JxW(q) * measure_factor(solid.model(), ctx.pv.x(q)[0]) *
               f(ctx.history.data() + static_cast<std::size_t>(q) * finite_strain_j2_state_size);
  });
  return total;
}

}  // namespace

nlohmann::json run_forming(const Mesh<2>& initial_mesh, const FormingSpec& spec, const std::filesystem::path& out_dir) {
  const Stopwatch total_clock;
  Stopwatch clock;
  if (!spec.method.make_2d || !spec.method.make_scheme_2d)
    throw InputError("method '" + spec.method.name + "' has no 2D form");
  if (spec.motion_names.size() != spec.motions.size()) throw Error("run_forming: one name per motion");
  if (spec.remap.active() && !(spec.remap.spacing > 0.0))
    throw InputError("re-discretisation needs a positive target spacing");
  if (spec.driving.explicit_dynamics && !(spec.driving.options.seconds_per_load_time > 0.0))
    throw InputError("dynamics.duration must be positive for the explicit driver (this app has no punch speed)");
  const FiniteStrainSolid<2> solid(spec.model, spec.material, spec.volumetric);
  std::vector<std::unique_ptr<ToolContact<2>>> contacts;
  for (const FormingTool& tool : spec.tools)
    contacts.push_back(std::make_unique<ToolContact<2>>(spec.model, tool.tool, tool.penalty, tool.friction));
  const bool write = !out_dir.empty();
  if (spec.restart && !write) throw Error("run_forming: a restart needs the run folder");
  FormingCheckpoint saved;
  if (spec.restart) saved = read_forming_checkpoint(out_dir / "checkpoint.bin");
  Segment seg = spec.restart ? make_segment(std::move(saved.mesh), spec, solid, contacts, saved.t_ref)
                             : make_segment(initial_mesh, spec, solid, contacts, 0.0);
  if (spec.restart) {
    try {
      seg.solver->restore(saved.solver);
    } catch (const InputError& e) {  // the solver knows what does not fit, the run which file
      throw InputError(std::string(e.what()) + " (" + (out_dir / "checkpoint.bin").string() +
                       ": a checkpoint of another scene or app)");
    }
  }
  if (seg.dynamics && !spec.restart) {
    const ExplicitDynamicsOptions& o = spec.driving.options;
    check_explicit_step_count(spec.steps.end_time * o.seconds_per_load_time,
                              o.integrator.fixed_step > 0.0 ? o.integrator.fixed_step : seg.dynamics->stable_step(),
                              "dynamics.duration",
                              "shorten dynamics.duration, raise dynamics.mass_scaling or use driver = \"implicit\"");
  }
  const double setup_seconds = clock.lap();
  std::vector<Vec<2>> probe_positions;  // material points, in the current reference
  for (const auto& p : spec.probes) probe_positions.push_back(p.second);
  if (spec.restart) {
    if (saved.probes.size() != probe_positions.size()) throw InputError("restart: the checkpoint has other probes");
    probe_positions = saved.probes;
  }

  std::vector<std::string> columns{"step", "time", "stroke", "force"};
  for (const auto& n : spec.motion_names) columns.push_back("force_" + n);
  for (const auto& t : spec.tools) columns.push_back("force_" + t.tool->name());
  columns.insert(columns.end(), {"iterations", "cutbacks", "max_radius", "min_radius", "n_nodes",
                                 "min_boundary_spacing", "max_boundary_spacing", "max_spacing", "mean_spacing"});
  const bool dynamic = spec.driving.explicit_dynamics;
  if (dynamic) columns.insert(columns.end(), {"kinetic_energy", "internal_energy", "external_work"});
  CsvTable table(columns);
  std::vector<std::vector<double>> rows;  // force.csv's rows (exact, for a checkpoint)
  std::vector<std::pair<double, std::string>> pvd_entries;
  std::unique_ptr<PvdSeries> pvd;
  if (write && spec.vtk_every > 0) pvd = std::make_unique<PvdSeries>(out_dir / "forming.pvd");
  int global_step = 0;
  auto max_radius = [&]() {
    double r = 0.0;
    for (const Vec<2>& x : seg.node_positions()) r = std::max(r, x[0]);
    return r;
  };
  auto min_radius = [&]() {
    double r = std::numeric_limits<double>::infinity();
    for (const Vec<2>& x : seg.node_positions()) r = std::min(r, x[0]);
    return r;
  };
  // The lengths of the boundary facets (between their vertex nodes) in the current configuration.
  auto boundary_spacing = [&]() {
    const auto x = seg.node_positions();
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (const auto& [name, facets] : seg.mesh->boundaries)
      for (const BoundaryFacet& f : facets) {
        const auto local = face_nodes(seg.mesh->cell_type, f.face);
        const auto cell = seg.mesh->cell_nodes(f.cell);
        const double h = (x[static_cast<std::size_t>(cell[static_cast<std::size_t>(local[1])])] -
                          x[static_cast<std::size_t>(cell[static_cast<std::size_t>(local[0])])])
                             .norm();
        lo = std::min(lo, h), hi = std::max(hi, h);
      }
    return std::make_pair(lo, hi);
  };
  // The nodal spacing of the body: the lengths of the cells' edges (between vertex nodes) in the
  // current configuration, largest and mean (for EFG the cells are the node set's background).
  auto cell_spacing = [&]() {
    const auto x = seg.node_positions();
    const CellType type = seg.mesh->cell_type;
    double hi = 0.0, sum = 0.0;
    std::size_t n = 0;
    for (Index c = 0; c < seg.mesh->n_cells(); ++c) {
      const auto cell = seg.mesh->cell_nodes(c);
      for (int f = 0; f < cell_info(type).n_faces; ++f) {
        const auto local = face_nodes(type, f);
        const double h = (x[static_cast<std::size_t>(cell[static_cast<std::size_t>(local[1])])] -
                          x[static_cast<std::size_t>(cell[static_cast<std::size_t>(local[0])])])
                             .norm();
        hi = std::max(hi, h), sum += h, ++n;
      }
    }
    return std::make_pair(hi, n > 0 ? sum / static_cast<double>(n) : 0.0);
  };
  auto write_vtu_now = [&]() {
    if (!pvd) return;
    VtkGrid grid = mesh_grid(*seg.mesh);
    const auto x = seg.node_positions();
    VtkDataArray disp{"displacement_since_remap", 3, {}};
    for (Index i = 0; i < seg.mesh->n_nodes(); ++i) {
      auto& p = grid.points[static_cast<std::size_t>(i)];
      const Vec<2> d = x[static_cast<std::size_t>(i)] - seg.mesh->nodes[static_cast<std::size_t>(i)];
      p[0] += d[0], p[1] += d[1];
      disp.values.insert(disp.values.end(), {d[0], d[1], 0.0});
    }
    grid.point_data.push_back(std::move(disp));
    if (seg.scheme->n_cells() == seg.mesh->n_cells()) {  // integration cells are the mesh's cells
      VtkDataArray ep{"equivalent_plastic_strain", 1, {}}, vm{"von_mises", 1, {}}, p{"pressure", 1, {}};
      const QuadratureState& state = seg.solver->state(0);
      std::vector<Mat<3>> sigma;
      for_each_cell_context<2>(*seg.scheme, *seg.approximation, *seg.dofs, seg.solver->u(), &state,
                               [&](const CellContext<2>& ctx) {
                                 solid.cauchy_stress(ctx, sigma);
                                 double e = 0.0, v = 0.0, pr = 0.0;
                                 const Index n = state.n_points(ctx.cell);
                                 for (Index q = 0; q < n; ++q) {
                                   e += ctx.history[static_cast<std::size_t>(q * finite_strain_j2_state_size + 6)];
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
    const auto file = out_dir / ("forming_" + std::to_string(global_step) + ".vtu");
    write_vtu(file, grid);
    pvd->add(spec.stroke(seg.solver->time()), file);
    pvd->write();
    pvd_entries.emplace_back(spec.stroke(seg.solver->time()), file.string());
  };

  std::vector<double> strokes{0.0}, forces{0.0};
  std::vector<std::vector<double>> residual_histories;
  double assembly = 0.0, contact = 0.0, solve = 0.0, output = 0.0, bc = 0.0;
  double max_kinetic_ratio = 0.0;  // explicit dynamics: E_kin / E_int past 10 % of the stroke
  int iterations = 0, cutbacks = 0, steps_since_remap = 0, last_vtu = -1;  // over the whole run
  nlohmann::json remaps = nlohmann::json::array();
  LoadStepReport total;
  nlohmann::json snapshots = nlohmann::json::array();
  if (spec.restart) {  // the run's record up to the checkpoint
    const nlohmann::json& rec = saved.record;
    global_step = static_cast<int>(saved.step), steps_since_remap = static_cast<int>(saved.steps_since_remap);
    last_vtu = static_cast<int>(saved.last_vtu), iterations = static_cast<int>(saved.iterations);
    rows = rec.at("rows").get<std::vector<std::vector<double>>>();
    for (const auto& row : rows) table.add_row_values(row);
    pvd_entries = rec.at("pvd").get<std::vector<std::pair<double, std::string>>>();
    if (pvd)
      for (const auto& [stroke, file] : pvd_entries) pvd->add(stroke, file);
    remaps = rec.at("remaps"), snapshots = rec.at("snapshots");
    residual_histories = rec.at("residuals").get<std::vector<std::vector<double>>>();
    strokes = rec.at("strokes").get<std::vector<double>>(), forces = rec.at("forces").get<std::vector<double>>();
    const auto& t = rec.at("timings");
    assembly = t.at(0), contact = t.at(1), solve = t.at(2), output = t.at(3), bc = t.at(4);
    cutbacks = rec.at("cutbacks");
    max_kinetic_ratio = rec.value("max_kinetic_ratio", 0.0);
  } else if (write) {
    write_vtu_now(), last_vtu = 0;
  }
  auto save_checkpoint = [&](double next_step, bool remap_pending) {
    if (!write) return;
    FormingCheckpoint c;
    c.mesh = *seg.mesh, c.t_ref = seg.t_ref, c.solver = seg.solver->snapshot(), c.next_step = next_step;
    c.step = global_step, c.steps_since_remap = steps_since_remap, c.last_vtu = last_vtu, c.iterations = iterations;
    c.remap_pending = remap_pending;
    c.probes = probe_positions;
    c.record = {{"rows", rows},
                {"pvd", pvd_entries},
                {"remaps", remaps},
                {"snapshots", snapshots},
                {"residuals", residual_histories},
                {"strokes", strokes},
                {"forces", forces},
                {"timings", {assembly, contact, solve, output, bc}},
                {"cutbacks", cutbacks},
                {"max_kinetic_ratio", max_kinetic_ratio}};
    write_forming_checkpoint(out_dir / "checkpoint.bin", c);
  };
  const double t_end = spec.steps.end_time;
  StepControl steps = spec.steps;
  std::vector<double> snapshot_times;
  if (!spec.snapshot_strokes.empty() && !spec.time_of_stroke)
    throw Error("run_forming: snapshot strokes need time_of_stroke");
  for (const double s : spec.snapshot_strokes) snapshot_times.push_back(spec.time_of_stroke(s));
  std::sort(snapshot_times.begin(), snapshot_times.end());
  steps.stop_times = snapshot_times;
  // Each segment continues with the step size the stepping had planned (a re-discretisation
  // does not restart it from initial_step), a restart with the saved one.
  if (spec.restart) steps.initial_step = saved.next_step;
  bool halted = false;                       // stopped at max_steps
  double planned_step = steps.initial_step;  // the step size the stepping tries next
  auto on_step = [&](const StepRecord& record) {
    ++global_step, ++steps_since_remap, cutbacks += record.cutbacks;
    planned_step = record.next_step;
    assembly += record.newton.assembly_seconds, contact += record.newton.contact_seconds;
    solve += record.newton.solve_seconds, iterations += record.newton.iterations;
    bc += record.newton.bc_seconds;
    residual_histories.push_back(record.newton.residuals);
    const Stopwatch out_clock;
    std::vector<double> row{static_cast<double>(global_step), record.time, spec.stroke(record.time), 0.0};
    double press = 0.0;
    for (std::size_t m = 0; m < spec.motions.size(); ++m) {
      const double f = -seg.solver->reactions()[m][1];
      row.push_back(f);
      if (contains(spec.press_parts, spec.motion_names[m])) press += f;
    }
    for (std::size_t k = 0; k < spec.tools.size(); ++k) {
      double f = 0.0;
      for (const std::size_t term : seg.tool_terms[k]) f -= seg.solver->term_force(term)[1];
      row.push_back(f);
      if (contains(spec.press_parts, spec.tools[k].tool->name())) press += f;
    }
    row[3] = press;
    const auto [h_min, h_max] = boundary_spacing();
    const auto [cell_max, cell_mean] = cell_spacing();
    row.insert(row.end(),
               {static_cast<double>(record.newton.iterations), static_cast<double>(record.cutbacks), max_radius(),
                min_radius(), static_cast<double>(seg.mesh->n_nodes()), h_min, h_max, cell_max, cell_mean});
    if (seg.dynamics) {
      const ExplicitEnergies& e = seg.dynamics->energies();
      row.insert(row.end(), {e.kinetic, e.internal, e.external});
      if (spec.stroke(record.time) >= 0.1 * spec.stroke(t_end) && e.internal > 0.0)
        max_kinetic_ratio = std::max(max_kinetic_ratio, e.kinetic / e.internal);
    }
    table.add_row_values(row);
    rows.push_back(row);
    strokes.push_back(spec.stroke(record.time)), forces.push_back(press);
    const bool snapshot = std::any_of(snapshot_times.begin(), snapshot_times.end(),
                                      [&](double ts) { return std::abs(ts - record.time) <= 1e-12 * t_end; });
    if (snapshot) {
      double ep_max = 0.0;
      const auto& h = seg.solver->state(0).committed_values();
      for (std::size_t i = 6; i < h.size(); i += finite_strain_j2_state_size) ep_max = std::max(ep_max, h[i]);
      snapshots.push_back({{"stroke", spec.stroke(record.time)},
                           {"step", global_step},
                           {"max_spacing", cell_max},
                           {"mean_spacing", cell_mean},
                           {"max_boundary_spacing", h_max},
                           {"n_nodes", seg.mesh->n_nodes()},
                           {"max_equivalent_plastic_strain", ep_max},
                           {"vtu", "forming_" + std::to_string(global_step) + ".vtu"}});
    }
    if (write) {
      table.write(out_dir / "force.csv");
      if (spec.vtk_every > 0 && (global_step % spec.vtk_every == 0 || snapshot))
        write_vtu_now(), last_vtu = global_step;
    }
    output += out_clock.elapsed();
    if (spec.show_progress) {
      const double elapsed = total_clock.elapsed(), fraction = record.time / t_end;
      std::cerr << "\rstep " << global_step << "  stroke " << std::setprecision(4) << spec.stroke(record.time)
                << "  force " << press << "  iterations " << record.newton.iterations << "  ETA "
                << std::setprecision(3) << elapsed * (1.0 - fraction) / std::max(fraction, 1e-9) << " s   "
                << std::flush;
    }
    // Re-discretise now? (by step count or by distortion)
    const bool remap_due = spec.remap.active() && static_cast<int>(remaps.size()) < spec.remap.max_remaps &&
                           ((spec.remap.every_steps > 0 && steps_since_remap >= spec.remap.every_steps) ||
                            (spec.remap.max_stretch > 0.0 && max_stretch_ratio(seg, solid) > spec.remap.max_stretch));
    const bool last = record.time >= t_end * (1.0 - 1e-12);
    halted = spec.max_steps > 0 && global_step >= spec.max_steps && !last;
    if ((spec.checkpoint_every > 0 && global_step % spec.checkpoint_every == 0) || halted)
      save_checkpoint(record.next_step, remap_due && !last);
    return !(halted || remap_due);
  };
  auto re_discretise = [&]() {
    const Stopwatch remap_clock;
    const double t = seg.solver->time();
    nlohmann::json r{{"step", global_step},
                     {"stroke", spec.stroke(t)},
                     {"nodes_before", seg.mesh->n_nodes()},
                     {"stretch_ratio", max_stretch_ratio(seg, solid)}};
    const double volume_before = deformed_volume(solid, *seg.scheme, *seg.approximation, *seg.dofs, seg.solver->u());
    auto plastic_work = [&](const double* h) { return spec.material->plastic_work(h); };
    const double work_before = integrate_history(seg, solid, plastic_work);
    // Sources: the old points at their current positions, with their history carried there.
    std::vector<Vec<2>> sources;
    std::vector<double> values;
    std::vector<double> cell_values;
    for_each_cell_context<2>(*seg.scheme, *seg.approximation, *seg.dofs, seg.solver->u(), &seg.solver->state(0),
                             [&](const CellContext<2>& ctx) {
                               solid.current_configuration_state(ctx, cell_values);
                               values.insert(values.end(), cell_values.begin(), cell_values.end());
                               for (int q = 0; q < ctx.pv.n_points(); ++q) {
                                 Vec<2> x = ctx.pv.x(q);
                                 for (int a = 0; a < ctx.pv.n_shapes(); ++a)
                                   for (int k = 0; k < 2; ++k)
                                     x[k] += ctx.pv.shape(a, q) * ctx.u[static_cast<std::size_t>(2 * a + k)];
                                 sources.push_back(x);
                               }
                             });
    // Explicit dynamics: the velocity at the old points too, for the new nodes.
    std::vector<Vec<2>> point_velocities;
    if (seg.dynamics)
      for_each_cell_context<2>(*seg.scheme, *seg.approximation, *seg.dofs, seg.dynamics->velocity(), nullptr,
                               [&](const CellContext<2>& ctx) {
                                 for (int q = 0; q < ctx.pv.n_points(); ++q) {
                                   Vec<2> v = Vec<2>::Zero();
                                   for (int a = 0; a < ctx.pv.n_shapes(); ++a)
                                     for (int k = 0; k < 2; ++k)
                                       v[k] += ctx.pv.shape(a, q) * ctx.u[static_cast<std::size_t>(2 * a + k)];
                                   point_velocities.push_back(v);
                                 }
                               });
    for (auto& p : probe_positions) p += seg.value_at(p, seg.solver->u());
    const auto positions = seg.node_positions();
    PolygonMeshOptions mesh_options;
    mesh_options.max_edge_length = spec.remap.spacing;
    Mesh<2> mesh = mesh_polygon(deformed_domain(*seg.mesh, positions, 0.5 * spec.remap.spacing), mesh_options);
    // The mesher puts new boundary nodes on chords between the old ones: on a curved tool
    // (a fillet) they lie inside it by the chord's sagitta, far deeper than the equilibrium
    // penetration of the penalty. Such nodes of a tool's boundaries go back onto its surface.
    double snapped = 0.0;
    int n_snapped = 0;
    for (const FormingTool& tool : spec.tools) {
      std::vector<char> done(static_cast<std::size_t>(mesh.n_nodes()), 0);
      for (const std::string& b : tool.boundaries) {
        if (!mesh.boundaries.contains(b)) continue;
        for (const BoundaryFacet& f : mesh.boundaries.at(b))
          for (const int local : face_nodes(mesh.cell_type, f.face)) {
            const auto node = static_cast<std::size_t>(mesh.cell_nodes(f.cell)[static_cast<std::size_t>(local)]);
            if (done[node]) continue;
            done[node] = 1;
            Vec<2> n;
            const double d = tool.tool->distance(mesh.nodes[node], t, n);
            if (d < 0.0) mesh.nodes[node] -= d * n, snapped = std::max(snapped, -d), ++n_snapped;
          }
      }
    }
    r["snapped_nodes"] = n_snapped;
    r["max_snap"] = snapped;
    Segment next = make_segment(std::move(mesh), spec, solid, contacts, t);
    Matrix v(static_cast<Index>(sources.size()), finite_strain_j2_state_size);
    for (Index p = 0; p < v.rows(); ++p) {
      double* h = values.data() + static_cast<std::size_t>(p * finite_strain_j2_state_size);
      map_symmetric(h, [](double x) { return std::log(x); });
      for (int k = 0; k < finite_strain_j2_state_size; ++k) v(p, k) = h[k];
    }
    const Matrix moved = mls_transfer<2>(sources, v, next.points);
    auto& committed = next.solver->state(0).committed_values();
    for (Index p = 0; p < moved.rows(); ++p) {
      double* h = committed.data() + static_cast<std::size_t>(p * finite_strain_j2_state_size);
      for (int k = 0; k < finite_strain_j2_state_size; ++k) h[k] = moved(p, k);  // (column-major rows)
      map_symmetric(h, [](double x) { return std::exp(x); });
      h[6] = std::max(0.0, h[6]);
    }
    next.solver->state(0).revert();
    if (seg.dynamics) {  // the velocity field by MLS at the new nodes (their coefficients), then projected
      if (next.approximation->n_basis() != next.mesh->n_nodes())
        throw InputError("explicit re-discretisation needs one basis function per node (" + spec.method.name + ")");
      Matrix velocities(static_cast<Index>(point_velocities.size()), 2);
      for (Index p = 0; p < velocities.rows(); ++p) velocities.row(p) = point_velocities[static_cast<std::size_t>(p)];
      const Matrix moved_v = mls_transfer<2>(sources, velocities, next.mesh->nodes);
      Vector v(next.dofs->n_field_dofs());
      for (Index i = 0; i < moved_v.rows(); ++i) v[2 * i] = moved_v(i, 0), v[2 * i + 1] = moved_v(i, 1);
      const double kinetic_before = seg.dynamics->energies().kinetic;
      next.dynamics->set_velocity(v);
      next.dynamics->set_energies(seg.dynamics->energies());
      r["kinetic_energy_change"] =
          kinetic_before > 0.0 ? next.dynamics->energies().kinetic / kinetic_before - 1.0 : 0.0;
    }
    seg.solver.reset();  // before the mesh it refers to
    seg = std::move(next);
    const double volume_after = deformed_volume(solid, *seg.scheme, *seg.approximation, *seg.dofs, seg.solver->u());
    // Per unit of the new reference volume the work density is w_p / J, J = √det b_e.
    const double work_after = integrate_history(seg, solid, [&](const double* h) {
      Mat<3> be;
      be << h[0], h[5], h[4], h[5], h[1], h[3], h[4], h[3], h[2];
      return plastic_work(h) / std::sqrt(be.determinant());
    });
    r["nodes_after"] = seg.mesh->n_nodes();
    r["volume_change"] = volume_after / volume_before - 1.0;
    r["plastic_work_change"] = work_before > 0.0 ? work_after / work_before - 1.0 : 0.0;
    r["seconds"] = remap_clock.elapsed();
    remaps.push_back(r);
    steps_since_remap = 0;
    if (spec.show_progress)
      std::cerr << "\nre-discretised at stroke " << spec.stroke(t) << ": " << r["nodes_before"] << " -> "
                << seg.mesh->n_nodes() << " nodes, volume " << r["volume_change"] << "\n";
  };
  bool remap_now = spec.restart && saved.remap_pending;
  for (;;) {
    if (remap_now) re_discretise();
    const LoadStepReport report = seg.solver->run_steps(steps, on_step);
    steps.initial_step = planned_step;
    total.time_reached = seg.solver->time();
    if (!report.stopped) {
      total.completed = report.completed, total.failure = report.failure;
      if (!total.completed) save_checkpoint(planned_step, false);  // the last converged state
      break;
    }
    if (halted) break;
    remap_now = true;
  }
  if (total.completed && spec.checkpoint_every > 0) save_checkpoint(planned_step, false);
  if (spec.show_progress) std::cerr << "\n";
  if (write && spec.vtk_every > 0 && last_vtu != global_step) write_vtu_now();

  nlohmann::json summary;
  summary["method"] = spec.method.name;
  summary["driver"] = dynamic ? "explicit" : "implicit";
  if (seg.dynamics) {
    const ExplicitEnergies& e = seg.dynamics->energies();
    const ExplicitDynamicsOptions& o = spec.driving.options;
    summary["explicit"] = {{"integrator", to_string(o.integrator.method)},
                           {"steps", iterations},
                           {"duration_s", o.seconds_per_load_time},
                           {"mass_scaling", o.mass_scaling},
                           {"damping_per_s", o.damping},
                           {"stable_step_s", seg.dynamics->current_stable_step()},
                           {"kinetic_energy", e.kinetic},
                           {"internal_energy", e.internal},
                           {"damping_energy", e.damping},
                           {"external_work", e.external},
                           {"energy_balance_error", e.balance_error()},
                           {"max_kinetic_to_internal", max_kinetic_ratio}};
  }
  summary["method_options"] = spec.method.options;
  summary["volumetric"] = spec.volumetric == VolumetricTreatment::CellMean ? "f_bar" : "none";
  summary["n_dofs"] = seg.dofs->n_field_dofs();
  summary["n_integration_points"] = seg.points.size();
  summary["completed"] = total.completed;
  if (halted) summary["stopped_at_max_steps"] = global_step;
  summary["stroke_reached"] = spec.stroke(total.time_reached);
  summary["steps"] = global_step;
  summary["iterations"] = iterations;
  summary["cutbacks"] = cutbacks;
  summary["remaps"] = remaps;
  summary["snapshots"] = snapshots;
  if (!total.completed && !halted) {
    summary["status"] = "failed";
    summary["error"] = "the load stepping stopped at stroke " + std::to_string(spec.stroke(total.time_reached)) + ": " +
                       total.failure +
                       " (force.csv and the .pvd series hold every converged step; checkpoint.bin the last one, "
                       "for xefg run --restart with other step settings)";
  }
  nlohmann::json at = nlohmann::json::array();
  for (const double s : spec.report_strokes)
    if (const double f = interpolate(strokes, forces, s); std::isfinite(f)) at.push_back({{"stroke", s}, {"force", f}});
  summary["forces"] = at;
  summary["final_force"] = forces.back();
  summary["max_radius"] = max_radius();
  summary["min_radius"] = min_radius();
  nlohmann::json probes = nlohmann::json::object();
  for (std::size_t i = 0; i < spec.probes.size(); ++i) {
    const Index p = seg.nearest_point(probe_positions[i]);
    probes[spec.probes[i].first] = {
        {"equivalent_plastic_strain", seg.solver->state(0).committed_point(p)[6]},
        {"point", {seg.points[static_cast<std::size_t>(p)][0], seg.points[static_cast<std::size_t>(p)][1]}}};
  }
  summary["probes"] = probes;
  summary["newton_residuals"] = residual_histories;
  const double per = iterations > 0 ? 1.0 / iterations : 0.0;
  summary["timings"] = {{"setup_s", setup_seconds},
                        {"assembly_s", assembly},
                        {"contact_s", contact},
                        {"solve_s", solve},
                        {"bc_s", bc},
                        {"bc_per_iteration_s", bc * per},
                        {"output_s", output},
                        {"total_s", total_clock.elapsed()},
                        {"assembly_per_iteration_s", assembly * per},
                        {"contact_per_iteration_s", contact * per},
                        {"solve_per_iteration_s", solve * per}};
  return summary;
}

}  // namespace xefg::apps
