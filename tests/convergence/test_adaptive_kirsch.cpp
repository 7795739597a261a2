// H-adaptive FEM T3 on the Kirsch plate (apps/solid/kirsch.toml, a smooth problem with a curved
// boundary): new nodes on the hole land on the circle (the scene's arc projects them), the
// Dörfler loop converges at the optimal 0.5 in dofs (≥ 0.45 over the last three cycles), and the
// ZZ estimate's effectivity lies in [0.7, 1.5] over the last three cycles (measured 0.947). The
// error is the exact solution's, integrated on the cells.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "framework/io/vtk_output.hpp"
#include "tests/regression/scene_runner.hpp"

namespace xefg::apps {
namespace {

TEST(KirschAdaptive, T3DorflerConvergesOptimallyWithACalibratedEstimateAndNodesOnTheHole) {
  run(source_dir / "apps/solid/kirsch.toml", {"geometry.size=2.0", "method.type=fem-t3", "adaptivity.strategy=h",
                                              "adaptivity.max_cycles=12", "output.vtk=true"});
  auto columns = read_csv_columns(last_run_folder / "cycles.csv");
  const std::vector<double> dofs = columns["dofs"], error = columns["true_error"], effectivity = columns["effectivity"];
  ASSERT_EQ(dofs.size(), 12U);
  const std::size_t n = dofs.size();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = n - 3; k < n; ++k) {
    const double x = std::log(dofs[k]), y = -std::log(error[k]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double rate = (3 * sxy - sx * sy) / (3 * sxx - sx * sx);
  std::cerr << "Kirsch T3 adaptive rate " << rate << "\n";
  EXPECT_GE(rate, 0.45);
  for (std::size_t k = n - 3; k < n; ++k) {
    EXPECT_GE(effectivity[k], 0.7) << "cycle " << k;
    EXPECT_LE(effectivity[k], 1.5) << "cycle " << k;
  }
  // Bisection keeps the node indices and appends the new nodes: none of those is inside the hole
  // (the mesher's own boundary nodes lie on the arc's chords), and some are on the circle.
  const VtkGrid first = read_vtu(last_run_folder / "cycle_000.vtu");
  const VtkGrid last = read_vtu(last_run_folder / "cycle_011.vtu");
  int on_circle = 0;
  for (std::size_t i = first.n_points(); i < last.n_points(); ++i) {
    const double r = std::hypot(last.points[i][0], last.points[i][1]);
    EXPECT_GE(r, 1.0 - 1e-12) << last.points[i][0] << ", " << last.points[i][1];
    on_circle += std::abs(r - 1.0) < 1e-12;
  }
  EXPECT_GT(on_circle, 4) << "new hole nodes are on the circle";
}

}  // namespace
}  // namespace xefg::apps
