// Background-grid integration: culled outside cells, clipped cut cells; the weights add up to
// the domain's area and linear functions integrate exactly, whatever the grid offset.
#include <gtest/gtest.h>

#include <cmath>

#include "framework/mesh/polygon_mesher.hpp"
#include "meshfree/efg/background_grid.hpp"

namespace xefg {
namespace {

TEST(BackgroundGrid, WeightsCoverExactlyThePlateWithAHole) {
  PolygonDomain d;
  d.outer.vertices = {Vec<2>(0, 0), Vec<2>(3, 0), Vec<2>(3, 2), Vec<2>(0, 2)};
  PolygonLoop hole;
  for (int k = 0; k < 16; ++k)
    hole.vertices.emplace_back(1.5 + 0.5 * std::cos(2 * M_PI * k / 16), 1.0 + 0.5 * std::sin(2 * M_PI * k / 16));
  d.holes.push_back(hole);
  PolygonMeshOptions o;
  o.max_edge_length = 0.3;
  const Mesh<2> mesh = mesh_polygon(d, o);
  double hole_area = 0.0;
  for (std::size_t k = 0; k < hole.vertices.size(); ++k) {
    const auto& a = hole.vertices[k];
    const auto& b = hole.vertices[(k + 1) % hole.vertices.size()];
    hole_area += 0.5 * (a[0] * b[1] - a[1] * b[0]);
  }
  const BackgroundGridIntegration grid(mesh, 0.37, 3);
  EXPECT_NEAR(grid.total_weight(), 6.0 - hole_area, 1e-12);
  EXPECT_GT(grid.n_cut(), 0);
  EXPECT_GT(grid.n_culled(), 0);  // the cell at the hole's centre is empty
  // ∫ x dA = centroid_x · area: symmetric about x = 1.5 for the plate and the hole.
  double integral = 0.0;
  std::vector<QuadraturePoint<2>> pts;
  for (Index c = 0; c < grid.n_cells(); ++c) {
    grid.cell_points(c, pts);
    for (const auto& p : pts) integral += p.x[0] * p.JxW;
  }
  EXPECT_NEAR(integral, 1.5 * (6.0 - hole_area), 1e-11);
}

}  // namespace
}  // namespace xefg
