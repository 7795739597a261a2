// Kirsch plate (quarter model with the hole: a non-convex domain) with EFG and stabilised
// conforming nodal integration (SCNI) on the Voronoi cells of the CGAL mesh nodes clipped to
// the domain: the cells tile the domain and satisfy the integration constraint to round-off,
// the energy error falls with the mesh size, and σ_xx(0, a) approaches 3σ₀.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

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

TEST(ScniPlateHole, EnergyErrorFallsWithRefinement) {
  const double e1 = run_scni(1.0, "nitsche")["errors"]["energy_rel"].get<double>();
  const double e2 = run_scni(0.5, "nitsche")["errors"]["energy_rel"].get<double>();
  const double rate = std::log2(e1 / e2);
  std::cout << "SCNI energy error " << e1 << " (h = 1) -> " << e2 << " (h = 0.5): rate " << rate << "\n";
  // Measured 0.0248 -> 0.0111, rate 1.16 (Gauss 5×5 on the triangles: 0.0120 -> 0.0036).
  // Linear MLS gives ≥ 1 asymptotically; SCNI's energy error (raw MLS gradients, which SCNI
  // samples only through their cell averages) does not fall monotonically with h (measured
  // rates 0.3 and 0.8 on the next two halvings), so the bound is set below the measured 1.16.
  EXPECT_GT(rate, 0.9);
  EXPECT_LT(e2, 0.015);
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
