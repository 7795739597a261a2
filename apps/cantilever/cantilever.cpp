#include "apps/cantilever/cantilever.hpp"

#include <cmath>

#include "framework/approx/lagrange_fe.hpp"
#include "framework/assembly/static_elasticity.hpp"
#include "framework/core/error.hpp"
#include "framework/core/timer.hpp"
#include "framework/io/field_output.hpp"
#include "framework/mesh/structured_mesh.hpp"

namespace xefg::apps {

CantileverResult run_cantilever(const CantileverOptions& o, const std::filesystem::path& out_dir) {
  Stopwatch total, phase;
  const MethodInfo method = o.method_info ? *o.method_info : fem_method(o.method);
  const CellType type = method.cell_type;
  BoxSpec<2> box;
  box.origin = Vec<2>(0.0, -o.geometry.depth / 2.0);
  box.size = Vec<2>(o.geometry.length, o.geometry.depth);
  box.divisions = {o.nx, o.ny};
  box.cell_type = type;
  box.perturbation = o.perturbation;
  box.seed = o.seed;
  const Mesh<2> mesh = structured_mesh(box);
  const std::unique_ptr<Approximation<2>> approximation = method.make_2d(mesh);
  const Approximation<2>& fe = *approximation;
  const DofMap dofs(fe.n_basis(), 2);
  const int n_gauss = method.gauss_points;
  const std::unique_ptr<QuadratureScheme<2>> domain_scheme =
      method.make_scheme_2d ? method.make_scheme_2d(mesh)
                            : std::make_unique<MeshGauss<2>>(MeshGauss<2>::with_points_per_direction(mesh, n_gauss));
  const QuadratureScheme<2>& domain = *domain_scheme;
  const CantileverExact exact(o.geometry, o.material, o.model);

  ElasticityProblem<2> problem;
  problem.model = o.model;
  problem.material = o.material;
  problem.dirichlet.push_back(
      {"xmin", ComponentMask<2>::all(), [&exact](const Vec<2>& x) { return exact.displacement(x); }});
  problem.tractions.emplace_back("xmax", [&exact](const Vec<2>& x, const Vec<2>& n) { return exact.traction(x, n); });
  SolverOptions solver;
  solver.solver = o.solver;
  solver.n_threads = o.n_threads;
  const double setup_s = phase.lap();

  const ElasticitySolution sol = solve_elasticity<2>(fe, mesh, domain, dofs, problem, o.bc, solver);
  phase.lap();

  const Field<2> field(fe, dofs, sol.u);
  const auto error_scheme = MeshGauss<2>::with_points_per_direction(mesh, o.error_gauss_points);
  const ErrorNorms err = elasticity_errors<2>(field, error_scheme, o.model, o.material, exact.as_exact_solution());
  const double tip = field.value(Vec<2>(o.geometry.length, 0.0))[1];
  if (!out_dir.empty()) {
    write_elasticity_vtu<2>(out_dir / "cantilever.vtu", mesh, field, o.model, o.material, error_scheme,
                            exact.as_exact_solution());
  }
  const double post_s = phase.lap();

  CantileverResult r;
  r.tip_deflection_ratio = tip / exact.tip_deflection();
  r.energy_rel = err.energy_rel;
  r.l2_rel = err.l2_rel;
  r.strain_energy = err.strain_energy;
  r.n_dofs = sol.n_dofs;
  const double total_s = total.elapsed();
  r.summary = {
      {"app", "cantilever"},
      {"method", method.name},
      {"method_options", method.options},
      {"model", to_string(o.model)},
      {"bc_method", to_string(o.bc.method)},
      {"solver", sol.report.solver},
      {"divisions", {o.nx, o.ny}},
      {"h", o.geometry.length / o.nx},
      {"nodes", mesh.n_nodes()},
      {"cells", mesh.n_cells()},
      {"gauss_points", n_gauss},
      {"perturbation", o.perturbation},
      {"dofs", sol.n_dofs},
      {"nnz", sol.nnz},
      {"errors",
       {{"l2_rel", err.l2_rel},
        {"energy_rel", err.energy_rel},
        {"l2_abs", err.l2_abs},
        {"energy_abs", err.energy_abs}}},
      {"strain_energy", err.strain_energy},
      {"external_work_half", 0.5 * sol.external_work},
      {"integration", domain.name()},
      {"integration_residual", sol.integration_residual},
      {"tip_deflection", tip},
      {"tip_deflection_exact", exact.tip_deflection()},
      {"tip_deflection_ratio", r.tip_deflection_ratio},
      {"tip_deflection_error", std::abs(r.tip_deflection_ratio - 1.0)},
      {"ux_top_tip", field.value(Vec<2>(o.geometry.length, o.geometry.depth / 2.0))[0]},
      {"solve_report",
       {{"relative_residual", sol.report.relative_residual},
        {"rcond_estimate", sol.report.rcond_estimate},
        {"factor_s", sol.report.factor_seconds}}},
      {"timings",
       {{"setup_s", setup_s},
        {"assembly_s", sol.assembly_seconds},
        {"solve_s", sol.solve_seconds},
        {"post_s", post_s},
        {"total_s", total_s}}},
      {"peak_rss_mb", peak_rss_mb()},
  };
  return r;
}

}  // namespace xefg::apps
