// The study runner's reductions on synthetic data with known answers: observed rates of
// e = C·h^p (exactly p, whatever the spacing of h), and the cost to reach a target error on
// e = C·t^(−q) (log-log interpolation is exact there). Oracles: the power laws themselves.
#include <gtest/gtest.h>

#include <cmath>

#include "framework/study/study.hpp"

namespace xefg {
namespace {

TEST(StudyRates, ObservedRatesOfAPowerLawAreItsExponent) {
  const std::vector<double> h{1.0, 0.5, 0.3, 0.11, 0.02};
  for (const double p : {1.0, 2.0, 4.5, 0.5}) {
    std::vector<double> e;
    for (const double hi : h) e.push_back(3.7 * std::pow(hi, p));
    const auto rates = observed_rates(h, e);
    ASSERT_EQ(rates.size(), h.size() - 1);
    for (const double r : rates) EXPECT_NEAR(r, p, 1e-12) << "p = " << p;
  }
}

TEST(StudyRates, RatesAreOnlyBetweenRefinedLevels) {
  // A sweep at fixed h (distortion studies) has no rate; a growing error has a negative one.
  const auto rates = observed_rates({0.1, 0.1, 0.05}, {1e-2, 2e-2, 4e-2});
  ASSERT_EQ(rates.size(), 2U);
  EXPECT_TRUE(std::isnan(rates[0]));
  EXPECT_NEAR(rates[1], -1.0, 1e-12);
  EXPECT_TRUE(observed_rates({0.1}, {1e-2}).empty());
}

TEST(StudyRates, TimeToTargetInterpolatesAPowerLawExactly) {
  // e = C t^(−q) at costs 0.01 … 10 s: the cost of e* is (C / e*)^(1/q).
  const double C = 2e-3, q = 0.75;
  std::vector<std::pair<double, double>> pts;
  for (const double t : {0.01, 0.05, 0.3, 1.0, 10.0}) pts.emplace_back(t, C * std::pow(t, -q));
  for (const double target : {5e-3, 1e-3, 4e-4}) {
    const double exact = std::pow(C / target, 1.0 / q);
    EXPECT_NEAR(time_to_target(pts, target), exact, 1e-12 * exact) << target;
  }
  EXPECT_DOUBLE_EQ(time_to_target(pts, 1.0), 0.01);    // the first level already reaches it
  EXPECT_TRUE(std::isnan(time_to_target(pts, 1e-6)));  // never reached
  EXPECT_TRUE(std::isnan(time_to_target({}, 1e-3)));
  // A level whose error grows is no bracket: the first decreasing pair through the target is.
  const std::vector<std::pair<double, double>> bumpy{{1.0, 1e-2}, {2.0, 2e-2}, {4.0, 5e-3}};
  const double f = std::log(2e-2 / 8e-3) / std::log(2e-2 / 5e-3);
  EXPECT_NEAR(time_to_target(bumpy, 8e-3), std::exp(std::log(2.0) + f * std::log(2.0)), 1e-12);
}

}  // namespace
}  // namespace xefg
