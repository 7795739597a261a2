// The axisymmetric wheel forging (apps/forging/wheel-forging.toml; the seed's Figs. 10–11 with
// the tools stated in the app) on a coarse node set, 18 × 8 cells of about 7 mm: EFG with
// adaptive R runs the first 68 mm of the 85 mm stroke and keeps the nodal spacing of the
// stretched web within the stated band at the first three published strokes and at every step,
// each remap keeping the volume within 0.5 %; without R the same run degrades: the stretched
// spacing leaves the band, measured at the first two strokes (the first 50 mm). Explicit
// dynamics with R over the same 50 mm follows the Newton run's punch force (stored in
// tests/regression/data). The full stroke is the papers/ run (papers/lsdyna-meshfree-2009).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "tests/regression/scene_runner.hpp"

namespace xefg::apps {
namespace {

const std::filesystem::path scene = source_dir / "apps/forging/wheel-forging.toml";
constexpr double target = 7.0;  // mm, remap.spacing
constexpr double band = 1.25;   // the stated band: the largest cell edge ≤ 1.25 × target

std::vector<std::string> coarse(const std::string& every) {
  return {"mesh.nr=18", "mesh.nz=8", "remap.spacing=7.0", "remap.every_steps=" + every, "output.vtk=false"};
}

/// The first 50 mm of the stroke (the published 30.6 and 47.6 mm), with the full run's steps in
/// mm (the step limits are fractions of the stroke: 0.001 and 0.005 of 85 mm), so that the run
/// is the full run's beginning at 45 % of its cost.
std::vector<std::string> first_50_mm(std::vector<std::string> sets) {
  sets.insert(sets.end(), {"geometry.stroke=50.0", "steps.initial_step=0.0017", "steps.max_step=0.0085"});
  return sets;
}

/// The first 68 mm (the published 30.6, 47.6 and 64.6 mm), the same steps in mm: 0.085 and
/// 0.425 mm are 0.00125 and 0.00625 of 68 mm exactly.
std::vector<std::string> first_68_mm(std::vector<std::string> sets) {
  sets.insert(sets.end(), {"geometry.stroke=68.0", "steps.initial_step=0.00125", "steps.max_step=0.00625"});
  return sets;
}

/// The Newton run's punch force at the reported strokes, stroke → N: the first test's run
/// (with R), measured on this project's 2-core machine on 2026-12-22 and stored in
/// tests/regression/data/wheel_forging_newton_forces.csv; re-measured on 2026-12-25 after the
/// finite-strain tangent became one stacked product (the same sum in another order): the forces
/// moved by +0.05, +0.01, −0.08, +0.64 and +0.06 %, the late stroke's through the remaps' nodes. That test keeps its
/// run within 0.5 % of them (so they cannot drift unseen); the explicit test compares with them within 3 %.
std::map<double, double> newton_forces() {
  const auto columns = read_csv_columns(source_dir / "tests/regression/data/wheel_forging_newton_forces.csv");
  std::map<double, double> out;
  for (std::size_t i = 0; i < columns.at("stroke_mm").size(); ++i)
    out[columns.at("stroke_mm")[i]] = columns.at("force_N")[i];
  EXPECT_EQ(out.size(), 5u);
  return out;
}

/// The run's reported forces at the stored Newton forces' strokes (five for the full stroke,
/// fewer for a shorter run), within a relative tolerance; `expected` compared.
void expect_newton_forces(const nlohmann::json& summary, double tolerance, std::size_t expected) {
  const auto reference = newton_forces();
  std::size_t compared = 0;
  for (const auto& f : summary["forces"]) {
    const double d = f["stroke"].get<double>();
    const auto it = reference.lower_bound(d - 1e-9);
    if (it == reference.end() || std::abs(it->first - d) > 1e-9) continue;
    ++compared;
    EXPECT_NEAR(f["force"].get<double>() / it->second, 1.0, tolerance) << "stroke " << d;
  }
  EXPECT_EQ(compared, expected);
}

constexpr double published[4] = {30.6, 47.6, 64.6, 81.6};  // mm, the seed's Figs. 10-11

/// The spacing band at the first `count` published strokes.
void expect_spacing_band(const nlohmann::json& summary, std::size_t count) {
  ASSERT_EQ(summary["snapshots"].size(), count);
  for (std::size_t i = 0; i < count; ++i) {
    const auto& s = summary["snapshots"][i];
    EXPECT_NEAR(s["stroke"].get<double>(), published[i], 1e-9);  // the stepping lands on them
    EXPECT_LE(s["max_spacing"].get<double>(), band * target) << "stroke " << published[i];
    EXPECT_GT(s["max_equivalent_plastic_strain"].get<double>(), 0.3 * static_cast<double>(i + 1));
  }
}

TEST(WheelForging, AdaptiveRKeepsTheSpacingInItsBandOverTheFirst68mm) {
  // Measured on 2026-12-25 against the full run's stored forces: +0.13, −0.09, +0.01 % at 30.6,
  // 47.6 and 64.6 mm (the step limits in mm are the full run's up to round-off); 18 remaps.
  const auto with_r = run(scene, first_68_mm(coarse("10")));
  const auto folder = last_run_folder;
  EXPECT_TRUE(with_r["completed"].get<bool>());
  EXPECT_NEAR(with_r["stroke_reached"].get<double>(), 68.0, 1e-9);
  // The press: 68 mm at 340 mm/s takes 0.2 s, and ½ρv²/σ_y0 = ½ · 7.85e-9 · 340² / 120 (hot steel).
  EXPECT_NEAR(with_r["press_time_s"].get<double>(), 0.2, 1e-12);
  EXPECT_NEAR(with_r["inertia_ratio"].get<double>(), 3.7808e-6, 1e-9);
  expect_spacing_band(with_r, 3);
  expect_newton_forces(with_r, 0.005, 3);
  const auto columns = read_csv_columns(folder / "force.csv");
  const auto& spacing = columns.at("max_spacing");
  EXPECT_LE(*std::max_element(spacing.begin(), spacing.end()), band * target);
  ASSERT_GE(with_r["remaps"].size(), 8u);
  for (const auto& r : with_r["remaps"]) {
    EXPECT_LT(std::abs(r["volume_change"].get<double>()), 5e-3);
    EXPECT_LT(std::abs(r["plastic_work_change"].get<double>()), 1e-2);
    EXPECT_LE(r["max_snap"].get<double>(), 0.1 * target);  // the mesher's chords on the fillets
  }
  // Without R, over the first 50 mm: the spacing leaves the band by 30.6 mm and goes on growing;
  // before the node set degrades much (30.6 mm) both give the same punch force.
  const auto without_r = run(scene, first_50_mm(coarse("0")));
  EXPECT_TRUE(without_r["completed"].get<bool>());
  ASSERT_EQ(without_r["snapshots"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const double h = without_r["snapshots"][i]["max_spacing"].get<double>();
    EXPECT_GT(h, band * target) << "stroke " << published[i];
  }
  EXPECT_GT(without_r["snapshots"][1]["max_spacing"].get<double>(),
            1.1 * without_r["snapshots"][0]["max_spacing"].get<double>());
  const double f_r = with_r["forces"][0]["force"].get<double>(), f_no = without_r["forces"][0]["force"].get<double>();
  EXPECT_NEAR(f_r / f_no, 1.0, 0.05);
}

// The same forging by explicit dynamics (the leapfrog with a lumped mass, LS-DYNA's way) with
// adaptive R: the press's 0.25 s with the density scaled by 1000 (½ρv²/σ_y0 = 3.8e-3 then),
// the velocity carried to each new node set by MLS. Over the first 50 mm (the full stroke is the
// papers/ run: measured there on this node set −1.2 / −0.3 / −0.4 / +0.5 % at the four strokes,
// −0.2 % at 85 mm; 16197 steps and 19 remaps in 83 s, the Newton run 163 s) it keeps the spacing
// band, and its punch force (the end value of the least-squares line over each record
// interval) follows the Newton run's; energy balance 2.9e-4, E_kin / E_int ≤ 2.1 % over the
// full stroke.
TEST(WheelForging, ExplicitDynamicsWithAdaptiveRFollowsTheNewtonForce) {
  auto sets = first_50_mm(coarse("10"));
  sets.insert(sets.end(), {"dynamics.driver=\"explicit\"", "dynamics.mass_scaling=1e3"});
  const auto s = run(scene, sets);
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_NEAR(s["stroke_reached"].get<double>(), 50.0, 1e-9);
  EXPECT_NEAR(s["explicit"]["duration_s"].get<double>(), 50.0 / 340.0, 1e-12);  // stroke / punch speed
  expect_spacing_band(s, 2);
  expect_newton_forces(s, 0.03, 2);
  ASSERT_GE(s["remaps"].size(), 4u);
  for (const auto& r : s["remaps"]) EXPECT_LT(std::abs(r["volume_change"].get<double>()), 5e-3);
  EXPECT_LT(s["explicit"]["energy_balance_error"].get<double>(), 1e-3);
  EXPECT_LT(s["explicit"]["max_kinetic_to_internal"].get<double>(), 0.05);
}

}  // namespace
}  // namespace xefg::apps
