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

double rate(double e_coarse, double e_fine) {
  return std::log(e_coarse / e_fine) / std::log(2.0);
}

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
  EXPECT_NEAR(r.summary["ux_top_tip"].get<double>(), -1.456e-3, 0.5e-6);  // u_x(L, D/2)
}

TEST(CantileverFem, PlaneStressReferenceValues) {
  // Reference table, plane stress: u_y(L, 0) = 8.9000e-3, u_x(L, D/2) = -1.600e-3,
  // U = ½ ∫ εᵀDε = P²L³/(6EI) + 0.6 P²L/(GD) = 4.474667. For a Galerkin solution
  // U_h ≈ U (1 − e_E²); Q9 on 32×8 has e_E = 1.3e-3, so U_h is low by ≈ 1e-5.
  CantileverOptions o;
  o.method = "fem-q9";
  o.nx = 32;
  o.ny = 8;
  const auto r = run_cantilever(o);
  EXPECT_NEAR(r.summary["tip_deflection"].get<double>(), 8.9e-3, 1e-6);
  EXPECT_NEAR(r.summary["ux_top_tip"].get<double>(), -1.600e-3, 0.5e-6);
  EXPECT_NEAR(r.strain_energy, 4.474667, 2e-5);
  EXPECT_LT(r.strain_energy, 4.474667);  // Galerkin: the discrete solution is too stiff
}

TEST(CantileverFem, DistortedMeshesDegradeQ4AndQ9AndQ9StaysFarAhead) {
  // The seed paper's Fig. 6 effect for FEM: 20×8 with interior nodes perturbed by 40 % of the
  // spacing. The energy error grows for both elements (measured 1.50× for each: distortion
  // costs the same fraction of each element's error); the tip ratio stays a valid
  // approximation (> 0.8, measured 0.963 for Q4); and the quadratic element keeps its
  // order-of-magnitude lead (second against first order: measured 0.0027 against 0.196).
  CantileverOptions o;
  o.nx = 20;
  o.ny = 8;
  double distorted_energy[2] = {0.0, 0.0};
  int i = 0;
  for (const char* method : {"fem-q4", "fem-q9"}) {
    o.method = method;
    o.perturbation = 0.0;
    const double regular = run_cantilever(o).energy_rel;
    o.perturbation = 0.4;
    const auto distorted = run_cantilever(o);
    EXPECT_GT(distorted.energy_rel, 1.1 * regular) << method;
    EXPECT_GT(distorted.tip_deflection_ratio, 0.8) << method;
    distorted_energy[i++] = distorted.energy_rel;
  }
  EXPECT_LT(distorted_energy[1], 0.05 * distorted_energy[0]);
}

}  // namespace
}  // namespace xefg::apps
