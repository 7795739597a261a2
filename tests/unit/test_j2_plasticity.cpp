// The J2 radial return against closed forms: pure shear loaded in small steps follows
// τ = G γ up to τ_y = σ_y0/√3 and then dτ/dγ = G h/(G + h), h = H/3 (linear isotropic hardening
// in shear: ε_p = γ_p/√3), and the returned stress lies on the hardened yield surface.
#include <gtest/gtest.h>

#include <cmath>

#include "framework/materials/j2_plasticity.hpp"

namespace xefg {
namespace {

TEST(J2RadialReturn, PureShearFollowsTheLinearHardeningClosedForm) {
  const J2Material m{80e9, 400e6, 1e9, {}};
  Mat<3> s = Mat<3>::Zero();
  double plastic = 0.0;
  const double dgamma = 1e-5;
  const double tau_y = m.yield_stress / std::sqrt(3.0), h = m.hardening / 3.0, gamma_y = tau_y / m.shear_modulus;
  int plastic_steps = 0;
  for (int step = 1; step <= 2000; ++step) {
    s(0, 1) += m.shear_modulus * dgamma;  // elastic trial: ds_xy = 2G dε_xy = G dγ
    s(1, 0) = s(0, 1);
    const double increment = j2_radial_return(m, plastic, s);
    plastic += increment;
    plastic_steps += increment > 0.0 ? 1 : 0;
    const double gamma = step * dgamma;
    const double exact = gamma <= gamma_y ? m.shear_modulus * gamma
                                          : tau_y + m.shear_modulus * h / (m.shear_modulus + h) * (gamma - gamma_y);
    ASSERT_NEAR(s(0, 1), exact, 1e-9 * exact) << "gamma = " << gamma;
  }
  EXPECT_GT(plastic_steps, 1500);  // the path goes well into the plastic range
  EXPECT_NEAR(von_mises(s), m.yield_stress + m.hardening * plastic, 1e-9 * m.yield_stress);
  // Below yield nothing changes.
  Mat<3> small = Mat<3>::Zero();
  small(0, 0) = 100e6, small(1, 1) = -100e6;
  EXPECT_EQ(j2_radial_return(m, 0.0, small), 0.0);
  EXPECT_EQ(small(0, 0), 100e6);
}

}  // namespace
}  // namespace xefg
