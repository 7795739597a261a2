// The L-shaped panel under the exact mode-I corner field (apps/solid/l-shape.toml): uniform
// refinement converges in the energy norm at λ/2 ≈ 0.27 in dofs (λ = 0.5444837), for FEM T3
// and EFG linear. The error is the energy difference of a Galerkin projection,
// ‖u − u_h‖_E / ‖u‖_E = √((U − U_h) / U) with the reference's exact U = 4.154544227396
// (plane strain, E = 1, ν = 0.3, A = 1): no quadrature of the singular error is involved.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "framework/core/error.hpp"
#include "tests/regression/scene_runner.hpp"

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
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const std::size_t first = levels.size() - count;
  for (std::size_t k = first; k < levels.size(); ++k) {
    const double x = std::log(levels[k].dofs), y = -std::log(levels[k].error);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const auto n = static_cast<double>(count);
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

TEST(LShapeUniform, FemT3ConvergesAtTheSingularRate) {
  const double r = rate(uniform_levels({"method.type=fem-t3"}));
  std::cerr << "T3 uniform rate " << r << "\n";
  EXPECT_GE(r, 0.22);
  EXPECT_LE(r, 0.32);
}

TEST(LShapeUniform, EfgLinearConvergesAtTheSingularRate) {
  const double r = rate(uniform_levels({"method.type=efg", "bc.method=transformation"}));
  std::cerr << "EFG linear uniform rate " << r << "\n";
  EXPECT_GE(r, 0.22);
  EXPECT_LE(r, 0.32);
}

/// An adaptive run's cycles (from cycles.csv) and summary.
struct AdaptiveRun {
  std::vector<Level> levels;
  std::vector<double> effectivity;
  nlohmann::json summary;
};

AdaptiveRun adaptive(const std::vector<std::string>& extra) {
  std::vector<std::string> sets{"geometry.size=0.5", "output.vtk=false", "adaptivity.strategy=h",
                                "adaptivity.exact_energy=4.154544227396"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  AdaptiveRun out;
  out.summary = run(source_dir / "apps/solid/l-shape.toml", sets);
  std::ifstream in(last_run_folder / "cycles.csv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<double> cells;
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(std::stod(cell));
    // cycle, nodes, cells, dofs, estimate, true_error, effectivity, ...
    out.levels.push_back({cells.at(3), cells.at(5)});
    out.effectivity.push_back(cells.at(6));
    std::cerr << "cycle " << cells.at(0) << ": dofs " << cells.at(3) << ", estimate " << cells.at(4) << ", error "
              << cells.at(5) << ", effectivity " << cells.at(6) << "\n";
  }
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
  for (std::size_t k = a.effectivity.size() - 3; k < a.effectivity.size(); ++k) {
    EXPECT_GE(a.effectivity[k], 0.7) << "cycle " << k;
    EXPECT_LE(a.effectivity[k], 1.5) << "cycle " << k;
  }
}

// H-adaptive FEM T6, the same marking: rate ≥ 0.9 over the last six cycles (optimal 1.0; the
// three-cycle rate wanders between 0.92 and 1.05 from cycle 13 on, so six are fitted). The P1
// recovery over-estimates a quadratic field's error (effectivity about 2.9), which a P2
// recovery would fix; reported, not asserted.
TEST(LShapeAdaptive, FemT6DorflerRecoversTheQuadraticRate) {
  const AdaptiveRun a = adaptive({"method.type=fem-t6", "adaptivity.max_cycles=24"});
  ASSERT_GE(a.levels.size(), 12U);
  const double r = rate(a.levels, 6);
  std::cerr << "T6 adaptive rate " << r << "\n";
  EXPECT_GE(r, 0.9);
}

// H-adaptive EFG linear (nodes inserted at the bisected edges' midpoints, each support from its
// own local spacing): rate ≥ 0.45 over the last three cycles. Measured about 1.0 from 400 to
// 2,300 dofs, with the Gauss-quadrature error agreeing with the energy difference to 2 %; the
// ZZ estimate (P1 recovery on the background) over-estimates EFG's error there (effectivity
// 1.25 → 1.7), so it is reported, not asserted (an MLS recovery is the planned remedy).
TEST(LShapeAdaptive, EfgLinearDorflerBeatsTheUniformRate) {
  const AdaptiveRun a = adaptive({"method.type=efg", "bc.method=transformation", "adaptivity.max_cycles=16"});
  ASSERT_GE(a.levels.size(), 6U);
  const double r = rate(a.levels);
  std::cerr << "EFG linear adaptive rate " << r << "\n";
  EXPECT_GE(r, 0.45);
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
