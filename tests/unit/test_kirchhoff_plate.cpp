// The Kirchhoff plate on EFG (framework/run/plate_run.hpp) at the unit level: the stiffness has
// the rigid motions w = a + b x + c y as its null space (the quadratic MLS reproduces them, so
// their curvatures vanish), the simply supported edges take the whole load, and the quadratic
// patch test — clamped edges with w and ∂w/∂n of a quadratic w, no load — is reproduced to the
// accuracy of the Gauss rule: the MLS shape functions are rational, so Gauss is not exact and
// the error falls with the points per cell (measured below), reaching 1e-9 only on aligned grids.
#include <gtest/gtest.h>

#include <cmath>

#include "framework/assembly/assembler.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"
#include "framework/run/plate_run.hpp"
#include "meshfree/efg/mls.hpp"

namespace xefg {
namespace {

Mesh<2> plate_box(int n, double perturbation) {
  BoxSpec<2> b;
  b.divisions = {n, n};
  b.perturbation = perturbation;
  return structured_mesh<2>(b);
}

std::unique_ptr<Mls<2>> quadratic_mls(const Mesh<2>& mesh, double dilation = 2.5) {
  MlsOptions o;
  o.basis_order = 2;
  o.dilation = dilation;
  return Mls<2>::on_mesh_nodes(mesh, o);
}

const PlateSection section{10.92, 0.3, 1.0};  // D = 1

TEST(KirchhoffPlate, BendingStiffnessIsSymmetricWithTheRigidMotionsAsNullSpace) {
  const Mesh<2> mesh = plate_box(6, 0.2);
  const auto mls = quadratic_mls(mesh);
  const auto scheme = MeshGauss<2>::with_points_per_direction(mesh, 4);
  const DofMap dofs(mls->n_basis(), 1);
  Assembler<2> assembler(*mls, dofs);
  assembler.build_pattern({&scheme});
  SparseMatrix K = assembler.make_matrix();
  assembler.add(scheme, KirchhoffPlate(section), &K, nullptr);
  const SparseMatrix Kt = K.transpose();
  EXPECT_LT((K - Kt).norm(), 1e-12 * K.norm());
  for (int mode = 0; mode < 3; ++mode) {
    Vector w(mls->n_basis());
    for (Index i = 0; i < mls->n_basis(); ++i) w[i] = mode == 0 ? 1.0 : mls->basis_node(i)[mode - 1];
    EXPECT_LT((K * w).norm(), 1e-10 * K.norm() * w.norm()) << "mode " << mode;
  }
  // A bending mode (w = x²) is not in the null space: its energy is ∫ D w_xx² / 2 = 2 D.
  Vector w(mls->n_basis());
  for (Index i = 0; i < mls->n_basis(); ++i) w[i] = std::pow(mls->basis_node(i)[0], 2);
  EXPECT_NEAR(0.5 * w.dot(K * w), 2.0 * section.bending_stiffness(), 1e-6);
}

TEST(KirchhoffPlate, SimplySupportedEdgesTakeTheWholeLoad) {
  const Mesh<2> mesh = plate_box(8, 0.15);
  const auto mls = quadratic_mls(mesh);
  const auto scheme = MeshGauss<2>::with_points_per_direction(mesh, 4);
  PlateSpec spec;
  spec.section = section;
  spec.pressure = [](const Vec<2>& x) { return 1.0 + x[0]; };  // resultant 1.5
  spec.point_loads.push_back({Vec<2>(0.3, 0.6), 0.25});
  for (const char* b : {"xmin", "xmax", "ymin", "ymax"}) spec.edges.push_back({b, false, {}, {}});
  const PlateRun run(mesh, *mls, scheme, spec);
  EXPECT_NEAR(run.load_resultant(), 1.75, 1e-12);
  double total = 0.0;
  for (const char* b : {"xmin", "xmax", "ymin", "ymax"}) total += run.reaction(b);
  EXPECT_NEAR(total, 1.75, 1e-9);
  // The load leans to x = 1: the xmax edge takes more than xmin.
  EXPECT_GT(run.reaction("xmax"), run.reaction("xmin"));
  EXPECT_GT(run.deflection(Vec<2>(0.5, 0.5)), 0.0);
}

// w = 0.1 + 0.2 x − 0.3 y + 0.5 x² + c x y + 0.7 y² (c = −0.4 with twist, else 0): clamped all round
// with its own w and outward slope, no load; the largest error at 100 points inside.
double patch_error(int n, double perturbation, int gauss_points, bool twist = true, bool nitsche = true) {
  const double c = twist ? -0.4 : 0.0;  // M_xy ≠ 0 with twist: Kirchhoff's corner forces 2 M_xy
  const auto exact = [c](const Vec<2>& x) {
    return 0.1 + 0.2 * x[0] - 0.3 * x[1] + 0.5 * x[0] * x[0] + c * x[0] * x[1] + 0.7 * x[1] * x[1];
  };
  const auto gradient = [c](const Vec<2>& x) { return Vec<2>(0.2 + x[0] + c * x[1], -0.3 + c * x[0] + 1.4 * x[1]); };
  const Mesh<2> mesh = plate_box(n, perturbation);
  const auto mls = quadratic_mls(mesh, 3.0);
  const auto scheme = MeshGauss<2>::with_points_per_direction(mesh, gauss_points);
  PlateSpec spec;
  spec.section = section;
  const std::array<std::pair<const char*, Vec<2>>, 4> sides{
      {{"xmin", Vec<2>(-1, 0)}, {"xmax", Vec<2>(1, 0)}, {"ymin", Vec<2>(0, -1)}, {"ymax", Vec<2>(0, 1)}}};
  for (const auto& [b, n_out] : sides)
    spec.edges.push_back({b, true, exact, [gradient, n_out](const Vec<2>& x) { return gradient(x).dot(n_out); }});
  spec.boundary_degree = 8;
  spec.slope = nitsche ? SlopeCondition::Nitsche : SlopeCondition::Lagrange;
  const PlateRun run(mesh, *mls, scheme, spec);
  double error = 0.0;
  for (double x = 0.05; x < 1.0; x += 0.1)
    for (double y = 0.05; y < 1.0; y += 0.1)
      error = std::max(error, std::abs(run.deflection(Vec<2>(x, y)) - exact(Vec<2>(x, y))));
  return error;
}

TEST(KirchhoffPlate, QuadraticPatchTestHoldsToTheAccuracyOfTheDomainRule) {
  // 10 × 10 cells (11 × 11 nodes, uniform or perturbed by 0.2): with slope multipliers a 6 × 6
  // grid's 4 × 7 × 2 rows outnumber its 49 nodes and the saddle system is singular.
  const double uniform4 = patch_error(10, 0.0, 4), uniform8 = patch_error(10, 0.0, 8);
  const double perturbed4 = patch_error(10, 0.2, 4), perturbed8 = patch_error(10, 0.2, 8);
  std::printf("patch test: uniform %.3e (4 pts) %.3e (8 pts); perturbed %.3e (4) %.3e (8)\n", uniform4, uniform8,
              perturbed4, perturbed8);
  const double no_twist8 = patch_error(10, 0.0, 8, false), no_twist12 = patch_error(10, 0.0, 12, false);
  const double lagrange8 = patch_error(10, 0.0, 8, true, false);
  std::printf("patch test: without twist %.3e (8 pts) %.3e (12 pts); slope by multipliers %.3e (8 pts)\n", no_twist8,
              no_twist12, lagrange8);
  // Measured, slope by Nitsche: 7.5e-6 / 2.4e-6 (uniform, 4 / 8 points per direction) and 1.2e-4 /
  // 1.8e-5 (perturbed); without the twist term 2.4e-6 / 8.8e-7 (8 / 12 points); slope by
  // multipliers 1.2e-5 (8 points). Not round-off, and the twist's corner forces (2 M_xy, which the
  // facet-linear w multipliers cannot hold) are not what is left: the error falls with the Gauss
  // points, so it is the domain rule's, which does not integrate the rational MLS second
  // derivatives exactly (the quadratic integration constraint, as issue 32 says of elasticity).
  EXPECT_LT(uniform8, 5e-6);
  EXPECT_LT(perturbed8, 4e-5);
  EXPECT_LT(uniform8, uniform4);
  EXPECT_LT(perturbed8, perturbed4);
  EXPECT_LT(no_twist12, 0.5 * no_twist8);
  EXPECT_LT(lagrange8, 3e-5);
}

}  // namespace
}  // namespace xefg
