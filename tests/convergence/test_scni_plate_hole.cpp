// Kirsch plate (quarter model with the hole: a non-convex domain) with EFG and stabilised
// conforming nodal integration (SCNI) on the Voronoi cells of the CGAL mesh nodes clipped to
// the domain: the cells tile the domain and satisfy the integration constraint to round-off,
// the energy error falls with the mesh size, and σ_xx(0, a) approaches 3σ₀.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

#include "apps/plate_hole/plate_hole.hpp"
#include "framework/mesh/polygon_mesher.hpp"
#include "framework/quadrature/integration_constraint.hpp"
#include "meshfree/efg/mls.hpp"
#include "meshfree/efg/nodal_integration.hpp"
#include "meshfree/register_meshfree.hpp"

namespace xefg::apps {
namespace {

nlohmann::json run_scni(double size, std::string bc) {
  PlateHoleOptions o;
  MlsOptions m;
  m.dilation = 2.0;
  o.method = efg_method(m, 5, "scni");
  o.mesh_size = size;
  o.bc.method = bc;
  return run_plate_hole(o);
}

// The app's quarter plate (a = 1, w = 5, the arc as chords of about h/4), meshed the same way.
TEST(ScniPlateHole, VoronoiCellsTileTheQuarterPlateAndSatisfyTheIntegrationConstraint) {
  const double a = 1.0, w = 5.0, h = 0.5;
  PolygonDomain d;
  d.outer.vertices = {Vec<2>(a, 0), Vec<2>(w, 0), Vec<2>(w, w), Vec<2>(0, w), Vec<2>(0, a)};
  const int n_arc = static_cast<int>(std::ceil(0.5 * std::numbers::pi * a / (0.25 * h)));
  for (int k = 1; k < n_arc; ++k) {
    const double t = 0.5 * std::numbers::pi * (1.0 - static_cast<double>(k) / n_arc);
    d.outer.vertices.emplace_back(a * std::cos(t), a * std::sin(t));
  }
  double polygon_area = 0.0;
  for (std::size_t i = 0; i < d.outer.vertices.size(); ++i) {
    const Vec<2>& p = d.outer.vertices[i];
    const Vec<2>& q = d.outer.vertices[(i + 1) % d.outer.vertices.size()];
    polygon_area += 0.5 * (p[0] * q[1] - p[1] * q[0]);
  }
  PolygonMeshOptions mo;
  mo.max_edge_length = h;
  mo.size_field = [&](const Vec<2>& x) { return 0.25 * h + 0.75 * h * std::clamp((x.norm() - a) / (w - a), 0.0, 1.0); };
  const Mesh<2> mesh = mesh_polygon(d, mo);
  const NodalIntegration scni(mesh.nodes, NodalIntegration::boundary_of(mesh), true);
  double total = 0.0;
  for (Index c = 0; c < scni.n_cells(); ++c) total += scni.cell_area(c);
  const auto mls = Mls<2>::on_mesh_nodes(mesh, MlsOptions{});
  const auto boundary = scni.boundary_scheme();
  const double residual = integration_constraint<2>(*mls, scni, {boundary.get()}).max_relative_residual;
  std::cout << mesh.n_nodes() << " nodes: area error " << std::abs(total - polygon_area) / polygon_area
            << ", integration-constraint residual " << residual << "\n";
  EXPECT_LT(std::abs(total - polygon_area) / polygon_area, 1e-12);
  EXPECT_LT(residual, 1e-13);
}

TEST(ScniPlateHole, ErrorsConvergeAtEveryRefinementStep) {
  // Four levels h = 1, 1/2, 1/4, 1/8 (178 to 9695 nodes). L2: rate 2 at every step for a
  // linear basis (measured 1.94, 1.74, 1.94). Energy, with the raw MLS gradients at the error
  // rule's points: SCNI constrains gradients only through their Voronoi-cell averages, so the
  // raw gradient keeps a mesh-dependent O(h) oscillation and the per-step rate scatters
  // (measured 1.16, 0.31, 0.84); over the three halvings it is first order (8x in theory,
  // measured 5.0x), so the overall reduction is bounded, not each step.
  std::vector<double> l2, energy;
  for (const double h : {1.0, 0.5, 0.25, 0.125}) {
    const auto r = run_scni(h, "nitsche");
    l2.push_back(r["errors"]["l2_rel"].get<double>());
    energy.push_back(r["errors"]["energy_rel"].get<double>());
  }
  for (std::size_t i = 0; i + 1 < l2.size(); ++i) {
    const double rate = std::log2(l2[i] / l2[i + 1]);
    std::cout << "SCNI L2 rate " << rate << ", energy rate " << std::log2(energy[i] / energy[i + 1]) << "\n";
    EXPECT_GT(rate, 1.6) << "step " << i;
    EXPECT_LT(rate, 2.3) << "step " << i;
    EXPECT_LT(energy[i + 1], energy[i]) << "step " << i;
  }
  const double overall = std::log2(energy.front() / energy.back()) / 3.0;
  EXPECT_GT(overall, 0.7);
  EXPECT_LT(overall, 1.3);
}

TEST(ScniPlateHole, StressConcentrationWithinTwoPercent) {
  const double ratio = run_scni(0.25, "nitsche")["stress_concentration_ratio"].get<double>();
  std::cout << "SCNI sigma_xx(0, a) / 3 sigma_0 = " << ratio << " (h = 0.25)\n";
  // Measured 0.998 at h = 0.25; over h = 1, 0.5, 0.25, 0.125 the point value scatters by up to
  // 2% (1.011, 0.980, 0.998, 0.983): σ at a point is the raw MLS gradient, which SCNI controls
  // only through cell averages. 2% is that scatter (and the Gauss EFG test's tolerance).
  EXPECT_NEAR(ratio, 1.0, 0.02);
}

}  // namespace
}  // namespace xefg::apps
