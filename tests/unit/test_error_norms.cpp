// Error norms against integrals done by hand: a zero field against an exact displacement
// whose L2 and energy norms have closed forms on [1, 2] × [0, 1], in plane strain (measure
// dA) and axisymmetric (measure 2πr dA, hoop strain u_r / r). Oracle: the integrals below.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "framework/approx/lagrange_fe.hpp"
#include "framework/field/error_norms.hpp"
#include "framework/mesh/structured_mesh.hpp"

namespace xefg {
namespace {

struct Box {
  Mesh<2> mesh;
  LagrangeFE<2> fe;
  DofMap dofs;
  Field<2> zero;
  Box()
      : mesh([] {
          BoxSpec<2> b;
          b.origin = Vec<2>(1.0, 0.0);
          b.divisions = {4, 3};
          return structured_mesh(b);
        }()),
        fe(mesh),
        dofs(fe.n_basis(), 2),
        zero(fe, dofs, Vector::Zero(dofs.n_field_dofs())) {}
  const IsotropicElastic m{1000.0, 0.25};
  const double lambda = m.youngs_modulus * m.poisson_ratio / ((1 + m.poisson_ratio) * (1 - 2 * m.poisson_ratio));
  const double mu = m.youngs_modulus / (2 * (1 + m.poisson_ratio));
  /// u = (x, 0) and its gradient.
  const ExactSolution<2> radial{[](const Vec<2>& x) { return Vec<2>(x[0], 0.0); },
                                [](const Vec<2>&) { return Mat<2>((Mat<2>() << 1, 0, 0, 0).finished()); }};
  [[nodiscard]] ErrorNorms norms(ElasticModel model) const {
    return elasticity_errors<2>(zero, MeshGauss<2>(mesh, 4), model, m, radial);
  }
};

TEST(ErrorNorms, PlaneStrainNormsOfARadialFieldAreTheHandIntegrals) {
  // u = (x, 0): |u|² = x², ∫ x² dA = 7/3; strain (1, 0, 0): εᵀDε = λ + 2μ, ∫ = λ + 2μ.
  const Box b;
  const ErrorNorms n = b.norms(ElasticModel::PlaneStrain);
  EXPECT_NEAR(n.l2_abs, std::sqrt(7.0 / 3.0), 1e-12);
  EXPECT_NEAR(n.energy_abs, std::sqrt(b.lambda + 2 * b.mu), 1e-10);
  EXPECT_NEAR(n.l2_rel, 1.0, 1e-12);
  EXPECT_NEAR(n.energy_rel, 1.0, 1e-12);
}

TEST(ErrorNorms, AxisymmetricNormsCarryTwoPiR) {
  // u = (r, 0): |u|² = r², ∫ 2πr r² dA = 2π (2⁴ − 1)/4 = 15π/2; strain (1, 0, 1, 0) (the hoop
  // strain u/r = 1): εᵀDε = 2(λ + 2μ) + 2λ = 4λ + 4μ, ∫ 2πr dA = 3π.
  const Box b;
  const ErrorNorms n = b.norms(ElasticModel::Axisymmetric);
  EXPECT_NEAR(n.l2_abs, std::sqrt(7.5 * std::numbers::pi), 1e-11);
  EXPECT_NEAR(n.energy_abs, std::sqrt(3.0 * std::numbers::pi * (4 * b.lambda + 4 * b.mu)), 1e-9);
}

}  // namespace
}  // namespace xefg
