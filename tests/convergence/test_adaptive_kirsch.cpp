// H-adaptive FEM T3 and EFG linear on the Kirsch plate (apps/solid/kirsch.toml, a smooth problem
// with a curved boundary): every node of the hole lies on the circle (the mesher's and the new
// ones), the Dörfler loop converges at the optimal 0.5 in dofs (≥ 0.45), and the ZZ estimate's
// effectivity lies in [0.7, 1.5] over the last three cycles. The error is the exact solution's,
// integrated on the cells.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "framework/io/vtk_output.hpp"
#include "tests/regression/scene_runner.hpp"
#include "tests/support/effectivity.hpp"
#include "tests/support/log_slope.hpp"

namespace xefg::apps {
namespace {

TEST(KirschAdaptive, T3DorflerConvergesOptimallyWithACalibratedEstimateAndNodesOnTheHole) {
  run(source_dir / "apps/solid/kirsch.toml", {"geometry.size=2.0", "method.type=fem-t3", "adaptivity.strategy=h",
                                              "adaptivity.max_cycles=12", "output.vtk=true"});
  auto columns = read_csv_columns(last_run_folder / "cycles.csv");
  ASSERT_EQ(columns["dofs"].size(), 12U);
  const double rate = test::rate_in_dofs(columns["dofs"], columns["true_error"], 3);
  std::cerr << "Kirsch T3 adaptive rate " << rate << "\n";  // measured 0.504, effectivity 0.947
  EXPECT_GE(rate, 0.45);
  test::expect_effectivity_within(columns["effectivity"]);
  // Bisection keeps the node indices and appends the new nodes: none is inside the hole, and the
  // hole's nodes (the mesher's, snapped to the arc, and the new ones) are on the circle: more
  // of them after refinement.
  const auto on_circle = [](const VtkGrid& grid) {
    int count = 0;
    for (const auto& x : grid.points) {
      const double r = std::hypot(x[0], x[1]);
      EXPECT_GE(r, 1.0 - 1e-12) << x[0] << ", " << x[1];
      count += std::abs(r - 1.0) < 1e-12;
    }
    return count;
  };
  const int first = on_circle(read_vtu(last_run_folder / "cycle_000.vtu"));
  EXPECT_GT(first, 12) << "the mesher's hole nodes are on the circle";
  EXPECT_GT(on_circle(read_vtu(last_run_folder / "cycle_011.vtu")), first + 4) << "new hole nodes are on the circle";
}

TEST(KirschAdaptive, EfgLinearWithNitscheConvergesWithACalibratedEstimate) {
  // The symmetry lines take Nitsche's method: the transformation method (collocation at the
  // nodes) misses the term of the boundary's traction between the nodes and does not converge
  // here (errors 0.5-0.9 % under uniform refinement, measured), see the note in
  // framework/assembly/nodal_bcs.cpp.
  run(source_dir / "apps/solid/kirsch.toml",
      {"geometry.size=2.0", "method.type=efg", "method.spacing=mean", "bc.method=nitsche", "adaptivity.strategy=h",
       "adaptivity.max_cycles=12", "output.vtk=false"});
  auto columns = read_csv_columns(last_run_folder / "cycles.csv");
  ASSERT_EQ(columns["dofs"].size(), 12U);
  // Measured: 0.52 over the last six cycles (0.42-0.56 over three: the error steps unevenly),
  // 0.45 % -> 0.17 % in all; effectivity 0.83-0.85.
  const double rate = test::rate_in_dofs(columns["dofs"], columns["true_error"], 6);
  std::cerr << "Kirsch EFG linear adaptive rate " << rate << "\n";
  EXPECT_GE(rate, 0.45);
  EXPECT_LT(columns["true_error"].back(), 0.5 * columns["true_error"].front());
  test::expect_effectivity_within(columns["effectivity"]);
}

}  // namespace
}  // namespace xefg::apps
