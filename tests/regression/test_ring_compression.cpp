// The ring-compression test (Male & Cockcroft 1964): a 6 : 3 : 2 ring pressed between flat
// platens. Without friction the compression is homogeneous, so every radius grows by
// √(h0/h) exactly (the inner one included); with high friction (μ = 0.3) the inner wall
// bulges inwards and the inner diameter shrinks, the calibration charts' signature.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/regression/scene_runner.hpp"

namespace xefg::apps {
namespace {

const std::filesystem::path scene = source_dir / "apps/forging/ring-compression.toml";

TEST(RingCompression, FrictionlessInnerDiameterGrowsAsInHomogeneousCompression) {
  const auto s = run(scene, {"geometry.friction=0.0", "geometry.reduction=0.3"});
  EXPECT_TRUE(s["completed"].get<bool>());
  // r/r0 = √(h0/h) up to the elastic volume change (J ≈ 1 − 1.4e-3 at these stresses).
  EXPECT_NEAR(s["min_radius"].get<double>() / (15.0 / std::sqrt(0.7)), 1.0, 2e-3);
  EXPECT_NEAR(s["max_radius"].get<double>() / (30.0 / std::sqrt(0.7)), 1.0, 2e-3);
}

TEST(RingCompression, HighFrictionShrinksTheInnerDiameter) {
  const auto s = run(scene, {"geometry.friction=0.3"});
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_LT(s["inner_diameter_change"].get<double>(), 0.0);
  // The friction hill raises the force above the frictionless one at the same reduction.
  const auto frictionless = run(scene, {"geometry.friction=0.0"});
  EXPECT_GT(s["final_force"].get<double>(), 1.05 * frictionless["final_force"].get<double>());
  EXPECT_GT(frictionless["inner_diameter_change"].get<double>(), 0.0);
}

// Friction on a meshfree body: EFG (linear MLS, transformation BC, contact at the nodes) with
// μ = 0.3 gives FE's answer. Measured: inner diameter −33.50 % against −33.67 %, and forces
// within 2.6 % (at 20 %) and 0.01 % (at 40 %).
TEST(RingCompression, EfgWithFrictionAgreesWithFem) {
  const auto fe = run(scene, {"geometry.friction=0.3"});
  const auto efg = run(scene, {"geometry.friction=0.3", "method.type=\"efg\"", "bc.method=\"transformation\""});
  EXPECT_TRUE(efg["completed"].get<bool>());
  EXPECT_NEAR(efg["inner_diameter_change"].get<double>(), fe["inner_diameter_change"].get<double>(), 5e-3);
  ASSERT_EQ(efg["forces"].size(), fe["forces"].size());
  for (std::size_t i = 0; i < fe["forces"].size(); ++i)
    EXPECT_NEAR(efg["forces"][i]["force"].get<double>() / fe["forces"][i]["force"].get<double>(), 1.0, 0.04) << i;
}

}  // namespace
}  // namespace xefg::apps
