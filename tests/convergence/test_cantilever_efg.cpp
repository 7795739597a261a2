// EFG on the Timoshenko cantilever (shared/references/elasticity.md): linear MLS basis,
// cubic-spline tensor weight, dilation 2, 4×4 Gauss on the node cells, Lagrange multipliers
// at x = 0. Accuracy at 10×4, the energy-norm rate between 20×8 and 40×16, every BC method.
#include <gtest/gtest.h>

#include <cmath>

#include "apps/cantilever/cantilever.hpp"
#include "meshfree/register_meshfree.hpp"

namespace xefg::apps {
namespace {

CantileverResult run_efg(int nx, int ny, std::string bc = "lagrange", double dilation = 2.0, int gauss = 4) {
  CantileverOptions o;
  MlsOptions m;
  m.dilation = dilation;
  o.method_info = efg_method(m, gauss);
  o.nx = nx;
  o.ny = ny;
  o.bc.method = bc;
  o.bc.quadrature_degree = 8;
  return run_cantilever(o);
}

TEST(CantileverEfg, ReferenceAccuracyAt10x4) {
  const auto r = run_efg(10, 4);
  EXPECT_LT(std::abs(1.0 - r.tip_deflection_ratio), 5e-3);
  EXPECT_LT(r.energy_rel, 6e-2);
}

TEST(CantileverEfg, EnergyRateBetween20x8And40x16) {
  const double coarse = run_efg(20, 8).energy_rel, fine = run_efg(40, 16).energy_rel;
  const double rate = std::log2(coarse / fine);
  EXPECT_GE(rate, 1.3);
  EXPECT_LE(rate, 1.7);
}

// The cheaper cell rules (the assembly benchmark's gauss:3 and gauss:2): energy error within
// 2 % of the 4 × 4 rule's at 20×8 and 40×16 and the same rate window (a zero-energy mode
// would fail the solve).
TEST(CantileverEfg, CoarserCellRulesKeepTheAccuracyAndRateOf4x4) {
  const double ref_coarse = run_efg(20, 8).energy_rel, ref_fine = run_efg(40, 16).energy_rel;
  for (const int gauss : {3, 2}) {
    const double coarse = run_efg(20, 8, "lagrange", 2.0, gauss).energy_rel;
    const double fine = run_efg(40, 16, "lagrange", 2.0, gauss).energy_rel;
    EXPECT_LT(std::abs(coarse / ref_coarse - 1.0), 2e-2) << gauss << "x" << gauss;
    EXPECT_LT(std::abs(fine / ref_fine - 1.0), 2e-2) << gauss << "x" << gauss;
    const double rate = std::log2(coarse / fine);
    EXPECT_GE(rate, 1.3) << gauss << "x" << gauss;
    EXPECT_LE(rate, 1.7) << gauss << "x" << gauss;
  }
}

// Each weak BC method's accuracy at 20×8: tests/regression/test_efg_options.cpp.

TEST(CantileverEfg, DirectBcsAreRefusedForANonInterpolatingBasis) {
  EXPECT_THROW(run_efg(10, 4, "direct"), InputError);
}

TEST(CantileverEfg, IsMoreAccurateThanQ4OnTheSameNodes) {
  CantileverOptions q4;
  q4.nx = 20;
  q4.ny = 8;
  const auto fem = run_cantilever(q4);
  const auto efg = run_efg(20, 8);
  EXPECT_LT(efg.energy_rel, 0.25 * fem.energy_rel);
  EXPECT_LT(std::abs(1 - efg.tip_deflection_ratio), 0.1 * std::abs(1 - fem.tip_deflection_ratio));
}

}  // namespace
}  // namespace xefg::apps
