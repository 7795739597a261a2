// The shell app's obstacle-course scenes (apps/shell; MacNeal & Harder 1985, the references in
// shared/references/shells.md), EFG Kirchhoff–Love with a quadratic basis, dilation 2.5, 4 × 4
// Gauss per cell, at the resolutions stated; and bad input named at its key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "adaptivity/mark/marker.hpp"
#include "framework/core/error.hpp"
#include "framework/surface/parametric_surface.hpp"
#include "tests/regression/scene_runner.hpp"

namespace xefg::apps {
namespace {

double vertical(const nlohmann::json& s, const char* probe) {
  return s["probes"][probe]["u"][2].get<double>();
}

TEST(ShellScenes, ScordelisLoRoofWithinOnePercentAndConvergingMonotonically) {
  // Measured −u_z / 0.3024 at the free edge's mid-point: 0.9632 (12 × 8 cells), 0.9879 (16 × 12),
  // 0.9920 (24 × 16), 0.9935 (36 × 24), 0.9938 (48 × 32): the Kirchhoff–Love limit 0.3005 (the
  // value the isogeometric KL shells of Kiendl et al. 2009 converge to; 0.3024 includes shear).
  std::vector<double> ratio;
  for (const char* divisions : {"[12, 8]", "[24, 16]", "[48, 32]"}) {
    const auto s = run(source_dir / "apps/shell/scordelis-lo.toml",
                       {std::string("geometry.divisions=") + divisions, "output.vtk=false"});
    ratio.push_back(-vertical(s, "free_edge_midspan") / 0.3024);
    EXPECT_NEAR(s["reference_ratio"].get<double>(), ratio.back(), 1e-12);  // the scene's [reference]
    EXPECT_GT(s["timings"]["total_s"].get<double>(), 0.0);
    // The supports and symmetry planes carry the self-weight, 90 × the quarter's area 25 × 17.45.
    EXPECT_NEAR(s["reaction_sum"][2].get<double>() / s["load_resultant"][2].get<double>(), 1.0, 1e-8);
  }
  EXPECT_NEAR(ratio[1], 1.0, 0.01);
  EXPECT_NEAR(ratio[2], 1.0, 0.01);
  // The [solver] comes from the solver registry: auto (the default) takes CHOLMOD's factor of the
  // augmented K, as cholmod does; the bordered LU solvers give the Schur solve's roof (12 × 8) to
  // round-off.
  const auto by_default = run(source_dir / "apps/shell/scordelis-lo.toml", {"output.vtk=false"});
  const double schur = -vertical(by_default, "free_edge_midspan");
  EXPECT_EQ(by_default["solver"], "cholmod");
  const auto cholmod =
      run(source_dir / "apps/shell/scordelis-lo.toml", {"output.vtk=false", "solver.type=\"cholmod\""});
  EXPECT_EQ(-vertical(cholmod, "free_edge_midspan"), schur);
  EXPECT_EQ(cholmod["multiplier_iterations"], by_default["multiplier_iterations"]);
  EXPECT_GT(cholmod["multiplier_iterations"].get<int>(), 0);
  // Each LU to its own accuracy on the bordered saddle matrix, measured against the Schur solve on
  // two builds of the same code (file by file and unity, whose round-off differs): UMFPACK 2.1e-13
  // and 1.0e-12, KLU (partial pivoting without UMFPACK's symmetric strategy) 4.2e-10 and 1.7e-9.
  // Both are far below the discretisation error (3.7 %).
  for (const auto& [lu, tolerance] : {std::pair{"umfpack", 1e-10}, std::pair{"klu", 1e-8}}) {
    const auto s = run(source_dir / "apps/shell/scordelis-lo.toml",
                       {"output.vtk=false", std::string("solver.type=\"") + lu + "\""});
    EXPECT_EQ(s["solver"], lu);
    EXPECT_NEAR(-vertical(s, "free_edge_midspan") / schur, 1.0, tolerance) << lu;
  }
  EXPECT_LT(ratio[0], ratio[1]);
  EXPECT_LT(ratio[1], ratio[2]);
}

TEST(ShellScenes, AnExpressionMapOfTheCylinderGivesTheBuiltInCylindersRoof) {
  // X = (x, 25 sin(y/25), 25 cos(y/25)) with differenced derivatives against the closed-form ones.
  const auto exact = run(source_dir / "apps/shell/scordelis-lo.toml", {"output.vtk=false"});
  const auto map = run(source_dir / "apps/shell/scordelis-lo.toml",
                       {"output.vtk=false", "!surface.radius", "surface.type=\"expression\"", "surface.x=\"x\"",
                        "surface.y=\"25*sin(y/25)\"", "surface.z=\"25*cos(y/25)\""});
  EXPECT_EQ(map["surface"], "expression map");
  EXPECT_NEAR(vertical(map, "free_edge_midspan") / vertical(exact, "free_edge_midspan"), 1.0, 1e-6);
}

TEST(ShellScenes, ASurfaceAddedToTheRegistryIsAShellScenesSurfaceType) {
  // A plugin's surface, as a plugin registers it: here the cylinder under another name, with its
  // own key; the roof on it is the built-in cylinder's, bit for bit.
  Registries& r = test_registries();
  if (!r.surfaces.contains("test-cylinder")) {
    Schema keys("a cylinder given by its diameter");
    keys.required_double("diameter", "diameter D", "m").positive();
    r.surfaces.add("test-cylinder", "the cylinder by its diameter", std::move(keys),
                   [](const Parameters& p) { return cylinder_surface(0.5 * p.get_double("diameter")); });
  }
  const auto built_in = run(source_dir / "apps/shell/scordelis-lo.toml", {"output.vtk=false"});
  const auto plugin =
      run(source_dir / "apps/shell/scordelis-lo.toml",
          {"output.vtk=false", "!surface.radius", "surface.type=\"test-cylinder\"", "surface.diameter=50.0"});
  EXPECT_EQ(vertical(plugin, "free_edge_midspan"), vertical(built_in, "free_edge_midspan"));
  const std::string unknown =
      input_error_of(source_dir / "apps/shell/scordelis-lo.toml", {"surface.type=\"cylindre\""});
  EXPECT_NE(unknown.find("did you mean 'cylinder'"), std::string::npos) << unknown;
}

TEST(ShellScenes, PinchedCylinderWithinTwoPercentAndConvergingMonotonically) {
  // Measured −u_z / 1.8248e-5 under the load, from below: at dilation 2.5 (the scene's) 0.7350
  // (16 × 16), 0.8779 (24 × 24), 0.9290 (32 × 32), 0.9662 (48 × 48), 0.9801 (64 × 64); at dilation
  // 3.0 0.8573, 0.9460, 0.9725, 0.9888 (48 × 48): within 2 % from 48 × 48. (Before the rotation rows
  // at the load's corner of two symmetry planes were kept, the cylinder was too soft there and
  // overshot to 1.018 near 32 × 32.)
  std::vector<double> ratio;
  for (const char* divisions : {"[16, 16]", "[32, 32]", "[48, 48]"}) {
    const auto s = run(source_dir / "apps/shell/pinched-cylinder.toml",
                       {std::string("geometry.divisions=") + divisions, "method.dilation=3.0", "output.vtk=false"});
    ratio.push_back(-vertical(s, "under_load") / 1.8248e-5);
  }
  EXPECT_LT(ratio[0], ratio[1]);
  EXPECT_LT(ratio[1], ratio[2]);
  EXPECT_LT(ratio[2], 1.0);
  EXPECT_NEAR(ratio[2], 1.0, 0.02);
  const auto s = run(source_dir / "apps/shell/pinched-cylinder.toml");
  EXPECT_TRUE(std::filesystem::exists(last_run_folder / "shell.vtu"));
  EXPECT_EQ(s["surface"], "cylinder");
  const auto finer =
      run(source_dir / "apps/shell/pinched-cylinder.toml", {"geometry.divisions=[32, 32]", "output.vtk=false"});
  EXPECT_LT(s["reference_ratio"].get<double>(), finer["reference_ratio"].get<double>());
  EXPECT_LT(finer["reference_ratio"].get<double>(), 1.0);
}

TEST(ShellScenes, PinchedHemisphereWithinTwoPercentAndConvergingMonotonically) {
  // Measured u_x / 0.094 at the outward load: 0.721 (16 × 16), 0.925 (24 × 24), 0.971 (32 × 32),
  // 0.9897 (48 × 48), 0.9929 (64 × 64). The point support carries nothing (the loads balance).
  std::vector<double> ratio;
  for (const char* divisions : {"[16, 16]", "[32, 32]", "[48, 48]"}) {
    const auto s = run(source_dir / "apps/shell/pinched-hemisphere.toml",
                       {std::string("geometry.divisions=") + divisions, "output.vtk=false"});
    ratio.push_back(s["reference_ratio"].get<double>());
    EXPECT_LT(std::abs(s["reactions"]["point_support[0]"][2].get<double>()), 1e-8);
    EXPECT_EQ(s["solver"], "cholmod");  // the Schur solve, not its fallback to the bordered LU
  }
  EXPECT_LT(ratio[0], ratio[1]);
  EXPECT_LT(ratio[1], ratio[2]);
  EXPECT_NEAR(ratio[2], 1.0, 0.02);
}

TEST(ShellScenes, AdaptiveHOnThePinchedCylinderNeedsFewerNodesThanUniformRefinement) {
  // Measured reference errors per cycle (nodes): 0.68 (112), 0.45, 0.17, 0.30, 0.27, 0.16, 0.23,
  // 0.067 (137), 0.050, 0.036, 0.039, 0.033, 0.030 (227), 0.0178 (243), 0.0134 (272). Uniform
  // refinement is first within 2 % at 48 × 48 with dilation 3.0 (2,401 nodes) and at 64 × 64 with
  // the scene's 2.5 (4,225 nodes). CGAL triangles of the same polygon scatter by a few per cent:
  // a point load's displacement on unstructured nodes depends on the nodes around it.
  const auto s = run(source_dir / "apps/shell/pinched-cylinder-adaptive.toml", {"output.vtk=false"});
  const auto& cycles = s["cycles"];
  ASSERT_EQ(cycles.size(), 15u) << s.value("adaptivity_stopped", "");
  for (std::size_t k = 13; k < cycles.size(); ++k) {
    EXPECT_LT(cycles[k]["reference_error"].get<double>(), 0.02) << k;
    EXPECT_LT(cycles[k]["nodes"].get<int>(), 2401) << k;
  }
  // The estimate falls at every cycle once the load's corner is resolved (from cycle 7, 137 nodes;
  // before, it rises twice: 0.43 → 0.48 at cycle 1 and 0.35 → 0.39 at cycle 5).
  for (std::size_t k = 8; k < cycles.size(); ++k)
    EXPECT_LT(cycles[k]["estimated_relative_error"].get<double>(),
              cycles[k - 1]["estimated_relative_error"].get<double>());
  EXPECT_LT(cycles.back()["reference_error"].get<double>(), cycles[11]["reference_error"].get<double>());
}

TEST(ShellScenes, OnThePlaneTheShellIsThePlate) {
  // The plane surface: the shell's u_z is the plate app's w on the same nodes, rule and supports
  // (the bending part is Kirchhoff's plate, the membrane part unloaded and uncoupled), and both
  // are near Navier's series. Measured: the ratio is 1 to 1.5e-14, u_x = u_y = 0, 0.99689 of Navier.
  const auto shell = run(source_dir / "apps/shell/simply-supported-square.toml", {"output.vtk=false"});
  const auto plate = run(source_dir / "apps/plate/square-simply-supported.toml", {"output.vtk=false"});
  EXPECT_EQ(shell["surface"], "plane");
  const auto& u = shell["probes"]["centre"]["u"];
  const double w = plate["probes"]["centre"]["w"].get<double>();
  EXPECT_NEAR(u[2].get<double>() / w, 1.0, 1e-9);
  EXPECT_LT(std::hypot(u[0].get<double>(), u[1].get<double>()), 1e-12 * w);
  EXPECT_NEAR(shell["reference_ratio"].get<double>(), 1.0, 0.01);
}

TEST(ShellScenes, AdaptiveHGoesOnWhereTheBorderedSystemIsSingular) {
  // Cycles 15 … 20 (300 … 600 nodes). At cycle 20 the multiplier rows on the graded corner
  // outnumber the small supports' trace: the bordered LU is singular there (the umfpack run stops
  // at cycle 20), and the Schur solve goes on. Measured: 0.0144, 0.0110, 0.0054, 0.0042, 0.0042, 0.0028.
  const auto s = run(source_dir / "apps/shell/pinched-cylinder-adaptive.toml",
                     {"output.vtk=false", "adaptivity.cycles=20", "adaptivity.target=0"});
  const auto& cycles = s["cycles"];
  ASSERT_EQ(cycles.size(), 21u) << s.value("adaptivity_stopped", "");
  for (std::size_t k = 17; k < cycles.size(); ++k) EXPECT_LT(cycles[k]["reference_error"].get<double>(), 0.006) << k;
  EXPECT_LT(cycles.back()["reference_error"].get<double>(), 0.003);
  EXPECT_EQ(s["solver"], "cholmod");
  const auto lu = run(source_dir / "apps/shell/pinched-cylinder-adaptive.toml",
                      {"output.vtk=false", "adaptivity.cycles=20", "adaptivity.target=0", "solver.type=\"umfpack\""});
  EXPECT_EQ(lu["cycles"].size(), 20u);
  EXPECT_NE(lu.value("adaptivity_stopped", "").find("singular"), std::string::npos) << lu.dump();
  for (std::size_t k = 0; k < 20; ++k)  // the same displacement where both solve
    EXPECT_NEAR(lu["cycles"][k]["reference_error"].get<double>(), cycles[k]["reference_error"].get<double>(), 1e-8)
        << k;
}

TEST(ShellScenes, MaximumMarkingAlsoRefinesThePinchedCylinderBelowTwoPercent) {
  // The registry's other marker: every triangle with eta >= theta max eta, theta = 0.5. Measured
  // reference errors (nodes): 0.68 (112), 0.34, 0.12, 0.11, 0.056, 0.068 (142), 0.059, 0.036,
  // 0.0180 (233), 0.0124 (251), 0.0089 (345), 0.0044, 0.0038, 0.0025, 0.0018 (663): within 2 % from
  // 233 nodes on.
  const auto s = run(source_dir / "apps/shell/pinched-cylinder-adaptive.toml",
                     {"output.vtk=false", "adaptivity.marking=\"maximum\"", "adaptivity.theta=0.5"});
  const auto& cycles = s["cycles"];
  ASSERT_EQ(cycles.size(), 15u) << s.value("adaptivity_stopped", "");
  for (std::size_t k = 9; k < cycles.size(); ++k) {
    EXPECT_LT(cycles[k]["reference_error"].get<double>(), 0.02) << k;
    EXPECT_LT(cycles[k]["nodes"].get<int>(), 2401) << k;  // uniform: 48 × 48 at dilation 3.0
  }
  EXPECT_EQ(s["adaptivity"]["marking"], "maximum");
}

// A plugin's marker with a key of its own: the `count` cells of largest eta.
class TopCountMarker final : public Marker {
 public:
  explicit TopCountMarker(std::size_t count) : count_(count) {}
  [[nodiscard]] std::string name() const override { return "test-top-count"; }
  [[nodiscard]] std::vector<char> mark(std::span<const double> eta2) const override {
    std::vector<std::size_t> order(eta2.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return eta2[a] > eta2[b]; });
    std::vector<char> marked(eta2.size(), 0);
    for (std::size_t i = 0; i < std::min(count_, order.size()); ++i) marked[order[i]] = 1;
    return marked;
  }

