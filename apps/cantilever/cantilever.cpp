#include "apps/cantilever/cantilever.hpp"

#include <cmath>

#include "framework/core/timer.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "framework/run/elastic_run.hpp"

namespace xefg::apps {

CantileverResult run_cantilever(const CantileverOptions& o, const std::filesystem::path& out_dir) {
  Stopwatch clock;
  ElasticRunSpec<2> spec;
  spec.method = o.method_info ? *o.method_info : fem_method(o.method);
  BoxSpec<2> box;
  box.origin = Vec<2>(0.0, -o.geometry.depth / 2.0);
  box.size = Vec<2>(o.geometry.length, o.geometry.depth);
  box.divisions = {o.nx, o.ny};
  box.cell_type = spec.method.cell_type;
  box.perturbation = o.perturbation;
  box.seed = o.seed;
  const Mesh<2> mesh = structured_mesh(box);
  const CantileverExact exact(o.geometry, o.material, o.model);
  spec.problem.model = o.model;
  spec.problem.material = o.material;
  // Exact displacements at x = 0, the exact traction σ n at x = L.
  spec.problem.dirichlet.push_back(
      {"xmin", ComponentMask<2>::all(), [&exact](const Vec<2>& x) { return exact.displacement(x); }});
  spec.problem.tractions.emplace_back("xmax",
                                      [&exact](const Vec<2>& x, const Vec<2>& n) { return exact.traction(x, n); });
  spec.bc = o.bc;
  spec.solver = o.solver;
  spec.exact = exact.as_exact_solution();
  spec.error_degree = 2 * o.error_gauss_points - 1;
  spec.probes = {{"tip", Vec<2>(o.geometry.length, 0.0)},
                 {"top_tip", Vec<2>(o.geometry.length, o.geometry.depth / 2.0)}};
  if (!out_dir.empty()) spec.vtu = out_dir / "cantilever.vtu";
  spec.mesh_seconds = clock.lap();
  const ElasticRun<2> run(mesh, std::move(spec));

  CantileverResult r;
  const double tip = run.field().value(Vec<2>(o.geometry.length, 0.0))[1];
  r.tip_deflection_ratio = tip / exact.tip_deflection();
  r.energy_rel = run.errors().energy_rel;
  r.l2_rel = run.errors().l2_rel;
  r.strain_energy = run.errors().strain_energy;
  r.n_dofs = run.solution().n_dofs;
  r.summary = run.summary();
  r.summary["app"] = "cantilever";
  r.summary["divisions"] = {o.nx, o.ny};
  r.summary["h"] = o.geometry.length / o.nx;
  r.summary["gauss_points"] = run.spec().method.gauss_points;
  r.summary["perturbation"] = o.perturbation;
  r.summary["tip_deflection"] = tip;
  r.summary["tip_deflection_exact"] = exact.tip_deflection();
  r.summary["tip_deflection_ratio"] = r.tip_deflection_ratio;
  r.summary["tip_deflection_error"] = std::abs(r.tip_deflection_ratio - 1.0);
  r.summary["ux_top_tip"] = r.summary["probes"]["top_tip"]["displacement"][0];
  return r;
}

}  // namespace xefg::apps
