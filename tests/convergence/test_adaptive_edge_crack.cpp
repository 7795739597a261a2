// The edge-crack plate without enrichment (apps/solid/edge-crack-half.toml: the upper half of
// Moës, Dolbow & Belytschko's plate, the crack as a free edge, the ligament on symmetry), the
// comparison case for X-FEM: the r^(-1/2) tip field caps uniform refinement at rate 0.25 in
// dofs, H-adaptive refinement restores the optimal rate (measured on the ZZ estimate: there is
// no exact field), and K_I by the half-model interaction integral converges to the handbook's
// 9.372 (Brown & Srawley; Tada's other form gives 9.335: the reference is uncertain by ~0.4 %).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "tests/regression/scene_runner.hpp"
#include "tests/support/log_slope.hpp"

namespace xefg::apps {
namespace {

constexpr double K_I_reference = 9.372;

struct CrackRun {
  double rate = 0.0;      ///< of the estimate, over the last six cycles
  double K_I = 0.0;       ///< at the last cycle
  double dofs = 0.0;      ///< at the last cycle
  double K_I_json = 0.0;  ///< summary.json's K_I (the last cycle's)
};

CrackRun run_crack(const std::vector<std::string>& method, const std::string& strategy, int cycles) {
  std::vector<std::string> sets{"output.vtk=false", "adaptivity.strategy=" + strategy,
                                "adaptivity.max_cycles=" + std::to_string(cycles)};
  sets.insert(sets.end(), method.begin(), method.end());
  const auto summary = run(source_dir / "apps/solid/edge-crack-half.toml", sets);
  auto c = read_csv_columns(last_run_folder / "cycles.csv");
  EXPECT_EQ(c["dofs"].size(), static_cast<std::size_t>(cycles));
  CrackRun out;
  out.rate = test::rate_in_dofs(c["dofs"], c["estimate"], std::min<std::size_t>(6, c["dofs"].size()));
  out.K_I = c["K_I"].back();
  out.dofs = c["dofs"].back();
  out.K_I_json = summary["K_I"].get<double>();
  EXPECT_EQ(summary["crack_tips"][0]["K_II"].get<double>(), 0.0) << "mode I by symmetry";
  std::cerr << method.front() << " " << strategy << ": estimate rate " << out.rate << ", K_I " << out.K_I << " at "
            << out.dofs << " dofs\n";
  return out;
}

double K_error(double K) {
  return std::abs(K / K_I_reference - 1.0);
}

TEST(EdgeCrackAdaptive, UniformRefinementIsCappedByTheTipSingularity) {
  // Measured: rate 0.24 over the last six cycles (theory 0.25), K_I 2.6 % low at 1.4e4 dofs.
  const CrackRun u = run_crack({"method.type=fem-t3"}, "uniform", 6);
  EXPECT_LE(u.rate, 0.32);
  EXPECT_GT(K_error(u.K_I), 0.02);
  EXPECT_GT(u.dofs, 1e4);
}

TEST(EdgeCrackAdaptive, HAdaptiveFemAndEfgRecoverTheOptimalRateAndK) {
  // Measured over the last six cycles: T3 0.48 (K_I 0.18 % low at 9.5e3 dofs), T6 1.33 (0.08 %
  // at 3.2e3), EFG linear 0.85 (0.13 % at 1.4e3: the ligament's symmetry by the transformation
  // method, whose miss between the nodes still converges here).
  const CrackRun t3 = run_crack({"method.type=fem-t3"}, "h", 24);
  EXPECT_GE(t3.rate, 0.45);
  EXPECT_LT(K_error(t3.K_I), 5e-3);
  EXPECT_LT(t3.dofs, 1e4);
  const CrackRun t6 = run_crack({"method.type=fem-t6"}, "h", 24);
  EXPECT_GE(t6.rate, 0.9);
  EXPECT_LT(K_error(t6.K_I), 5e-3);
  const CrackRun efg = run_crack({"method.type=efg", "bc.method=transformation", "method.spacing=mean"}, "h", 24);
  EXPECT_GE(efg.rate, 0.45);
  EXPECT_LT(K_error(efg.K_I), 5e-3);
  EXPECT_LT(efg.dofs, t3.dofs / 4) << "EFG reaches it with fewer dofs";
  for (const CrackRun* r : {&t3, &t6, &efg}) EXPECT_EQ(r->K_I_json, r->K_I);
}

}  // namespace
}  // namespace xefg::apps