 private:
  std::size_t count_;
};

TEST(ShellScenes, AMarkerAddedToTheRegistryBringsItsOwnKeysToTheShellsAdaptivity) {
  Registries& r = test_registries();
  if (!r.markers.contains("test-top-count")) {
    Schema keys("the count cells of largest eta");
    keys.add_int("count", 1, "cells marked per cycle").range(1, 1000);
    r.markers.add("test-top-count", "the count cells of largest eta", std::move(keys), [](const Parameters& p) {
      return std::make_unique<TopCountMarker>(static_cast<std::size_t>(p.get_int("count")));
    });
  }
  const std::vector<std::string> sets{"output.vtk=false", "adaptivity.cycles=3", "!adaptivity.theta",
                                      "adaptivity.marking=\"test-top-count\"", "adaptivity.count=2"};
  const auto s = run(source_dir / "apps/shell/pinched-cylinder-adaptive.toml", sets);
  EXPECT_EQ(s["adaptivity"]["marking"], "test-top-count");
  EXPECT_FALSE(s["adaptivity"].contains("theta"));
  EXPECT_EQ(s["adaptivity"]["count"], 2);
  const auto& cycles = s["cycles"];
  ASSERT_EQ(cycles.size(), 4u);
  for (std::size_t k = 1; k < cycles.size(); ++k)  // two bisected triangles (and their closure) per cycle
    EXPECT_GT(cycles[k]["nodes"].get<int>(), cycles[k - 1]["nodes"].get<int>());
  // theta belongs to the built-in markers, not to this one: an unknown key at [adaptivity].
  std::vector<std::string> with_theta = sets;
  with_theta.back() = "adaptivity.theta=0.3";
  try {
    (void)run(source_dir / "apps/shell/pinched-cylinder-adaptive.toml", with_theta);
    ADD_FAILURE() << "theta accepted for a marker without it";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("theta"), std::string::npos) << e.what();
  }
}

