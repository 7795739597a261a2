// The interaction integral against a field that shares no code with its auxiliary field: the
// Williams near-tip displacement (Anderson, Fracture Mechanics, table 2.2) typed here and
// interpolated on a Q4 grid with a slit along the crack (the nodes on the crack faces doubled),
// so no enrichment and no NearTipField enter the field. K_I and K_II converge to the imposed
// values as the grid is refined (the interpolant's gradient error is O(h)).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "enrichment/crack/interaction_integral.hpp"
#include "framework/approx/lagrange_fe.hpp"
#include "framework/mesh/structured_mesh.hpp"

namespace xefg {
namespace {

// u = √(r/2π)/(2μ) [K_I cos(θ/2)(κ − 1 + 2 sin²(θ/2)) + K_II sin(θ/2)(κ + 1 + 2 cos²(θ/2)),
//                   K_I sin(θ/2)(κ + 1 − 2 cos²(θ/2)) − K_II cos(θ/2)(κ − 1 − 2 sin²(θ/2))]
Vec<2> williams(double K_I, double K_II, double mu, double kappa, double r, double theta) {
  const double a = std::sqrt(r / (2.0 * std::numbers::pi)) / (2.0 * mu);
  const double s = std::sin(theta / 2.0), c = std::cos(theta / 2.0);
  return a * Vec<2>(K_I * c * (kappa - 1.0 + 2.0 * s * s) + K_II * s * (kappa + 1.0 + 2.0 * c * c),
                    K_I * s * (kappa + 1.0 - 2.0 * c * c) - K_II * c * (kappa - 1.0 - 2.0 * s * s));
}

/// K_I and K_II of the interpolated Williams field on an n × n grid of [−1, 1]², the crack along
/// y = 0 for x < 0 with its tip at the origin (a node), q-domain radius 0.5.
FractureParameters interpolated_k(int n, double K_I, double K_II) {
  BoxSpec<2> box;
  box.origin = Vec<2>(-1.0, -1.0);
  box.size = Vec<2>(2.0, 2.0);
  box.divisions = {n, n};
  Mesh<2> mesh = structured_mesh(box);
  const double tiny = 1e-9;
  // Nodes on the crack (y = 0, x < 0): the originals stay with the cells below (θ = −π), the
  // cells above get copies (θ = +π).
  std::vector<Index> copy(mesh.nodes.size(), -1);
  std::vector<double> theta_of(mesh.nodes.size(), 0.0);
  for (std::size_t i = 0; i < copy.size(); ++i) {
    const Vec<2> x = mesh.nodes[i];
    theta_of[i] = std::atan2(x[1], x[0]);
    if (std::abs(x[1]) < tiny && x[0] < -tiny) {
      theta_of[i] = -std::numbers::pi;
      copy[i] = static_cast<Index>(mesh.nodes.size());
      mesh.nodes.push_back(x);
      theta_of.push_back(std::numbers::pi);
    }
  }
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const auto nodes = mesh.cell_nodes(c);
    double y = 0.0;
    for (const Index v : nodes) y += mesh.nodes[static_cast<std::size_t>(v)][1];
    if (y <= 0.0) continue;
    for (int k = 0; k < mesh.nodes_per_cell(); ++k) {
      Index& v = mesh.connectivity[static_cast<std::size_t>(c * mesh.nodes_per_cell() + k)];
      if (copy[static_cast<std::size_t>(v)] >= 0) v = copy[static_cast<std::size_t>(v)];
    }
  }
  const IsotropicElastic material{210.0, 0.3};
  const double mu = material.shear_modulus(), kappa = 3.0 - 4.0 * material.poisson_ratio;  // plane strain
  Vector c(2 * mesh.n_nodes());
  for (Index i = 0; i < mesh.n_nodes(); ++i)
    c.segment<2>(2 * i) = williams(K_I, K_II, mu, kappa, mesh.nodes[static_cast<std::size_t>(i)].norm(),
                                   theta_of[static_cast<std::size_t>(i)]);
  const LagrangeFE<2> fe(mesh);
  const DofMap dofs(mesh.n_nodes(), 2);
  const Field<2> field(fe, dofs, c);
  const MeshGauss<2> gauss(mesh, 3);
  return interaction_integral(field, gauss, ElasticModel::PlaneStrain, material, TipFrame{}, 0.5);
}

TEST(XfemOracles, InteractionIntegralOfATypedWilliamsFieldConvergesToItsStressIntensityFactors) {
  const double K_I = 1.0, K_II = 0.5;
  const FractureParameters coarse = interpolated_k(20, K_I, K_II), fine = interpolated_k(40, K_I, K_II);
  const double coarse_error = std::hypot(coarse.K_I - K_I, coarse.K_II - K_II);
  const double fine_error = std::hypot(fine.K_I - K_I, fine.K_II - K_II);
  // At least first order in h (the interpolant's gradient error) and within 1 % on the fine grid.
  EXPECT_LT(fine_error, 0.55 * coarse_error) << coarse_error << " " << fine_error;
  EXPECT_LT(fine_error, 1e-2 * std::hypot(K_I, K_II));
  // J of the same field agrees with (K_I² + K_II²)/E' to the same order.
  EXPECT_NEAR(fine.J, fine.J_from_K, 2e-2 * fine.J);
}

}  // namespace
}  // namespace xefg
