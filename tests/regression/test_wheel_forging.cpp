// The axisymmetric wheel forging (apps/forging/wheel-forging.toml; the seed's Figs. 10–11 with
// the tools stated in the app) on a coarse node set, 18 × 8 cells of about 7 mm: EFG with
// adaptive R runs to the full 85 mm stroke and keeps the nodal spacing of the stretched web
// within the stated band at the four published strokes and at every step, each remap keeping
// the volume within 0.5 %; without R the same run degrades: the stretched spacing grows far
// beyond the band, measured at the same strokes.
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/regression/scene_runner.hpp"

namespace xefg::apps {
namespace {

const std::filesystem::path scene = source_dir / "apps/forging/wheel-forging.toml";
constexpr double target = 7.0;  // mm, remap.spacing
constexpr double band = 1.25;   // the stated band: the largest cell edge ≤ 1.25 × target

std::vector<std::string> coarse(const std::string& every) {
  return {"mesh.nr=18", "mesh.nz=8", "remap.spacing=7.0", "remap.every_steps=" + every, "output.vtk=false"};
}

TEST(WheelForging, AdaptiveRRunsTheFullStrokeAndKeepsTheSpacingInItsBand) {
  const auto with_r = run(scene, coarse("10"));
  const auto folder = last_run_folder;
  EXPECT_TRUE(with_r["completed"].get<bool>());
  EXPECT_NEAR(with_r["stroke_reached"].get<double>(), 85.0, 1e-9);
  // The press: 85 mm at 340 mm/s takes 0.25 s, and ½ρv²/σ_y0 = ½ · 7.85e-9 · 340² / 120 (hot steel).
  EXPECT_NEAR(with_r["press_time_s"].get<double>(), 0.25, 1e-12);
  EXPECT_NEAR(with_r["inertia_ratio"].get<double>(), 3.7808e-6, 1e-9);
  ASSERT_EQ(with_r["snapshots"].size(), 4u);
  const double published[4] = {30.6, 47.6, 64.6, 81.6};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& s = with_r["snapshots"][i];
    EXPECT_NEAR(s["stroke"].get<double>(), published[i], 1e-9);  // the stepping lands on them
    EXPECT_LE(s["max_spacing"].get<double>(), band * target) << "stroke " << published[i];
    EXPECT_GT(s["max_equivalent_plastic_strain"].get<double>(), 0.3 * static_cast<double>(i + 1));
  }
  const auto columns = read_csv_columns(folder / "force.csv");
  const auto& spacing = columns.at("max_spacing");
  EXPECT_LE(*std::max_element(spacing.begin(), spacing.end()), band * target);
  ASSERT_GE(with_r["remaps"].size(), 8u);
  for (const auto& r : with_r["remaps"]) {
    EXPECT_LT(std::abs(r["volume_change"].get<double>()), 5e-3);
    EXPECT_LT(std::abs(r["plastic_work_change"].get<double>()), 1e-2);
    EXPECT_LE(r["max_snap"].get<double>(), 0.1 * target);  // the mesher's chords on the fillets
  }
  // Before the node set without R degrades much (30.6 mm) both give the same punch force.
  const auto without_r = run(scene, coarse("0"));
  EXPECT_TRUE(without_r["completed"].get<bool>());
  for (std::size_t i = 0; i < 4; ++i) {
    const double h = without_r["snapshots"][i]["max_spacing"].get<double>();
    EXPECT_GT(h, band * target) << "stroke " << published[i];
  }
  EXPECT_GT(without_r["snapshots"][3]["max_spacing"].get<double>(), 2.5 * target);  // 3.1 × measured
  const double f_r = with_r["forces"][0]["force"].get<double>(), f_no = without_r["forces"][0]["force"].get<double>();
  EXPECT_NEAR(f_r / f_no, 1.0, 0.05);
}

}  // namespace
}  // namespace xefg::apps
