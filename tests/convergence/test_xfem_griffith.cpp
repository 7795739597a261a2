// X-FEM on the Griffith near-tip patch (apps/griffith; Laborde et al. 2005, Béchet et al. 2005):
// T3, structured nx = 9 … 65, exact mode-I field imposed. Measured energy-norm rates in h,
// K_I errors by the interaction integral, its independence of the q radius, mixed mode, and the
// H1 errors GetFEM reports on this patch (../shared/references/fracture.md; issue 12's table).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>

#include "apps/griffith/griffith.hpp"
#include "framework/io/vtk_output.hpp"
#include "meshfree/register_meshfree.hpp"
#include "tests/support/log_slope.hpp"

namespace xefg::apps {
namespace {

nlohmann::json griffith(int nx, const std::string& tip, double K_II = 0.0, double q_radius = 0.0) {
  GriffithOptions o;
  o.method = fem_method("fem-t3");
  o.nx = nx;
  o.K_II = K_II;
  o.crack.enrichment.tip = tip;
  o.crack.enrichment.radius = tip == "geometric" ? 0.1 : 0.0;
  o.crack.q_radius = q_radius;
  return run_griffith(o);
}

// Least-squares slope of log(error) against log(h).
double rate(const std::vector<int>& nx, const std::vector<double>& error) {
  std::vector<double> h;
  for (const int n : nx) h.push_back(1.0 / n);
  return test::log_log_slope(h, error);
}

class Griffith : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    for (const char* tip : {"topological", "geometric"})
      for (const int nx : {9, 17, 33, 65}) runs()[{tip, nx}] = griffith(nx, tip);
  }
  static std::map<std::pair<std::string, int>, nlohmann::json>& runs() {
    static std::map<std::pair<std::string, int>, nlohmann::json> r;
    return r;
  }
  static double energy(const std::string& tip, int nx) { return runs()[{tip, nx}]["errors"]["energy_rel"]; }
  static double k_error(const std::string& tip, int nx) { return runs()[{tip, nx}]["K_I_error"]; }
};

TEST_F(Griffith, TopologicalEnergyRateIsAboutOneHalf) {
  const std::vector<int> nx{9, 17, 33, 65};
  std::vector<double> e;
  for (const int n : nx) e.push_back(energy("topological", n));
  const double r = rate(nx, e);
  EXPECT_GE(r, 0.4);
  EXPECT_LE(r, 0.6);
}

TEST_F(Griffith, GeometricEnergyRateIsAboutOne) {
  // From nx = 17: at nx = 9 the radius 0.1 is below the cell size, so only the tip cell's nodes
  // are enriched (the run is the topological one, error for error).
  EXPECT_DOUBLE_EQ(energy("geometric", 9), energy("topological", 9));
  const std::vector<int> nx{17, 33, 65};
  std::vector<double> e;
  for (const int n : nx) e.push_back(energy("geometric", n));
  const double r = rate(nx, e);
  EXPECT_GE(r, 0.85);
  EXPECT_LE(r, 1.15);
  for (std::size_t i = 0; i + 1 < nx.size(); ++i) EXPECT_GE(std::log(e[i] / e[i + 1]) / std::log(2.0), 0.8);
}

TEST_F(Griffith, StressIntensityFactorAtNx65) {
  EXPECT_LE(k_error("topological", 65), 5e-3);
  EXPECT_LE(k_error("geometric", 65), 1e-3);
  // K converges: its error falls with h (about h for topological, h² for geometric).
  EXPECT_LT(k_error("topological", 65), 0.6 * k_error("topological", 33));
  EXPECT_LT(k_error("geometric", 65), 0.4 * k_error("geometric", 33));
  // J of the field agrees with (K_I² + K_II²)/E'.
  const auto& tip = runs()[{"geometric", 65}]["crack"]["tips"][0];
  EXPECT_NEAR(tip["J"].get<double>(), tip["J_from_K"].get<double>(), 1e-3 * tip["J"].get<double>());
}

TEST_F(Griffith, MatchesGetFemH1ErrorsAndDofs) {
  // GetFEM 5.4 on this patch at nx = 65: 8,872 dofs, H1 6.5e-2 (topological); 9,832, 2.5e-2
  // (fixed area r = 0.1). The same spaces, so the same dofs; H1 errors within 10 %.
  const auto& topological = runs()[{"topological", 65}];
  const auto& geometric = runs()[{"geometric", 65}];
  EXPECT_EQ(topological["dofs"].get<int>(), 8872);
  EXPECT_EQ(geometric["dofs"].get<int>(), 9832);
  EXPECT_NEAR(topological["errors"]["h1_rel"].get<double>(), 6.5e-2, 6.5e-3);
  EXPECT_NEAR(geometric["errors"]["h1_rel"].get<double>(), 2.5e-2, 2.5e-3);
}

TEST(GriffithQRadius, KIsIndependentOfTheDomainOverAFactorThree) {
  // Topological: the default radius (four tip-cell sizes) and three times it; geometric: from
  // outside the enrichment radius (0.15) to 0.45 (the patch's half width is 0.5).
  const double r0 = griffith(65, "topological")["crack"]["tips"][0]["q_radius"];
  const double a = griffith(65, "topological", 0.0, r0)["K_I"], b = griffith(65, "topological", 0.0, 3 * r0)["K_I"];
  EXPECT_LT(std::abs(a - b), 1e-3 * std::abs(a));
  const double c = griffith(65, "geometric", 0.0, 0.15)["K_I"], d = griffith(65, "geometric", 0.0, 0.45)["K_I"];
  EXPECT_LT(std::abs(c - d), 1e-3 * std::abs(c));
}

