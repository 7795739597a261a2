// An out-of-tree app plugin: a bar under uniform axial tension, modelled as a plane-stress
// strip with symmetry (roller) conditions, solved with the framework's FEM. Exact solution:
// u_x = σ x / E, u_y = −ν σ y / E, which bilinear elements reproduce to round-off.
#include <cmath>

#include "framework/approx/lagrange_fe.hpp"
#include "framework/assembly/static_elasticity.hpp"
#include "framework/field/field.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "framework/plugin/plugin_loader.hpp"
#include "framework/plugin/registries.hpp"

namespace {

nlohmann::json run_bar(const xefg::Parameters& p, const xefg::RunContext&) {
  using namespace xefg;
  const double length = p.get_double("length"), stress = p.get_double("stress");
  const IsotropicElastic material{p.get_double("E"), 0.3};
  BoxSpec<2> box;
  box.size = Vec<2>(length, 1.0);
  box.divisions = {static_cast<int>(p.get_int("nx")), 2};
  const Mesh<2> mesh = structured_mesh(box);
  const LagrangeFE<2> fe(mesh);
  const DofMap dofs(fe.n_basis(), 2);
  ElasticityProblem<2> problem;
  problem.material = material;
  ComponentMask<2> x_only, y_only;
  x_only.on = {true, false};
  y_only.on = {false, true};
  problem.dirichlet.push_back({"xmin", x_only});
  problem.dirichlet.push_back({"ymin", y_only});
  problem.tractions.emplace_back("xmax", [stress](const Vec<2>&, const Vec<2>&) { return Vec<2>(stress, 0.0); });
  const auto solution =
      solve_elasticity<2>(fe, mesh, MeshGauss<2>(mesh, 2), dofs, problem, BcOptions{}, SolverOptions{});
  const double tip = Field<2>(fe, dofs, solution.u).value(Vec<2>(length, 0.5))[0];
  const double exact = stress * length / material.youngs_modulus;
  return {{"method", "fem-q4"},
          {"dofs", solution.n_dofs},
          {"tip_displacement", tip},
          {"tip_exact", exact},
          {"errors", {{"tip_rel", std::abs(tip - exact) / exact}}}};
}

}  // namespace

extern "C" int xefg_plugin_abi_version() {
  return xefg::plugin_abi_version;
}

extern "C" void xefg_plugin_register(xefg::Registries* registries) {
  xefg::Schema s("bar under axial tension (plugin example)");
  s.add_double("length", 10.0, "bar length", "m").positive();
  s.add_double("E", 200e9, "Young's modulus", "Pa").positive();
  s.add_double("stress", 1e6, "applied axial stress", "Pa");
  s.add_int("nx", 8, "cells along the bar").range(1, 10000);
  registries->apps.add("plugin-bar", "bar under axial tension (out-of-tree plugin)", std::move(s), run_bar);
}
