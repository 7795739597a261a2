#include "apps/thick_cylinder/thick_cylinder.hpp"

#include "framework/approx/lagrange_fe.hpp"
#include "framework/assembly/static_elasticity.hpp"
#include "framework/core/timer.hpp"
#include "framework/io/field_output.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "framework/plugin/registries.hpp"

namespace xefg::apps {

double lame_radial_displacement(const ThickCylinderOptions& o, double r) {
  const double a = o.inner_radius, b = o.outer_radius, E = o.material.youngs_modulus, nu = o.material.poisson_ratio;
  return (1.0 + nu) * o.pressure * a * a / (E * (b * b - a * a)) * ((1.0 - 2.0 * nu) * r + b * b / r);
}

nlohmann::json run_thick_cylinder(const ThickCylinderOptions& o, const std::filesystem::path& out_dir) {
  Stopwatch total;
  BoxSpec<2> box;
  box.origin = Vec<2>(o.inner_radius, 0.0);
  box.size = Vec<2>(o.outer_radius - o.inner_radius, o.height);
  box.divisions = {o.nr, o.nz};
  box.cell_type = fem_method(o.method).cell_type;
  const Mesh<2> mesh = structured_mesh(box);
  const LagrangeFE<2> fe(mesh);
  const DofMap dofs(fe.n_basis(), 2);
  const int order = cell_info(box.cell_type).order;
  const MeshGauss<2> domain(mesh, 2 * order + 1);  // the 1/r hoop terms are not polynomial
  ElasticityProblem<2> p;
  p.model = ElasticModel::Axisymmetric;
  p.material = o.material;
  ComponentMask<2> axial;
  axial.on = {false, true};
  p.dirichlet.push_back({"ymin", axial});
  p.dirichlet.push_back({"ymax", axial});
  const double pressure = o.pressure;
  p.tractions.emplace_back("xmin", [pressure](const Vec<2>&, const Vec<2>& n) { return Vec<2>(-pressure * n); });
  SolverOptions so;
  so.solver = o.solver;
  const ElasticitySolution s = solve_elasticity<2>(fe, mesh, domain, dofs, p, o.bc, so);
  const Field<2> field(fe, dofs, s.u);
  ExactSolution<2> exact;
  exact.displacement = [&o](const Vec<2>& x) { return Vec<2>(lame_radial_displacement(o, x[0]), 0.0); };
  exact.gradient = [&o](const Vec<2>& x) {
    const double a = o.inner_radius, b = o.outer_radius, E = o.material.youngs_modulus, nu = o.material.poisson_ratio;
    const double c = (1.0 + nu) * o.pressure * a * a / (E * (b * b - a * a));
    Mat<2> g = Mat<2>::Zero();
    g(0, 0) = c * ((1.0 - 2.0 * nu) - b * b / (x[0] * x[0]));
    return g;
  };
  const MeshGauss<2> error_scheme(mesh, 2 * order + 4);
  const ErrorNorms err = elasticity_errors<2>(field, error_scheme, p.model, p.material, exact);
  double max_err = 0.0, max_ur = 0.0;
  for (Index i = 0; i < mesh.n_nodes(); ++i) {
    const double r = mesh.nodes[static_cast<std::size_t>(i)][0];
    max_err = std::max(max_err, std::abs(s.u[dofs.dof(i, 0)] - lame_radial_displacement(o, r)));
    max_ur = std::max(max_ur, std::abs(lame_radial_displacement(o, r)));
  }
  if (!out_dir.empty())
    write_elasticity_vtu<2>(out_dir / "thick_cylinder.vtu", mesh, field, p.model, p.material, error_scheme, exact);
  return {{"app", "thick-cylinder"},
          {"method", o.method},
          {"model", "axisymmetric"},
          {"dofs", s.n_dofs},
          {"nnz", s.nnz},
          {"u_r_inner", field.value(Vec<2>(o.inner_radius, 0.5 * o.height))[0]},
          {"u_r_inner_exact", lame_radial_displacement(o, o.inner_radius)},
          {"errors", {{"max_ur_rel", max_err / max_ur}, {"l2_rel", err.l2_rel}, {"energy_rel", err.energy_rel}}},
          {"timings", {{"assembly_s", s.assembly_seconds}, {"solve_s", s.solve_seconds}, {"total_s", total.elapsed()}}},
          {"peak_rss_mb", peak_rss_mb()}};
}

}  // namespace xefg::apps
