// The bimaterial inclusion (apps/inclusion; Sukumar et al. 2001, Moës et al. 2003) on a T3 mesh
// that ignores the interface: the exact field is checked first (continuous displacement and
// radial traction at r = a, by differences of the displacement), then the energy-norm rates in h:
// with the ridge enrichment optimal (about 1), without it sub-optimal (the kink inside cells).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "apps/inclusion/inclusion.hpp"
#include "tests/support/log_slope.hpp"

namespace xefg::apps {
namespace {

double rate(const std::vector<int>& n, const std::vector<double>& e) {
  std::vector<double> h;
  for (const int k : n) h.push_back(2.0 / k);
  return test::log_log_slope(h, e);
}

TEST(InclusionExact, DisplacementAndTractionAreContinuousAtTheInterface) {
  const InclusionOptions o;
  auto radial_stress = [&](const IsotropicElastic& m, double r) {
    // σ_rr = (λ + 2μ) ∂u_r/∂r + λ u_r / r, with ∂u_r/∂r by central differences on the x axis.
    const double E = m.youngs_modulus, nu = m.poisson_ratio;
    const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu)), h = 1e-8;
    Vec<2> up, um, u;
    Mat<2> g;
    inclusion_exact(o, Vec<2>(r + h, 0), up, g);
    inclusion_exact(o, Vec<2>(r - h, 0), um, g);
    inclusion_exact(o, Vec<2>(r, 0), u, g);
    return (lambda + 2 * mu) * (up[0] - um[0]) / (2 * h) + lambda * u[0] / r;
  };
  Vec<2> in, out;
  Mat<2> g;
  inclusion_exact(o, Vec<2>(o.a - 1e-12, 0), in, g);
  inclusion_exact(o, Vec<2>(o.a + 1e-12, 0), out, g);
  EXPECT_NEAR(in[0], out[0], 1e-10);
  const double s_in = radial_stress(o.inclusion, o.a - 1e-7), s_out = radial_stress(o.matrix, o.a + 1e-7);
  EXPECT_NEAR(s_in, s_out, 1e-5 * std::abs(s_in));
  // The loading: u_r(b) = b.
  Vec<2> ub;
  inclusion_exact(o, Vec<2>(0.0, o.b), ub, g);
  EXPECT_NEAR(ub[1], o.b, 1e-12);
}

TEST(InclusionRates, RidgeIsOptimalAndNoEnrichmentIsNot) {
  const std::vector<int> n{11, 21, 41, 81};
  std::vector<double> ridge, none;
  for (const int k : n) {
    InclusionOptions o;
    o.n = k;
    ridge.push_back(run_inclusion(o)["errors"]["energy_rel"]);
    o.enrichment = "none";
    none.push_back(run_inclusion(o)["errors"]["energy_rel"]);
  }
  const double r_ridge = rate(n, ridge), r_none = rate(n, none);
  EXPECT_GE(r_ridge, 0.9);
  EXPECT_LE(r_ridge, 1.2);
  EXPECT_LE(r_none, 0.8);
  EXPECT_GE(r_none, 0.4);
  EXPECT_LT(ridge.back(), 0.5 * none.back());
}

}  // namespace
}  // namespace xefg::apps