TEST(ShellScenes, TheMultipliersBoundaryRuleDegreeChangesTheRoofBelowItsDiscretisationError) {
  // output.boundary_degree: the Gauss degree of the edge multipliers' integrals (default 6).
  // Measured −u_z at 12 × 8: 0.291356 (degree 3), 0.291391 (6), 0.291392 (10), against a
  // discretisation error of 3.6 %.
  const auto coarse =
      run(source_dir / "apps/shell/scordelis-lo.toml", {"output.vtk=false", "output.boundary_degree=3"});
  const auto fine = run(source_dir / "apps/shell/scordelis-lo.toml", {"output.vtk=false", "output.boundary_degree=10"});
  const double a = vertical(coarse, "free_edge_midspan"), b = vertical(fine, "free_edge_midspan");
  EXPECT_NE(a, b);
  EXPECT_NEAR(a / b, 1.0, 1e-3);
}

std::string input_error(const std::vector<std::string>& sets) {
  return input_error_of(source_dir / "apps/shell/scordelis-lo.toml", sets);
}

TEST(ShellScenes, BadInputIsAnInputErrorNamingTheKey) {
  // A sphere over a parameter box that reaches its pole and beyond (ψ = 90° at R ψ = 25 π / 2 = 39.27; the box reaches
  // 40).
  const std::string pole = input_error(
      {"surface.type=\"sphere\"", "surface.radius=25.0", "geometry.size=[25.0, 40.0]", "geometry.origin=[0.0, 0.0]"});
  EXPECT_NE(pole.find("surface.type"), std::string::npos) << pole;
  EXPECT_NE(pole.find("singular"), std::string::npos) << pole;
  // A map whose base vectors are parallel everywhere (X depends on x + y only).
  const std::string cusp = input_error({"!surface.radius", "surface.type=\"expression\"", "surface.x=\"x+y\"",
                                        "surface.y=\"0\"", "surface.z=\"(x+y)^2\""});
  EXPECT_NE(cusp.find("surface.type"), std::string::npos) << cusp;
  const std::string thickness = input_error({"shell.thickness=0"});
  EXPECT_NE(thickness.find("shell.thickness"), std::string::npos) << thickness;
  const std::string negative = input_error({"shell.thickness=-1"});
  EXPECT_NE(negative.find("shell.thickness"), std::string::npos) << negative;
  const std::string component = input_error({"support[0].fix=[\"w\"]"});
  EXPECT_NE(component.find("support[0].fix"), std::string::npos) << component;
  const std::string boundary = input_error({"symmetry[0].boundary=\"xmx\""});
  EXPECT_NE(boundary.find("symmetry[0].boundary"), std::string::npos) << boundary;
  const std::string box = input_error({"adaptivity.cycles=2"});  // the roof's box: quadrilaterals
  EXPECT_NE(box.find("adaptivity.cycles"), std::string::npos) << box;
  const std::string probe = input_error({"reference.probe=\"edge\""});
  EXPECT_NE(probe.find("reference.probe"), std::string::npos) << probe;
  const std::string linear = input_error({"method.basis_order=1"});
  EXPECT_NE(linear.find("method.basis_order"), std::string::npos) << linear;
}

}  // namespace
}  // namespace xefg::apps
