#include "apps/thick_cylinder/thick_cylinder.hpp"

#include "framework/core/timer.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "framework/run/elastic_run.hpp"

namespace xefg::apps {

double lame_radial_displacement(const ThickCylinderOptions& o, double r) {
  const double a = o.inner_radius, b = o.outer_radius, E = o.material.youngs_modulus, nu = o.material.poisson_ratio;
  return (1.0 + nu) * o.pressure * a * a / (E * (b * b - a * a)) * ((1.0 - 2.0 * nu) * r + b * b / r);
}

nlohmann::json run_thick_cylinder(const ThickCylinderOptions& o, const std::filesystem::path& out_dir) {
  Stopwatch clock;
  ElasticRunSpec<2> spec;
  // FE methods' default rules are exact to degree 2 · order + 1 (the 1/r hoop terms are not
  // polynomial, so the next degree up would not be exact either).
  spec.method = o.method_info ? *o.method_info : fem_method(o.method);
  BoxSpec<2> box;
  box.origin = Vec<2>(o.inner_radius, 0.0);
  box.size = Vec<2>(o.outer_radius - o.inner_radius, o.height);
  box.divisions = {o.nr, o.nz};
  box.cell_type = spec.method.cell_type;
  const Mesh<2> mesh = structured_mesh(box);
  spec.mesh_seconds = clock.lap();
  ElasticityProblem<2>& p = spec.problem;
  p.model = ElasticModel::Axisymmetric;
  p.material = o.material;
  ComponentMask<2> axial;
  axial.on = {false, true};
  p.dirichlet.push_back({"ymin", axial});
  p.dirichlet.push_back({"ymax", axial});
  const double pressure = o.pressure;
  p.tractions.emplace_back("xmin", [pressure](const Vec<2>&, const Vec<2>& n) { return Vec<2>(-pressure * n); });
  spec.bc = o.bc;
  spec.solver = o.solver;
  ExactSolution<2> exact;
  exact.displacement = [&o](const Vec<2>& x) { return Vec<2>(lame_radial_displacement(o, x[0]), 0.0); };
  exact.gradient = [&o](const Vec<2>& x) {
    const double a = o.inner_radius, b = o.outer_radius, E = o.material.youngs_modulus, nu = o.material.poisson_ratio;
    const double c = (1.0 + nu) * o.pressure * a * a / (E * (b * b - a * a));
    Mat<2> g = Mat<2>::Zero();
    g(0, 0) = c * ((1.0 - 2.0 * nu) - b * b / (x[0] * x[0]));
    return g;
  };
  spec.exact = exact;
  spec.error_degree = 2 * cell_info(box.cell_type).order + 4;  // the 1/r hoop terms are not polynomial
  if (!out_dir.empty()) spec.vtu = out_dir / "thick_cylinder.vtu";
  const ElasticRun<2> run(mesh, std::move(spec));
  double max_err = 0.0, max_ur = 0.0;
  const Vector& u = run.solution().u;
  for (Index i = 0; i < mesh.n_nodes(); ++i) {
    const double r = mesh.nodes[static_cast<std::size_t>(i)][0];
    max_err = std::max(max_err, std::abs(u[2 * i] - lame_radial_displacement(o, r)));
    max_ur = std::max(max_ur, std::abs(lame_radial_displacement(o, r)));
  }
  nlohmann::json summary = run.summary();
  summary["app"] = "thick-cylinder";
  summary["u_r_inner"] = run.field().value(Vec<2>(o.inner_radius, 0.5 * o.height))[0];
  summary["u_r_inner_exact"] = lame_radial_displacement(o, o.inner_radius);
  summary["errors"]["max_ur_rel"] = max_err / max_ur;
  return summary;
}

}  // namespace xefg::apps