TEST(GriffithMixedMode, BothFactorsWithinOnePercent) {
  for (const char* tip : {"topological", "geometric"}) {
    const auto j = griffith(33, tip, 0.5);
    EXPECT_LT(std::abs(j["K_I"].get<double>() - 1.0), 1e-2) << tip;
    EXPECT_LT(std::abs(j["K_II"].get<double>() - 0.5), 0.5e-2) << tip;
  }
}

// Degenerate placements (issue 12's bad input): with nx = 16 the crack runs along a row of nodes
// and the tip sits on a node — the crack cuts no cell, its nodes' supports are split along cell
// edges (Heaviside there), every cell around the tip node is a tip cell; and a crack 1e-6 h above
// that row, which cuts the cells below into slivers whose nodes lose their Heaviside. Both solve
// with a finite condition estimate and errors of the regular nx = 17 placement.
TEST(GriffithPlacement, CrackThroughNodesAndTipOnANode) {
  for (const char* tip : {"topological", "geometric"}) {
    const auto regular = griffith(17, tip);
    GriffithOptions o;
    o.method = fem_method("fem-t3");
    o.nx = 16;
    o.crack.enrichment.tip = tip;
    o.crack.enrichment.radius = std::string(tip) == "geometric" ? 0.1 : 0.0;
    for (const double offset : {0.0, 1e-6 / 16}) {
      o.tip = Vec<2>(0.0, offset);
      const auto j = run_griffith(o);
      EXPECT_EQ(j["crack"]["cut_cells"].get<int>() == 0, offset == 0.0) << tip;
      if (offset > 0.0) {
        EXPECT_GT(j["crack"]["dropped_sliver_nodes"].get<int>(), 0);
      }
      EXPECT_TRUE(std::isfinite(j["condition_estimate"].get<double>()));
      EXPECT_LT(j["condition_estimate"].get<double>(), 1e6) << tip << " offset " << offset;
      EXPECT_LT(j["errors"]["energy_rel"].get<double>(), 1.2 * regular["errors"]["energy_rel"].get<double>())
          << tip << " offset " << offset;
      EXPECT_LT(std::abs(j["K_I"].get<double>() - 1.0), 3e-2) << tip << " offset " << offset;
    }
  }
}

// ParaView output: cut cells are written as their sub-triangles with their own vertex copies, so
// the crack faces carry the opening. Against the exact opening Δu_y = K (κ+1)/μ √(r/2π).
TEST(GriffithOutput, CrackedGridShowsTheOpening) {
  const auto dir = std::filesystem::temp_directory_path() / "xefg-griffith-output";
  std::filesystem::create_directories(dir);
  GriffithOptions o;
  o.method = fem_method("fem-t3");
  o.nx = 33;
  o.crack.enrichment.tip = "geometric";
  o.crack.enrichment.radius = 0.1;
  run_griffith(o, dir);
  const VtkGrid g = read_vtu(dir / "cracked.vtu");
  const auto& u = g.point_data.front();
  ASSERT_EQ(u.name, "displacement");
  const double mu = 1.0 / 2.6, kappa = 3.0 - 4.0 * 0.3;
  std::map<long long, std::vector<double>> uy_at;  // crack-face points by x (in 1e-9 units)
  for (std::size_t i = 0; i < g.points.size(); ++i)
    if (std::abs(g.points[i][1]) < 1e-12 && g.points[i][0] < -0.05)
      uy_at[std::llround(g.points[i][0] * 1e9)].push_back(u.values[3 * i + 1]);
  int checked = 0;
  for (const auto& [x9, uy] : uy_at) {
    const double r = -static_cast<double>(x9) * 1e-9;
    const double opening = (kappa + 1.0) / mu * std::sqrt(r / (2.0 * std::numbers::pi));
    const auto [lo, hi] = std::minmax_element(uy.begin(), uy.end());
    EXPECT_NEAR(*hi - *lo, opening, 0.05 * opening) << "r " << r;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

// X-EFG: the same patch with the enriched MLS (linear basis, dilation 2, 4 × 4 Gauss on the
// node cells; transformation BCs). Inside the geometric radius the enriched space holds the exact
// field, so the error falls faster than h; at least as fast as X-FEM's h is asserted.
TEST(GriffithXefg, GeometricRateAtLeastOne) {
  std::vector<int> nx{9, 17, 33};
  std::vector<double> e;
  for (const int n : nx) {
    GriffithOptions o;
    MlsOptions m;
    o.method = efg_method(m, 4);
    o.nx = n;
    o.bc.method = "transformation";
    o.crack.enrichment.tip = "geometric";
    o.crack.enrichment.radius = 0.1;
    const auto j = run_griffith(o);
    e.push_back(j["errors"]["energy_rel"]);
    EXPECT_LT(std::abs(j["K_I"].get<double>() - 1.0), 1e-3) << "nx " << n;
  }
  EXPECT_GE(rate(nx, e), 0.85);
}

}  // namespace
}  // namespace xefg::apps
