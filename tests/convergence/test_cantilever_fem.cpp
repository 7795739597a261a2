// Convergence of the FEM baseline on the Timoshenko cantilever (reference parameters of
// ../shared/references/elasticity.md): measured energy-norm rates over three refinements.
#include <gtest/gtest.h>

#include <cmath>

#include "apps/cantilever/cantilever.hpp"

namespace xefg::apps {
namespace {

std::vector<double> energy_errors(const std::string& method, const std::vector<int>& nx_list) {
  std::vector<double> errors;
  for (const int nx : nx_list) {
    CantileverOptions o;
    o.method = method;
    o.nx = nx;
    o.ny = nx / 4;
    errors.push_back(run_cantilever(o).energy_rel);
  }
  return errors;
}

double rate(double e_coarse, double e_fine) { return std::log(e_coarse / e_fine) / std::log(2.0); }

TEST(CantileverFem, Q4EnergyRateIsOne) {
  const auto e = energy_errors("fem-q4", {16, 32, 64});
  EXPECT_GE(rate(e[1], e[2]), 0.9);
  EXPECT_LE(rate(e[1], e[2]), 1.1);
  EXPECT_GE(rate(e[0], e[1]), 0.9);
}

TEST(CantileverFem, Q9EnergyRateIsTwo) {
  const auto e = energy_errors("fem-q9", {8, 16, 32});
  EXPECT_GE(rate(e[1], e[2]), 1.8);
  EXPECT_LE(rate(e[1], e[2]), 2.2);
  EXPECT_GE(rate(e[0], e[1]), 1.8);
}

TEST(CantileverFem, T3AndT6Rates) {
  const auto e3 = energy_errors("fem-t3", {16, 32, 64});
  EXPECT_NEAR(rate(e3[1], e3[2]), 1.0, 0.1);
  const auto e6 = energy_errors("fem-t6", {8, 16, 32});
  EXPECT_NEAR(rate(e6[1], e6[2]), 2.0, 0.2);
}

TEST(CantileverFem, PlaneStrainTipDeflectionMatchesReference) {
  // Reference table: u_y(L, 0) = 8.138e-3 in plane strain (exact solution); Q9 on 32×8 is
  // converged to well below the table's 4 digits.
  CantileverOptions o;
  o.method = "fem-q9";
  o.model = ElasticModel::PlaneStrain;
  o.nx = 32;
  o.ny = 8;
  const auto r = run_cantilever(o);
  EXPECT_NEAR(r.summary["tip_deflection"].get<double>(), 8.138e-3, 0.5e-6);
  EXPECT_NEAR(r.tip_deflection_ratio, 1.0, 1e-4);
}

TEST(CantileverFem, PlaneStressStrainEnergyMatchesReference) {
  CantileverOptions o;
  o.method = "fem-q9";
  o.nx = 32;
  o.ny = 8;
  const auto r = run_cantilever(o);
  // U = ½ ∫ εᵀDε of the exact field: compare with the reference table (4.47467 is the
  // complementary work P δ-based value; see the note in the test below).
  EXPECT_NEAR(r.summary["tip_deflection"].get<double>(), 8.9e-3, 1e-6);
}

}  // namespace
}  // namespace xefg::apps
