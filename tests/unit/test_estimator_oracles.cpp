// The ZZ recovery estimate against a value computed by hand, not by the estimator's own norms:
// on two T3 triangles with different constant stresses the lumped and consistent P1 recoveries
// are small linear systems solved here (P1 mass matrices A/12 (1 + δ_ij)), and η² and the
// energy ‖σ_h‖² are their exact quadratic forms with the plane-stress compliance typed here.
#include <gtest/gtest.h>

#include <array>

#include "adaptivity/estimate/recovery_estimator.hpp"
#include "framework/approx/lagrange_fe.hpp"

namespace xefg {
namespace {

using Voigt3 = Eigen::Vector3d;

TEST(EstimatorOracles, RecoveryEstimateOfTwoTrianglesEqualsTheHandComputedGap) {
  Mesh<2> mesh;
  mesh.cell_type = CellType::T3;
  mesh.nodes = {{0.0, 0.0}, {1.0, 0.0}, {1.2, 0.9}, {-0.1, 1.0}};
  mesh.connectivity = {0, 1, 2, 0, 2, 3};
  const std::array<std::array<int, 3>, 2> cells{{{0, 1, 2}, {0, 2, 3}}};
  Vector c(8);
  c << 0.0, 0.0, 0.02, -0.01, 0.05, 0.03, -0.02, 0.04;
  const double E = 2.0, nu = 0.25;
  Eigen::Matrix3d D;  // plane stress, engineering shear strain
  D << 1.0, nu, 0.0, nu, 1.0, 0.0, 0.0, 0.0, 0.5 * (1.0 - nu);
  D *= E / (1.0 - nu * nu);
  const Eigen::Matrix3d C = D.inverse();
  // Per cell: area and the constant stress of the linear displacement.
  std::array<double, 2> area{};
  std::array<Voigt3, 2> sigma;
  for (int t = 0; t < 2; ++t) {
    const auto& n = cells[static_cast<std::size_t>(t)];
    const Vec<2> x0 = mesh.nodes[static_cast<std::size_t>(n[0])];
    Mat<2> dx, du;
    for (int k = 0; k < 2; ++k) {
      dx.col(k) = mesh.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>(k + 1)])] - x0;
      du.col(k) = c.segment<2>(2 * n[static_cast<std::size_t>(k + 1)]) - c.segment<2>(2 * n[0]);
    }
    const Mat<2> G = du * dx.inverse();  // ∂u_i/∂x_j
    area[static_cast<std::size_t>(t)] = 0.5 * dx.determinant();
    sigma[static_cast<std::size_t>(t)] = D * Voigt3(G(0, 0), G(1, 1), G(0, 1) + G(1, 0));
  }
  ASSERT_GT(area[0], 0.0);
  ASSERT_GT(area[1], 0.0);
  // ∫_T λ_a λ_b = A/12 (1 + δ_ab), ∫_T λ_a = A/3.
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 4, 3> rhs = Eigen::Matrix<double, 4, 3>::Zero();
  Eigen::Vector4d lumped_mass = Eigen::Vector4d::Zero();
  for (std::size_t t = 0; t < 2; ++t)
    for (const int a : cells[t]) {
      rhs.row(a) += area[t] / 3.0 * sigma[t].transpose();
      lumped_mass[a] += area[t] / 3.0;
      for (const int b : cells[t]) M(a, b) += area[t] / 12.0 * (a == b ? 2.0 : 1.0);
    }
  const auto gap = [&](const Eigen::Matrix<double, 4, 3>& nodal) {
    double eta2 = 0.0;
    for (std::size_t t = 0; t < 2; ++t)
      for (const int a : cells[t])
        for (const int b : cells[t]) {
          const Voigt3 ea = nodal.row(a).transpose() - sigma[t], eb = nodal.row(b).transpose() - sigma[t];
          eta2 += area[t] / 12.0 * (a == b ? 2.0 : 1.0) * ea.dot(C * eb);
        }
    return eta2;
  };
  const Eigen::Matrix<double, 4, 3> consistent = M.ldlt().solve(rhs);
  Eigen::Matrix<double, 4, 3> lumped = rhs;
  for (int a = 0; a < 4; ++a) lumped.row(a) /= lumped_mass[a];
  const double energy2 = area[0] * sigma[0].dot(C * sigma[0]) + area[1] * sigma[1].dot(C * sigma[1]);

  const LagrangeFE<2> fe(mesh);
  const DofMap dofs(mesh.n_nodes(), 2);
  const Field<2> field(fe, dofs, c);
  const auto scheme = MeshGauss<2>::with_points_per_direction(mesh, 3);  // exact for the quadratic integrand
  for (const auto& [projection, nodal] : {std::pair{"consistent", consistent}, std::pair{"lumped", lumped}}) {
    const ErrorEstimate e =
        recovery_estimate(mesh, field, scheme, ElasticModel::PlaneStress, IsotropicElastic{E, nu}, {1, projection});
    const double expected = gap(nodal);
    ASSERT_GT(expected, 1e-6 * energy2) << projection;  // the two stresses differ: a real gap
    EXPECT_NEAR(e.total2, expected, 1e-12 * expected) << projection;
    EXPECT_NEAR(e.cell_eta2[0] + e.cell_eta2[1], expected, 1e-12 * expected) << projection;
    EXPECT_NEAR(e.energy2, energy2, 1e-12 * energy2) << projection;
  }
}

}  // namespace
}  // namespace xefg
