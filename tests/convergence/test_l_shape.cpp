// The L-shaped panel under the exact mode-I corner field (apps/solid/l-shape.toml): uniform
// refinement converges in the energy norm at λ/2 ≈ 0.27 in dofs (λ = 0.5444837), for FEM T3
// and EFG linear. The error is the energy difference of a Galerkin projection,
// ‖u − u_h‖_E / ‖u‖_E = √((U − U_h) / U) with the reference's exact U = 4.154544227396
// (plane strain, E = 1, ν = 0.3, A = 1): no quadrature of the singular error is involved.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/io/vtk_output.hpp"
#include "tests/regression/scene_runner.hpp"
#include "tests/support/effectivity.hpp"
#include "tests/support/log_slope.hpp"

namespace xefg::apps {
namespace {

constexpr double exact_energy = 4.154544227396;

struct Level {
  double dofs, error;
};

std::vector<Level> uniform_levels(const std::vector<std::string>& method) {
  std::vector<Level> levels;
  for (const double size : {0.2, 0.1, 0.05, 0.025}) {
    std::vector<std::string> sets{"geometry.size=" + std::to_string(size), "output.vtk=false"};
    sets.insert(sets.end(), method.begin(), method.end());
    const auto summary = run(source_dir / "apps/solid/l-shape.toml", sets);
    const double energy = summary["strain_energy"].get<double>();
    EXPECT_LT(energy, exact_energy) << "a Galerkin projection stores less energy";
    levels.push_back({summary["dofs"].get<double>(), std::sqrt(std::max(exact_energy - energy, 0.0) / exact_energy)});
    std::cerr << method.front() << " size " << size << ": dofs " << levels.back().dofs << ", energy error "
              << levels.back().error << "\n";
  }
  return levels;
}

/// The least-squares slope of −ln e against ln N over the last `count` levels.
double rate(const std::vector<Level>& levels, std::size_t count = 3) {
  std::vector<double> dofs, error;
  for (const Level& l : levels) dofs.push_back(l.dofs), error.push_back(l.error);
  return test::rate_in_dofs(dofs, error, count);
}

TEST(LShapeUniform, FemT3ConvergesAtTheSingularRate) {
  const double r = rate(uniform_levels({"method.type=fem-t3"}));
  std::cerr << "T3 uniform rate " << r << "\n";
  EXPECT_GE(r, 0.22);
  EXPECT_LE(r, 0.32);
}

TEST(LShapeUniform, EfgLinearConvergesAtTheSingularRate) {
  const std::vector<Level> levels = uniform_levels({"method.type=efg", "bc.method=transformation"});
  const double r = rate(levels);
  std::cerr << "EFG linear uniform rate " << r << "\n";
  EXPECT_GE(r, 0.22);
  EXPECT_LE(r, 0.32);
  // At that rate uniform refinement is still above 1 % at 1e6 dofs (measured: about 2.4 %),
  // which the adaptive run reaches at about 2e3 (LShapeAdaptive.EfgLinearDorflerBeatsTheUniformRate).
  const double at_a_million = levels.back().error * std::pow(1e6 / levels.back().dofs, -r);
  std::cerr << "EFG linear uniform, extrapolated to 1e6 dofs: " << at_a_million << "\n";
  EXPECT_GT(at_a_million, 0.01);
}

/// An adaptive run's cycles (from cycles.csv) and summary.
struct AdaptiveRun {
  std::vector<Level> levels;  ///< dofs and the true error (FEM: energy difference; EFG: integrated)
  std::vector<double> effectivity, nodes, energy_difference, quadrature_error;
  nlohmann::json summary;
};

AdaptiveRun adaptive(const std::vector<std::string>& extra, const std::string& size = "0.5") {
  std::vector<std::string> sets{"geometry.size=" + size, "output.vtk=false", "adaptivity.strategy=h",
                                "adaptivity.exact_energy=4.154544227396"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  AdaptiveRun out;
  out.summary = run(source_dir / "apps/solid/l-shape.toml", sets);
  auto c = read_csv_columns(last_run_folder / "cycles.csv");
  for (std::size_t k = 0; k < c["cycle"].size(); ++k) {
    out.levels.push_back({c["dofs"][k], c["true_error"][k]});
    std::cerr << "cycle " << c["cycle"][k] << ": dofs " << c["dofs"][k] << ", estimate " << c["estimate"][k]
              << ", error " << c["true_error"][k] << ", effectivity " << c["effectivity"][k] << ", energy difference "
              << c["energy_difference_error"][k] << "\n";
  }
  out.effectivity = c["effectivity"];
  out.nodes = c["nodes"];
  out.energy_difference = c["energy_difference_error"];
  out.quadrature_error = c["quadrature_error"];
  return out;
}

// H-adaptive FEM T3 with Dörfler marking (θ = 0.3) from the coarse L: the optimal rate 0.5 in
// dofs is recovered (≥ 0.45 over the last three cycles), and the ZZ estimate's effectivity lies
// in [0.7, 1.5] over the last three cycles.
TEST(LShapeAdaptive, FemT3DorflerRecoversTheOptimalRate) {
  const AdaptiveRun a = adaptive({"method.type=fem-t3", "adaptivity.max_cycles=14"});
  ASSERT_GE(a.levels.size(), 6U);
  const double r = rate(a.levels);
  std::cerr << "T3 adaptive rate " << r << "\n";
  EXPECT_GE(r, 0.45);
  test::expect_effectivity_within(a.effectivity);
}

// H-adaptive FEM T6, the same marking: rate ≥ 0.9 over the last six cycles (optimal 1.0; the
// three-cycle rate wanders between 0.92 and 1.05 from cycle 13 on, so six are fitted). The
// consistent P2 recovery under-estimates a quadratic field's error (effectivity about 0.70, as
// GetFEM's ZZ on P2: 0.62–0.70); reported, not asserted.
TEST(LShapeAdaptive, FemT6DorflerRecoversTheQuadraticRate) {
  const AdaptiveRun a = adaptive({"method.type=fem-t6", "adaptivity.max_cycles=24"});
  ASSERT_GE(a.levels.size(), 12U);
  const double r = rate(a.levels, 6);
  std::cerr << "T6 adaptive rate " << r << "\n";
  EXPECT_GE(r, 0.9);
}

// H-adaptive EFG linear (nodes inserted at the bisected edges' midpoints, each support from its
// own local spacing): rate ≥ 0.45 over the last three cycles (measured 0.71 to 3.5e3 dofs:
// EFG's smooth shape functions converge faster than h in the graded zone), 1 % reached, and the
// ZZ estimate (consistent P1 recovery on the background) has an effectivity in [0.7, 1.5] over
// the last three cycles (measured 0.87–0.90). EFG's error is integrated (graded Duffy rule in
// the corner cells), as its Gauss quadrature perturbs the energy identity.
TEST(LShapeAdaptive, EfgLinearDorflerBeatsTheUniformRate) {
  const AdaptiveRun a =
      adaptive({"method.type=efg", "method.spacing=mean", "bc.method=transformation", "adaptivity.max_cycles=34"});
  ASSERT_GE(a.levels.size(), 6U);
  const double r = rate(a.levels);
  std::cerr << "EFG linear adaptive rate " << r << ", error " << a.levels.back().error << " at " << a.levels.back().dofs
            << " dofs\n";
  EXPECT_GE(r, 0.45);
  // 1 % reached with a few thousand dofs (measured 0.58 % at 3.5e3).
  EXPECT_LT(a.levels.back().error, 0.01);
  EXPECT_LT(a.levels.back().dofs, 5000);
  test::expect_effectivity_within(a.effectivity);
}

// The EFG quadratic runs' common claim: rate ≥ 0.9 over the last eight cycles, 0.1 % reached,
// with fewer than max_dofs dofs.
void expect_quadratic_rate_to_a_tenth_of_a_percent(const AdaptiveRun& a, const std::string& label, double max_dofs) {
  const double r = rate(a.levels, 8);
  std::cerr << label << " adaptive rate " << r << ", error " << a.levels.back().error << " at " << a.levels.back().dofs
            << " dofs\n";
  EXPECT_GE(r, 0.9) << label;
  EXPECT_LT(a.levels.back().error, 1e-3) << label;
  EXPECT_LT(a.levels.back().dofs, max_dofs) << label;
}

// H-adaptive EFG quadratic (dilation 3) with the Wendland C2 weight: rate ≥ 0.9 over the last
// eight cycles (optimal 1.0; measured 0.97 from 2.5e3 to 6.4e3 dofs) and the 0.1 % energy error
// reached, at 6.4e3 dofs in 39 cycles (GetFEM P2 needs 2.6e4). The weight matters: the cubic
// spline's breakpoint at half the support is a kink inside the cells that Gauss integrates
// poorly, and its error stalls near 1e-3 (8.6e-4 after 45 cycles, rate 0.25 over the last three;
// the quartic spline stalls at 1.05e-3), while Wendland's single polynomial piece keeps
// converging. The integrated error is the measure (the energy difference turns negative below
// about 0.2 %, Gauss quadrature perturbing the Galerkin projection). Effectivity 1.3-1.5:
// reported, not asserted.
TEST(LShapeAdaptive, EfgQuadraticDorflerReachesATenthOfAPercentAtTheQuadraticRate) {
  const AdaptiveRun a =
      adaptive({"method.type=efg", "method.spacing=mean", "bc.method=transformation", "method.basis_order=2",
                "method.dilation=3", "method.kernel=wendland_c2", "adaptivity.max_cycles=39"});
  ASSERT_EQ(a.levels.size(), 39U);
  expect_quadratic_rate_to_a_tenth_of_a_percent(a, "EFG quadratic", 1e4);
}

// The same problem with the quadratically consistent 3-point integration (qc3: 3 points per cell
// where Gauss takes 25, the quadratic patch test to round-off), each marked cell bisected twice
// per cycle (four children, as GetFEM's red refinement makes) and the shape data kept across
// cycles (reuse_shape_tables): rate ≥ 0.9 over the last eight cycles (measured 1.30), 0.1 %
// reached in 19 cycles (measured 7.1e-4 at 8,742 dofs; 9.8e-4 at 6,586 in 18; one bisection per cycle takes 37
// cycles to 0.1 %, 7.6e-4 at 6,714 dofs in 39, rate 1.16; Gauss 8.9e-4 at 6,358); every cell is
// counted as reused or rebuilt.
TEST(LShapeAdaptive, EfgQuadraticQc3DorflerReachesATenthOfAPercentAtTheQuadraticRate) {
  const AdaptiveRun a =
      adaptive({"method.type=efg", "method.spacing=mean", "bc.method=transformation", "method.basis_order=2",
                "method.dilation=3", "method.kernel=wendland_c2", "method.integration=qc3", "adaptivity.max_cycles=19",
                "adaptivity.bisections=2", "adaptivity.reuse_shape_tables=true"});
  ASSERT_EQ(a.levels.size(), 19U);
  expect_quadratic_rate_to_a_tenth_of_a_percent(a, "EFG quadratic qc3", 1.2e4);
  EXPECT_EQ(a.summary["integration"], "qc3");
  auto c = read_csv_columns(last_run_folder / "cycles.csv");
  for (std::size_t k = 0; k < c["cycle"].size(); ++k)
    EXPECT_EQ(c["reused_cells"][k] + c["rebuilt_cells"][k], c["cells"][k]) << "cycle " << k;
}

// Plane stress takes the same loop and exact field (U = 4.884754673127): T3 recovers the
// optimal rate (measured 0.489) with a ZZ effectivity of 0.89-0.90.
TEST(LShapeAdaptive, PlaneStressT3DorflerRecoversTheOptimalRate) {
  const AdaptiveRun a = adaptive({"method.type=fem-t3", "model=plane_stress", "adaptivity.exact_energy=4.884754673127",
                                  "adaptivity.max_cycles=14"});
  const double r = rate(a.levels);
  std::cerr << "T3 plane-stress adaptive rate " << r << "\n";
  EXPECT_GE(r, 0.45);
  test::expect_effectivity_within(a.effectivity);
}

// T6 with a lumped P1 recovery (recovery_degree = 1, recovery_projection = "lumped"): the
// recovered field cannot follow a quadratic mesh's stress, so the estimate over-counts
// (effectivity 2.8-2.9, measured; asserted above 1.5), yet its indicator still locates the
// error: the rate stays quadratic (≥ 0.9 over the last three cycles; measured 0.92).
TEST(LShapeAdaptive, FemT6WithALumpedP1RecoveryOverEstimatesButKeepsTheQuadraticRate) {
  const AdaptiveRun a = adaptive({"method.type=fem-t6", "adaptivity.recovery_degree=1",
                                  "adaptivity.recovery_projection=lumped", "adaptivity.max_cycles=20"});
  const double r = rate(a.levels);
  std::cerr << "T6 lumped-P1 rate " << r << "\n";
  EXPECT_GE(r, 0.9);
  for (std::size_t k = a.effectivity.size() - 3; k < a.effectivity.size(); ++k)
    EXPECT_GT(a.effectivity[k], 1.5) << "cycle " << k;
}

// Strategy "uniform" bisects every cell each cycle (the cells double): the rate is the singular
// one, in [0.22, 0.32] over the last three cycles (measured 0.26 to 30k dofs), with a ZZ
// effectivity of about 0.7 (GetFEM's ZZ: 0.76 on uniform P1).
TEST(LShapeAdaptive, UniformStrategyConvergesAtTheSingularRate) {
  const AdaptiveRun a = adaptive({"method.type=fem-t3", "adaptivity.strategy=uniform", "adaptivity.max_cycles=9"});
  ASSERT_EQ(a.levels.size(), 9U);
  for (std::size_t k = 1; k < a.levels.size(); ++k) EXPECT_GT(a.levels[k].dofs, 1.8 * a.levels[k - 1].dofs);
  const double r = rate(a.levels);
  std::cerr << "T3 uniform-strategy rate " << r << "\n";
  EXPECT_GE(r, 0.22);
  EXPECT_LE(r, 0.32);
}

// Maximum marking (θ = 0.5: cells with η_K ≥ 0.5 max η) also recovers the optimal T3 rate:
// ≥ 0.45 over the last three cycles.
TEST(LShapeAdaptive, MaximumMarkingRecoversTheOptimalRate) {
  const AdaptiveRun a = adaptive(
      {"method.type=fem-t3", "adaptivity.marking=maximum", "adaptivity.theta=0.5", "adaptivity.max_cycles=16"});
  const double r = rate(a.levels);
  std::cerr << "T3 maximum-marking rate " << r << "\n";
  EXPECT_GE(r, 0.45);
}

// The graded Duffy rule in the corner cells integrates the singular error exactly enough that,
// for a Galerkin projection (T3), it equals the energy difference to 5e-5 relative at every
// cycle (measured at most 1.3e-5: the regular Gauss cells next to the corner cells); plain
// Gauss there under-counts by a few % (the reference's 0.861 against 0.889).
TEST(LShapeAdaptive, TheIntegratedErrorAtTheCornerEqualsTheEnergyDifference) {
  const AdaptiveRun a = adaptive({"method.type=fem-t3", "adaptivity.max_cycles=8"});
  for (std::size_t k = 0; k < a.levels.size(); ++k)
    EXPECT_NEAR(a.quadrature_error[k] / a.energy_difference[k], 1.0, 5e-5) << "cycle " << k;
}

// R at a fixed node count (806 nodes from size 0.1): nodes moved to equidistribute the ZZ
// indicator, three relocations. The energy error falls from the uniform node set's by a factor
// ≥ 2 for T3 (measured 2.3) and ≥ 3 for EFG linear (measured 4.2); the node count is fixed and
// every node of the last cycle's ParaView file lies in the L.
TEST(LShapeRelocation, MovingTheNodesToTheErrorLowersItAtAFixedNodeCount) {
  for (const auto& [method, factor] : std::vector<std::pair<std::vector<std::string>, double>>{
           {{"method.type=fem-t3"}, 2.0},
           // Fewer, longer sweeps (measured 0.130 -> 0.0558 after four relocations, 2.3x).
           {{"method.type=fem-t3", "adaptivity.sweeps=50", "adaptivity.relaxation=0.8"}, 2.0},
           {{"method.type=efg", "method.spacing=mean", "bc.method=transformation"}, 3.0}}) {
    std::vector<std::string> sets{"adaptivity.strategy=r", "adaptivity.max_cycles=4", "output.vtk=true"};
    sets.insert(sets.end(), method.begin(), method.end());
    const AdaptiveRun a = adaptive(sets, "0.1");
    ASSERT_EQ(a.levels.size(), 4U);
    for (const double n : a.nodes) EXPECT_EQ(n, a.nodes.front());
    EXPECT_LT(a.levels.back().error * factor, a.levels.front().error) << method.front();
    const VtkGrid last = read_vtu(last_run_folder / "cycle_003.vtu");
    EXPECT_EQ(static_cast<double>(last.n_points()), a.nodes.back());
    for (const auto& p : last.points) {
      const bool in_square = std::abs(p[0]) <= 1 + 1e-12 && std::abs(p[1]) <= 1 + 1e-12;
      EXPECT_TRUE(in_square && !(p[0] > 1e-12 && p[1] < -1e-12)) << p[0] << ", " << p[1];
    }
    EXPECT_TRUE(std::filesystem::exists(last_run_folder / "adaptivity.pvd"));
  }
}

// The explicit residual estimator drives the same Dörfler loop for T3 and T6 to the optimal
// rates (≥ 0.45 and ≥ 0.9 over the last cycles; measured 0.505 and 1.04). It is not
// calibrated: its effectivity is a mesh- and ν-dependent constant (measured 2.5–2.6 for T3,
// 5.4–6.7 for T6, reported), which the test only requires to be steady for T3 (within 25 %
// over the last three cycles). EFG is refused by name.
TEST(LShapeAdaptive, ResidualEstimatorDrivesFemToTheOptimalRates) {
  const AdaptiveRun t3 = adaptive({"method.type=fem-t3", "adaptivity.estimator=residual", "adaptivity.max_cycles=14"});
  std::cerr << "T3 residual-driven rate " << rate(t3.levels) << "\n";
  EXPECT_GE(rate(t3.levels), 0.45);
  const auto last = t3.effectivity.end() - 3;
  const auto [lo, hi] = std::minmax_element(last, t3.effectivity.end());
  EXPECT_LT(*hi / *lo, 1.25);
  const AdaptiveRun t6 = adaptive({"method.type=fem-t6", "adaptivity.estimator=residual", "adaptivity.max_cycles=24"});
  std::cerr << "T6 residual-driven rate " << rate(t6.levels, 6) << "\n";
  EXPECT_GE(rate(t6.levels, 6), 0.9);
  try {
    run(source_dir / "apps/solid/l-shape.toml",
        {"adaptivity.strategy=h", "adaptivity.estimator=residual", "method.type=efg", "bc.method=transformation"});
    ADD_FAILURE() << "EFG with the residual estimator ran";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("estimator"), std::string::npos) << e.what();
  }
}

// The node budget stops the loop with the reached estimate (stop "budget"); theta = 0 is refused.
TEST(LShapeAdaptive, TheNodeBudgetStopsTheLoopAndThetaZeroIsRefused) {
  const AdaptiveRun a = adaptive(
      {"method.type=fem-t3", "adaptivity.max_cycles=50", "adaptivity.target=1e-6", "adaptivity.max_nodes=300"});
  EXPECT_EQ(a.summary["adaptivity"]["stop"], "budget");
  EXPECT_LE(a.summary["nodes"].get<int>(), 300);
  EXPECT_GT(a.summary["adaptivity"]["estimate"].get<double>(), 1e-6);
  try {
    run(source_dir / "apps/solid/l-shape.toml", {"adaptivity.strategy=h", "adaptivity.theta=0"});
    ADD_FAILURE() << "theta = 0 ran";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("theta"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace xefg::apps
