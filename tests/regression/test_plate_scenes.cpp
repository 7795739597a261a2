// The plate app's scenes (apps/plate) end to end: the supports take the load, the centre
// deflections sit near the closed forms at the scenes' own resolution (measured figures in
// the bounds' comments), patch and point loads add as superposition says, and bad input is
// an InputError naming file, line and key.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "framework/core/error.hpp"
#include "tests/regression/scene_runner.hpp"

namespace xefg::apps {
namespace {

TEST(PlateScenes, SimplySupportedSquareCarriesItsLoadWithTheCentreNearNavier) {
  const auto s = run(source_dir / "apps/plate/square-simply-supported.toml");
  EXPECT_NEAR(s["load_resultant"].get<double>(), 1.0, 1e-12);
  EXPECT_LT(s["reaction_imbalance"].get<double>(), 1e-9);
  const double w = s["probes"]["centre"]["w"].get<double>();
  EXPECT_NEAR(w / 0.00406235, 1.0, 0.01) << w;
  // Centre moment M_x = 0.0479 q a² (Timoshenko's table, three digits).
  EXPECT_NEAR(s["probes"]["centre"]["moments"][0].get<double>() / 0.0479, 1.0, 0.02);
  EXPECT_TRUE(std::filesystem::exists(last_run_folder / "plate.vtu"));
}

TEST(PlateScenes, ClampedCircleCentreNearTheExactDeflection) {
  const auto s = run(source_dir / "apps/plate/circle-clamped.toml");
  EXPECT_NEAR(s["probes"]["centre"]["w"].get<double>() * 64.0, 1.0, 0.01);
  EXPECT_NEAR(s["reactions"]["edge"].get<double>(), std::numbers::pi, 0.01);  // q π a², on the polygon's area
}

TEST(PlateScenes, PatchAndPointLoadsSuperpose) {
  const std::string scene = (source_dir / "apps/plate/square-simply-supported.toml").string();
  const auto uniform = run(scene);
  const auto patch = run(scene, {"load.q=0", "patch_load=[{min = [0.25, 0.25], max = [0.75, 0.75], q = 4.0}]"});
  const auto point = run(scene, {"load.q=0", "point_load=[{at = [0.5, 0.5], force = 1.0}]"});
  const auto all = run(scene, {"patch_load=[{min = [0.25, 0.25], max = [0.75, 0.75], q = 4.0}]",
                               "point_load=[{at = [0.5, 0.5], force = 1.0}]"});
  // The patch's resultant is 4 × 0.25 (its sides follow the 12 × 12 grid's lines x = 0.25, 0.75).
  EXPECT_NEAR(patch["load_resultant"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(point["load_resultant"].get<double>(), 1.0, 1e-12);
  auto centre = [](const nlohmann::json& s) { return s["probes"]["centre"]["w"].get<double>(); };
  EXPECT_NEAR(centre(all), centre(uniform) + centre(patch) + centre(point), 1e-10 * centre(all));
  // The same resultant nearer the centre deflects it more: point > patch > uniform.
  EXPECT_GT(centre(point), centre(patch));
  EXPECT_GT(centre(patch), centre(uniform));
  // Point load at the centre of a simply supported square: w = 0.01160 P a² / D (Timoshenko §34).
  EXPECT_NEAR(centre(point) / 0.01160, 1.0, 0.03);
}

TEST(PlateScenes, TheMultipliersBoundaryRuleDegreeChangesTheCentreBelowItsDiscretisationError) {
  // output.boundary_degree: the Gauss degree of the w multipliers' edge integrals (default 6), on
  // the clamped circle (curved facets, Nitsche slope). Measured 64 w / (q a^4 / D): 0.996233 (degree 3),
  // 0.996009 (6), 0.996009 (10).
  const std::string scene = (source_dir / "apps/plate/circle-clamped.toml").string();
  const auto low = run(scene, {"output.vtk=false", "output.boundary_degree=3"});
  const auto high = run(scene, {"output.vtk=false", "output.boundary_degree=10"});
  const double a = low["probes"]["centre"]["w"].get<double>(), b = high["probes"]["centre"]["w"].get<double>();
  EXPECT_NE(a, b);
  EXPECT_NEAR(a / b, 1.0, 1e-3);
  EXPECT_NEAR(b * 64.0, 1.0, 0.01);  // the exact q a^4 / (64 D)
}

std::string input_error(const std::vector<std::string>& sets, const char* file = "square-simply-supported.toml") {
  return input_error_of(source_dir / "apps/plate" / file, sets);
}

TEST(PlateScenes, BadInputIsAnInputErrorNamingTheKey) {
  const std::string thickness = input_error({"plate.thickness=0"});
  EXPECT_NE(thickness.find("plate.thickness"), std::string::npos) << thickness;
  const std::string negative = input_error({"plate.thickness=-0.1"});
  EXPECT_NE(negative.find("plate.thickness"), std::string::npos) << negative;
  const std::string linear = input_error({"method.basis_order=1"});
  EXPECT_NE(linear.find("method.basis_order"), std::string::npos) << linear;
  EXPECT_NE(linear.find("basis_order = 2"), std::string::npos) << linear;
  const std::string fem = input_error({"method={type = \"fem-q9\"}"});
  EXPECT_NE(fem.find("method.type"), std::string::npos) << fem;
  const std::string boundary = input_error({"support[0].boundary=\"xmn\""});
  EXPECT_NE(boundary.find("support[0].boundary"), std::string::npos) << boundary;
  EXPECT_NE(boundary.find("xmin"), std::string::npos) << boundary;
  const std::string slope = input_error({"support[0].slope=\"0.1\""});
  EXPECT_NE(slope.find("support[0].slope"), std::string::npos) << slope;
  const std::string none = input_error({"support=[]"});
  EXPECT_NE(none.find("support"), std::string::npos) << none;
  const std::string beta = input_error({"bc.nitsche_factor=0"});
  EXPECT_NE(beta.find("bc.nitsche_factor"), std::string::npos) << beta;
  const std::string method = input_error({"bc.slope=\"penalty\""});
  EXPECT_NE(method.find("bc.slope"), std::string::npos) << method;
  const std::string patch = input_error({"patch_load=[{min = [0.5, 0.5], max = [0.5, 0.7], q = 1.0}]"});
  EXPECT_NE(patch.find("patch_load[0].max"), std::string::npos) << patch;
}

}  // namespace
}  // namespace xefg::apps
