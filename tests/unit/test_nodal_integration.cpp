// Nodal integration of EFG: Voronoi cells tile the domain; SCNI satisfies the integration
// constraint to round-off and passes the pure-traction linear patch test to 1e-10 (with the
// consistent Voronoi boundary rule); direct nodal integration violates the constraint and the
// elasticity solve refuses it with a diagnostic; Gauss 4×4 violates it only slightly.
#include <gtest/gtest.h>

#include "framework/assembly/assembler.hpp"
#include "framework/assembly/linear_elasticity.hpp"
#include "framework/assembly/loads.hpp"
#include "framework/assembly/static_elasticity.hpp"
#include "framework/core/error.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "framework/quadrature/integration_constraint.hpp"
#include "framework/solvers/linear_solver.hpp"
#include "meshfree/efg/mls.hpp"
#include "meshfree/efg/nodal_integration.hpp"

namespace xefg {
namespace {

Mesh<2> patch_nodes() {
  BoxSpec<2> box;
  box.size = Vec<2>(2.0, 2.0);
  box.divisions = {4, 4};
  box.perturbation = 0.2;
  box.seed = 5;
  return structured_mesh(box);
}

TEST(NodalIntegration, VoronoiCellsTileTheDomain) {
  const Mesh<2> mesh = patch_nodes();
  const NodalIntegration scni(mesh.nodes, NodalIntegration::convex_domain_of(mesh), true);
  double total = 0.0;
  for (Index c = 0; c < scni.n_cells(); ++c) total += scni.cell_area(c);
  EXPECT_NEAR(total, 4.0, 1e-12);
  EXPECT_EQ(scni.n_cells(), 25);
}

TEST(NodalIntegration, ScniSatisfiesTheIntegrationConstraintAndDniDoesNot) {
  const Mesh<2> mesh = patch_nodes();
  const auto mls = Mls<2>::on_mesh_nodes(mesh, MlsOptions{});
  const auto domain = NodalIntegration::convex_domain_of(mesh);
  const NodalIntegration scni(mesh.nodes, domain, true), dni(mesh.nodes, domain, false);
  const auto boundary = scni.boundary_scheme();
  const double r_scni = integration_constraint<2>(*mls, scni, {boundary.get()}).max_relative_residual;
  const double r_dni = integration_constraint<2>(*mls, dni, {boundary.get()}).max_relative_residual;
  EXPECT_LT(r_scni, 1e-13);
  EXPECT_GT(r_dni, 1e-2);
}

// Pure-traction patch: t = σ n of a linear field on the whole boundary (Voronoi boundary
// rule), rigid modes removed by fixing three coefficients to the exact field's values (MLS
// reproduces linear fields, so u_I = u(x_I) is the exact solution's coefficient vector).
TEST(NodalIntegration, ScniPassesThePureTractionPatchTest) {
  const Mesh<2> mesh = patch_nodes();
  const auto mls = Mls<2>::on_mesh_nodes(mesh, MlsOptions{});
  const NodalIntegration scni(mesh.nodes, NodalIntegration::convex_domain_of(mesh), true);
  const auto boundary = scni.boundary_scheme();
  const DofMap dofs(mls->n_basis(), 2);
  const IsotropicElastic material{200e3, 0.3};
  const auto linear = [](const Vec<2>& x) {
    return Vec<2>(1e-3 + 2e-3 * x[0] - 1e-3 * x[1], -2e-3 + 0.5e-3 * x[0] + 3e-3 * x[1]);
  };
  const VoigtMatrix D = material.stiffness(ElasticModel::PlaneStress);
  const Vec<3> s = D * Vec<3>(2e-3, 3e-3, -0.5e-3);
  Assembler<2> assembler(*mls, dofs, 1);
  assembler.build_pattern({&scni, boundary.get()});
  SparseMatrix K = assembler.make_matrix();
  Vector f = Vector::Zero(dofs.n_field_dofs());
  assembler.add(scni, LinearElasticity<2>(ElasticModel::PlaneStress, material), &K, nullptr);
  assembler.add(*boundary,
                VectorSource<2>::traction(ElasticModel::PlaneStress,
                                          [s](const Vec<2>&, const Vec<2>& n) {
                                            return Vec<2>(s[0] * n[0] + s[2] * n[1], s[2] * n[0] + s[1] * n[1]);
                                          }),
                nullptr, &f);
  Vector exact(dofs.n_field_dofs());
  for (Index i = 0; i < mls->n_basis(); ++i)
    exact.segment<2>(dofs.dof(i, 0)) = linear(mesh.nodes[static_cast<std::size_t>(i)]);
  // The exact coefficients satisfy K u = f (consistency), before any constraint:
  EXPECT_LT((K * exact - f).norm() / f.norm(), 1e-12);
  // Remove rigid modes: fix u_x, u_y of node 0 and u_y of node 4 (symmetric elimination).
  const Index fixed[3] = {dofs.dof(0, 0), dofs.dof(0, 1), dofs.dof(4, 1)};
  for (const Index d : fixed) f -= K.col(d) * exact[d];
  for (Index j = 0; j < K.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(K, j); it; ++it)
      for (const Index d : fixed)
        if (it.row() == d || j == d) it.valueRef() = it.row() == j ? 1.0 : 0.0;
  for (const Index d : fixed) f[d] = exact[d];
  SolveReport report;
  const Vector u = make_linear_solver("cholmod", {})->solve(K, f, report);
  EXPECT_LT((u - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff(), 1e-10);
}

TEST(NodalIntegration, TheSolveRefusesDirectNodalIntegrationWithADiagnostic) {
  const Mesh<2> mesh = patch_nodes();
  const auto mls = Mls<2>::on_mesh_nodes(mesh, MlsOptions{});
  const NodalIntegration dni(mesh.nodes, NodalIntegration::convex_domain_of(mesh), false);
  const DofMap dofs(mls->n_basis(), 2);
  ElasticityProblem<2> p;
  p.material = {200e3, 0.3};
  p.dirichlet.push_back({"xmin"});
  BcOptions bc;
  bc.method = BcMethod::Nitsche;
  try {
    solve_elasticity<2>(*mls, mesh, dni, dofs, p, bc, SolverOptions{});
    FAIL() << "direct nodal integration was solved silently";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("integration scheme 'direct-nodal' violates the integration constraint"), std::string::npos) << m;
    EXPECT_NE(m.find("zero-energy"), std::string::npos) << m;
  }
}

TEST(NodalIntegration, GaussResidualFallsWithTheOrder) {
  const Mesh<2> mesh = patch_nodes();
  const auto mls = Mls<2>::on_mesh_nodes(mesh, MlsOptions{});
  std::vector<FacetGauss<2>> facets;
  for (const char* b : {"xmin", "xmax", "ymin", "ymax"}) facets.emplace_back(mesh, b, 10);
  const std::vector<const QuadratureScheme<2>*> boundary = {&facets[0], &facets[1], &facets[2], &facets[3]};
  const auto g2 = MeshGauss<2>::with_points_per_direction(mesh, 2);
  const auto g4 = MeshGauss<2>::with_points_per_direction(mesh, 4);
  const double r2 = integration_constraint<2>(*mls, g2, boundary).max_relative_residual;
  const double r4 = integration_constraint<2>(*mls, g4, boundary).max_relative_residual;
  EXPECT_LT(r4, r2);
  EXPECT_LT(r4, 1e-2);
}

}  // namespace
}  // namespace xefg
