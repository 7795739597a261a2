// Kirsch plate (quarter model, exact tractions, CGAL mesh refined towards the hole):
// σ_xx(0, a) against 3σ₀ and energy-error convergence, EFG and T6 FEM.
#include <gtest/gtest.h>

#include <cmath>

#include "apps/plate_hole/plate_hole.hpp"
#include "meshfree/register_meshfree.hpp"

namespace xefg::apps {
namespace {

nlohmann::json run(const MethodInfo& method, double size, BcMethod bc) {
  PlateHoleOptions o;
  o.method = method;
  o.mesh_size = size;
  o.bc.method = bc;
  return run_plate_hole(o);
}

MethodInfo efg() {
  MlsOptions m;
  m.dilation = 2.0;
  return efg_method(m, 5);
}

TEST(PlateHole, EfgStressConcentrationWithinTwoPercent) {
  const auto r = run(efg(), 0.25, BcMethod::Lagrange);
  EXPECT_NEAR(r["stress_concentration_ratio"].get<double>(), 1.0, 0.02);
}

TEST(PlateHole, EfgEnergyErrorFallsWithRefinement) {
  const double e1 = run(efg(), 1.0, BcMethod::Nitsche)["errors"]["energy_rel"].get<double>();
  const double e2 = run(efg(), 0.5, BcMethod::Nitsche)["errors"]["energy_rel"].get<double>();
  // Measured 1.7 (1.0 → 0.5); asymptotically ≥ 1 for a linear basis.
  EXPECT_GT(std::log2(e1 / e2), 1.0);
}

TEST(PlateHole, T6EnergyRateAndStressConcentration) {
  const auto coarse = run(fem_method("fem-t6"), 0.5, BcMethod::Direct);
  const auto fine = run(fem_method("fem-t6"), 0.25, BcMethod::Direct);
  // Measured 1.7: the polygonal hole (chords) limits T6 below its smooth-case rate 2.
  EXPECT_GT(std::log2(coarse["errors"]["energy_rel"].get<double>() / fine["errors"]["energy_rel"].get<double>()), 1.4);
  EXPECT_NEAR(fine["stress_concentration_ratio"].get<double>(), 1.0, 0.03);
}

}  // namespace
}  // namespace xefg::apps

namespace xefg::apps {
namespace {

TEST(PlateHole, EfgOnACulledAndClippedBackgroundGrid) {
  MlsOptions m;
  MethodInfo method = efg_method(m, 4, "background", 0.2);
  const auto r = run(method, 0.25, BcMethod::Nitsche);
  EXPECT_EQ(r["integration"].get<std::string>(), "background-grid");
  EXPECT_NEAR(r["stress_concentration_ratio"].get<double>(), 1.0, 0.02);
  EXPECT_LT(r["errors"]["energy_rel"].get<double>(), 1e-2);
}

}  // namespace
}  // namespace xefg::apps
