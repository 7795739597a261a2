#include "apps/forging/forming_run.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>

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

}  // namespace

nlohmann::json run_forming(const Mesh<2>& mesh, const FormingSpec& spec, const std::filesystem::path& out_dir) {
  Stopwatch clock;
  const Stopwatch total_clock;
  if (!spec.method.make_2d || !spec.method.make_scheme_2d)
    throw InputError("method '" + spec.method.name + "' has no 2D form");
  if (spec.motion_names.size() != spec.motions.size()) throw Error("run_forming: one name per motion");
  const auto approximation = spec.method.make_2d(mesh);
  const auto scheme = spec.method.make_scheme_2d(mesh);
  const DofMap dofs(approximation->n_basis(), 2);
  const FiniteStrainSolid<2> solid(spec.model, spec.material, spec.volumetric);
  std::vector<NonlinearTerm<2>> terms{{scheme.get(), &solid, "solid"}};
  std::vector<std::unique_ptr<FacetGauss<2>>> contact_schemes;
  std::vector<std::unique_ptr<ToolContact<2>>> contacts;
  std::vector<std::vector<std::size_t>> tool_terms(spec.tools.size());
  for (std::size_t k = 0; k < spec.tools.size(); ++k) {
    const FormingTool& tool = spec.tools[k];
    contacts.push_back(std::make_unique<ToolContact<2>>(spec.model, tool.tool, tool.penalty));
    for (const std::string& b : tool.boundaries) {
      if (!mesh.boundaries.contains(b))
        throw InputError("tool '" + tool.tool->name() + "': the body has no boundary '" + b + "'");
      contact_schemes.push_back(std::make_unique<FacetGauss<2>>(mesh, b, vertex_rule(face_type(mesh.cell_type))));
      tool_terms[k].push_back(terms.size());
      terms.push_back({contact_schemes.back().get(), contacts.back().get(), "contact"});
    }
  }
  QuasiStaticSolver<2> solver(*approximation, mesh, *scheme, dofs, spec.model, spec.elastic, terms, spec.motions,
                              spec.bc, spec.solver, spec.newton);
  const double setup_seconds = clock.lap();

  // Integration points in the reference configuration (probes, output).
  std::vector<Vec<2>> points;
  {
    std::vector<QuadraturePoint<2>> cell;
    for (Index c = 0; c < scheme->n_cells(); ++c) {
      scheme->cell_points(c, cell);
      for (const auto& p : cell) points.push_back(p.x);
    }
  }
  std::vector<Index> probe_points;
  for (const auto& [name, X] : spec.probes) {
    Index best = 0;
    for (Index p = 1; p < static_cast<Index>(points.size()); ++p)
      if ((points[static_cast<std::size_t>(p)] - X).squaredNorm() < (points[static_cast<std::size_t>(best)] - X).squaredNorm())
        best = p;
    probe_points.push_back(best);
  }

  std::vector<std::string> columns{"step", "time", "stroke", "force"};
  for (const auto& n : spec.motion_names) columns.push_back("force_" + n);
  for (const auto& t : spec.tools) columns.push_back("force_" + t.tool->name());
  columns.insert(columns.end(), {"iterations", "cutbacks", "max_radius"});
  CsvTable table(columns);
  const bool write = !out_dir.empty();
  const bool interpolating = approximation->is_interpolating() && approximation->n_basis() == mesh.n_nodes();
  auto node_displacements = [&](const Vector& u) {
    std::vector<Vec<2>> out(static_cast<std::size_t>(mesh.n_nodes()));
    for (Index i = 0; i < mesh.n_nodes(); ++i)
      out[static_cast<std::size_t>(i)] = interpolating ? Vec<2>(u[2 * i], u[2 * i + 1])
                                                       : solver.value_at(mesh.nodes[static_cast<std::size_t>(i)], u);
    return out;
  };
  std::unique_ptr<PvdSeries> pvd;
  if (write && spec.vtk_every > 0) pvd = std::make_unique<PvdSeries>(out_dir / "forming.pvd");
  auto write_vtu_now = [&](int step) {
    if (!pvd) return;
    VtkGrid grid = mesh_grid(mesh);
    const auto d = node_displacements(solver.u());
    VtkDataArray disp{"displacement", 3, {}};
    for (Index i = 0; i < mesh.n_nodes(); ++i) {
      auto& p = grid.points[static_cast<std::size_t>(i)];
      p[0] += d[static_cast<std::size_t>(i)][0], p[1] += d[static_cast<std::size_t>(i)][1];
      disp.values.insert(disp.values.end(), {d[static_cast<std::size_t>(i)][0], d[static_cast<std::size_t>(i)][1], 0.0});
    }
    grid.point_data.push_back(std::move(disp));
    if (scheme->n_cells() == mesh.n_cells()) {  // integration cells are the mesh's cells
      VtkDataArray ep{"equivalent_plastic_strain", 1, {}}, vm{"von_mises", 1, {}}, p{"pressure", 1, {}};
      const QuadratureState& state = solver.state(0);
      std::vector<Mat<3>> sigma;
      for_each_cell_context<2>(*scheme, *approximation, dofs, solver.u(), &state, [&](const CellContext<2>& ctx) {
        solid.cauchy_stress(ctx, sigma);
        double e = 0.0, v = 0.0, pr = 0.0;
        const Index n = state.n_points(ctx.cell);
        for (Index q = 0; q < n; ++q) {
          e += state.committed_point(state.first_point(ctx.cell) + q)[6];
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
    const auto file = out_dir / ("forming_" + std::to_string(step) + ".vtu");
    write_vtu(file, grid);
    pvd->add(spec.stroke(solver.time()), file);
    pvd->write();
  };
  auto max_radius = [&]() {
    double r = 0.0;
    const auto d = node_displacements(solver.u());
    for (Index i = 0; i < mesh.n_nodes(); ++i)
      r = std::max(r, mesh.nodes[static_cast<std::size_t>(i)][0] + d[static_cast<std::size_t>(i)][0]);
    return r;
  };

  std::vector<double> strokes{0.0}, forces{0.0};
  std::vector<std::vector<double>> residual_histories;
  double assembly = 0.0, contact = 0.0, solve = 0.0, output = 0.0;
  int iterations = 0;
  if (write) write_vtu_now(0);
  const double t_end = spec.steps.end_time;
  StepRecord last;
  const LoadStepReport report = run_load_steps<2>(solver, spec.steps, [&](const StepRecord& record) {
    last = record;
    assembly += record.newton.assembly_seconds, contact += record.newton.contact_seconds;
    solve += record.newton.solve_seconds, iterations += record.newton.iterations;
    residual_histories.push_back(record.newton.residuals);
    const Stopwatch out_clock;
    std::vector<double> row{static_cast<double>(record.step), record.time, spec.stroke(record.time), 0.0};
    double press = 0.0;
    for (std::size_t m = 0; m < spec.motions.size(); ++m) {
      const double f = -solver.reactions()[m][1];
      row.push_back(f);
      if (std::find(spec.press_parts.begin(), spec.press_parts.end(), spec.motion_names[m]) != spec.press_parts.end())
        press += f;
    }
    for (std::size_t k = 0; k < spec.tools.size(); ++k) {
      double f = 0.0;
      for (const std::size_t term : tool_terms[k]) f -= solver.term_force(term)[1];
      row.push_back(f);
      if (std::find(spec.press_parts.begin(), spec.press_parts.end(), spec.tools[k].tool->name()) !=
          spec.press_parts.end())
        press += f;
    }
    row[3] = press;
    row.insert(row.end(), {static_cast<double>(record.newton.iterations), static_cast<double>(record.cutbacks),
                           max_radius()});
    table.add_row_values(row);
    strokes.push_back(spec.stroke(record.time)), forces.push_back(press);
    if (write) {
      table.write(out_dir / "force.csv");
      if (spec.vtk_every > 0 && record.step % spec.vtk_every == 0) write_vtu_now(record.step);
    }
    output += out_clock.elapsed();
    if (spec.show_progress) {
      const double elapsed = total_clock.elapsed(), fraction = record.time / t_end;
      std::cerr << "\rstep " << record.step << "  stroke " << std::setprecision(4) << spec.stroke(record.time)
                << "  force " << press << "  iterations " << record.newton.iterations << "  ETA "
                << std::setprecision(3) << elapsed * (1.0 - fraction) / std::max(fraction, 1e-9) << " s   "
                << std::flush;
    }
  });
  if (spec.show_progress) std::cerr << "\n";
  if (write && spec.vtk_every > 0 && (last.step == 0 || last.step % spec.vtk_every != 0)) write_vtu_now(last.step);

  nlohmann::json summary;
  summary["method"] = spec.method.name;
  summary["method_options"] = spec.method.options;
  summary["volumetric"] = spec.volumetric == VolumetricTreatment::CellMean ? "f_bar" : "none";
  summary["n_dofs"] = dofs.n_field_dofs();
  summary["n_integration_points"] = points.size();
  summary["completed"] = report.completed;
  summary["stroke_reached"] = spec.stroke(report.time_reached);
  summary["steps"] = report.steps;
  summary["iterations"] = report.iterations;
  summary["cutbacks"] = report.cutbacks;
  if (!report.completed) {
    summary["status"] = "failed";
    summary["error"] = "the load stepping stopped at stroke " + std::to_string(spec.stroke(report.time_reached)) +
                       ": " + report.failure + " (force.csv and the .pvd series hold every converged step)";
  }
  nlohmann::json at = nlohmann::json::array();
  for (const double s : spec.report_strokes) at.push_back({{"stroke", s}, {"force", interpolate(strokes, forces, s)}});
  summary["forces"] = at;
  summary["final_force"] = forces.back();
  summary["max_radius"] = max_radius();
  nlohmann::json probes = nlohmann::json::object();
  for (std::size_t i = 0; i < spec.probes.size(); ++i) {
    const Index p = probe_points[i];
    probes[spec.probes[i].first] = {{"equivalent_plastic_strain", solver.state(0).committed_point(p)[6]},
                                    {"point", {points[static_cast<std::size_t>(p)][0], points[static_cast<std::size_t>(p)][1]}}};
  }
  summary["probes"] = probes;
  summary["newton_residuals"] = residual_histories;
  const double per = iterations > 0 ? 1.0 / iterations : 0.0;
  summary["timings"] = {{"setup_s", setup_seconds},     {"assembly_s", assembly},
                        {"contact_s", contact},         {"solve_s", solve},
                        {"output_s", output},           {"total_s", total_clock.elapsed()},
                        {"assembly_per_iteration_s", assembly * per},
                        {"contact_per_iteration_s", contact * per},
                        {"solve_per_iteration_s", solve * per}};
  return summary;
}

}  // namespace xefg::apps
