// Kirchhoff plates on EFG (the plate app, apps/plate) converge to the closed forms of
// Timoshenko & Woinowsky-Krieger (shared/references/shells.md), computed here:
//  - the clamped circular plate, w = q (a² − r²)² / (64 D): the energy-norm (H² seminorm) and L2
//    errors of the deflection field fall at measured rates, asserted in two-sided windows;
//  - the simply supported square: the centre deflection against Navier's double series.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "tests/regression/scene_runner.hpp"
#include "tests/support/log_slope.hpp"

namespace xefg::apps {
namespace {

// Navier: w(a/2, a/2) = 16 q a⁴ / (π⁶ D) Σ_{m,n odd} (−1)^((m+n)/2 − 1) / (m n (m² + n²)²).
double navier_centre_deflection(double q, double a, double D) {
  double sum = 0.0;
  for (int m = 1; m < 400; m += 2)
    for (int n = 1; n < 400; n += 2) {
      const double sign = ((m + n) / 2 - 1) % 2 == 0 ? 1.0 : -1.0;
      const double mn = static_cast<double>(m * m + n * n);
      sum += sign / (static_cast<double>(m) * n * mn * mn);
    }
  return 16.0 * q * std::pow(a, 4) / (std::pow(std::numbers::pi, 6) * D) * sum;
}

TEST(PlateConvergence, NavierSeriesGivesTheTabulatedCentreDeflection) {
  // The test's own oracle against the table's 0.00406235 q a⁴ / D (ν = 0.3).
  EXPECT_NEAR(navier_centre_deflection(1.0, 1.0, 1.0), 0.00406235, 2e-8);
}

struct CircleRates {
  double energy, l2;
};

// The clamped circle at three sizes: the rates in h of the relative energy and L2 errors.
CircleRates clamped_circle_rates(const std::vector<double>& sizes, const std::vector<std::string>& sets) {
  std::vector<double> h, energy, l2;
  for (const double size : sizes) {
    std::vector<std::string> all{"geometry.size=" + std::to_string(size), "output.vtk=false"};
    all.insert(all.end(), sets.begin(), sets.end());
    const auto s = run(source_dir / "apps/plate/circle-clamped.toml", all);
    EXPECT_EQ(s["status"], "ok") << s.value("error", "");
    if (s["status"] != "ok") return {0.0, 0.0};
    h.push_back(size);
    energy.push_back(s["energy_relative_error"].get<double>());
    l2.push_back(s["l2_relative_error"].get<double>());
    std::printf("size %.3f dofs %d energy %.3e l2 %.3e centre*64 %.5f reaction %.6f (%s)\n", size, s["dofs"].get<int>(),
                energy.back(), l2.back(), 64.0 * s["probes"]["centre"]["w"].get<double>(),
                s["reactions"]["edge"].get<double>(), s["slope_method"].get<std::string>().c_str());
  }
  return {test::log_log_slope(h, energy), test::log_log_slope(h, l2)};
}

TEST(PlateConvergence, ClampedCircularPlateConvergesAtTheMeasuredRates) {
  // Slope by Nitsche (the default), dilation 2.5: measured energy 9.7e-2, 4.4e-2, 2.3e-2 (rate
  // 1.05, the quadratic basis' h¹ in the H² seminorm) and L2 2.4e-2, 5.1e-3, 1.2e-3 (rate 2.15).
  const CircleRates nitsche = clamped_circle_rates({0.2, 0.1, 0.05}, {});
  std::printf("Nitsche slope: rates in h: energy %.2f, L2 %.2f\n", nitsche.energy, nitsche.l2);
  EXPECT_GT(nitsche.energy, 0.8);
  EXPECT_LT(nitsche.energy, 1.3);
  EXPECT_GT(nitsche.l2, 1.7);
  EXPECT_LT(nitsche.l2, 2.6);
}

TEST(PlateConvergence, ClampedCircleWithSlopeMultipliersConvergesAtTheSameRates) {
  // Slope by multipliers, dilation 3 (at 2.5 the bordered LU is singular at size 0.05, where the
  // default Schur solve gives 64 w = 0.99907 in 275 CG iterations): measured energy 3.1e-2, 2.2e-2, 1.7e-2 (rate 0.88),
  // L2 3.8e-3, 1.9e-3, 9.2e-4 (2.04).
  const CircleRates lagrange =
      clamped_circle_rates({0.1, 0.07, 0.05}, {"bc.slope=\"lagrange\"", "method.dilation=3.0"});
  std::printf("multiplier slope: rates in h: energy %.2f, L2 %.2f\n", lagrange.energy, lagrange.l2);
  EXPECT_GT(lagrange.energy, 0.7);
  EXPECT_LT(lagrange.energy, 1.3);
  EXPECT_GT(lagrange.l2, 1.6);
  EXPECT_LT(lagrange.l2, 2.6);
}

TEST(PlateConvergence, SimplySupportedSquareCentreDeflectionApproachesNavier) {
  const double reference = navier_centre_deflection(1.0, 1.0, 1.0);
  std::vector<double> error;
  for (const int n : {8, 12, 16}) {
    const auto s =
        run(source_dir / "apps/plate/square-simply-supported.toml",
            {"geometry.divisions=[" + std::to_string(n) + ", " + std::to_string(n) + "]", "output.vtk=false"});
    ASSERT_EQ(s["status"], "ok") << s.value("error", "");
    const double w = s["probes"]["centre"]["w"].get<double>();
    error.push_back(std::abs(w - reference) / reference);
    std::printf("n %d centre %.8f Navier %.8f rel %.3e Mx %.5f\n", n, w, reference, error.back(),
                s["probes"]["centre"]["moments"][0].get<double>());
  }
  // Measured: 6.4e-3, 3.1e-3, 1.8e-3 at 8, 12, 16 cells per side (rate 1.8 in h).
  EXPECT_LT(error[2], error[1]);
  EXPECT_LT(error[1], error[0]);
  EXPECT_LT(error.back(), 3e-3);
}

}  // namespace
}  // namespace xefg::apps
