// Node relocation (adaptivity/refine/error_relocation): with an indicator concentrated at the
// L-shape's re-entrant corner, the nodes move towards it (the corner's patch shrinks), no node
// leaves the domain, every triangle stays counter-clockwise with a quality floor, corners and
// point sets stay fixed, boundary nodes stay on their own straight edge, the node count and the
// connectivity are unchanged, T6 midside nodes stay at their edges' midpoints, and an
// equidistributed indicator grades nothing. Oracles: geometry computed here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "adaptivity/refine/error_relocation.hpp"
#include "framework/core/error.hpp"
#include "framework/mesh/polygon_mesher.hpp"

namespace xefg {
namespace {

Mesh<2> l_shape(bool quadratic) {
  PolygonDomain d;
  d.outer.vertices = {{-1, -1}, {0, -1}, {0, 0}, {1, 0}, {1, 1}, {-1, 1}};
  d.outer.edge_names = {"bottom", "notch_x", "notch_y", "right", "top", "left"};
  PolygonMeshOptions o;
  o.max_edge_length = 0.1;
  o.quadratic = quadratic;
  return mesh_polygon(d, o);
}

bool inside_l(const Vec<2>& x) {
  const double eps = 1e-12;
  const bool in_square = x[0] >= -1 - eps && x[0] <= 1 + eps && x[1] >= -1 - eps && x[1] <= 1 + eps;
  const bool in_notch = x[0] > eps && x[1] < -eps;
  return in_square && !in_notch;
}

/// η_K² of a singular field r^(2λ−2)|K|² (λ = 0.5444837) at the cell centroid.
std::vector<double> corner_indicator(const Mesh<2>& m) {
  std::vector<double> eta2;
  for (Index c = 0; c < m.n_cells(); ++c) {
    const auto n = m.cell_nodes(c);
    const Vec<2> a = m.nodes[static_cast<std::size_t>(n[0])], b = m.nodes[static_cast<std::size_t>(n[1])],
                 p = m.nodes[static_cast<std::size_t>(n[2])];
    const double area = 0.5 * std::abs((b - a)[0] * (p - a)[1] - (b - a)[1] * (p - a)[0]);
    const double r = ((a + b + p) / 3.0).norm();
    eta2.push_back(std::pow(r, 2 * 0.5444837 - 4) * area * area);
  }
  return eta2;
}

/// The area of the cells that touch the corner node at the origin.
double corner_patch_area(const Mesh<2>& m) {
  double area = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    const auto n = m.cell_nodes(c);
    bool touches = false;
    for (int k = 0; k < 3; ++k)
      touches = touches || m.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>(k)])].norm() < 1e-12;
    if (!touches) continue;
    const Vec<2> a = m.nodes[static_cast<std::size_t>(n[0])], b = m.nodes[static_cast<std::size_t>(n[1])],
                 p = m.nodes[static_cast<std::size_t>(n[2])];
    area += 0.5 * ((b - a)[0] * (p - a)[1] - (b - a)[1] * (p - a)[0]);
  }
  return area;
}

TEST(ErrorRelocation, NodesMoveToTheCornerAndStayInsideOnTheirEdges) {
  const Mesh<2> mesh = l_shape(false);
  RelocationReport report;
  const Mesh<2> moved = relocate_nodes(mesh, corner_indicator(mesh), {}, &report);
  ASSERT_EQ(moved.nodes.size(), mesh.nodes.size());
  EXPECT_EQ(moved.connectivity, mesh.connectivity);
  EXPECT_GT(report.max_move, 0.5) << "in units of the mean cell size";
  EXPECT_GT(report.sliding_nodes, 20);
  EXPECT_LT(corner_patch_area(moved), 0.3 * corner_patch_area(mesh));
  for (const auto& x : moved.nodes) EXPECT_TRUE(inside_l(x)) << x.transpose();
  for (Index c = 0; c < moved.n_cells(); ++c) {
    const auto n = moved.cell_nodes(c);
    EXPECT_GE(triangle_quality(moved.nodes[static_cast<std::size_t>(n[0])], moved.nodes[static_cast<std::size_t>(n[1])],
                               moved.nodes[static_cast<std::size_t>(n[2])]),
              0.149)
        << "cell " << c;
  }
  // Polygon corners are fixed; boundary nodes stay on their edge's line.
  for (const Vec<2>& corner :
       {Vec<2>(-1, -1), Vec<2>(0, -1), Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(1, 1), Vec<2>(-1, 1)}) {
    bool found = false;
    for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
      if ((mesh.nodes[i] - corner).norm() < 1e-12) {
        found = true;
        EXPECT_LT((moved.nodes[i] - corner).norm(), 1e-14);
      }
    EXPECT_TRUE(found) << corner.transpose();
  }
  for (const auto& [name, facets] : mesh.boundaries) {
    const bool vertical = name == "notch_x" || name == "left" || name == "right";
    for (const BoundaryFacet& f : facets) {
      const Index a = mesh.cell_nodes(f.cell)[static_cast<std::size_t>(f.face)];
      const auto i = static_cast<std::size_t>(a);
      EXPECT_NEAR(moved.nodes[i][vertical ? 0 : 1], mesh.nodes[i][vertical ? 0 : 1], 1e-14) << name;
    }
  }
}

TEST(ErrorRelocation, QuadraticMeshesKeepTheirMidsideNodesAtTheMidpoints) {
  const Mesh<2> mesh = l_shape(true);
  const Mesh<2> moved = relocate_nodes(mesh, corner_indicator(mesh), {2, 10});
  for (Index c = 0; c < moved.n_cells(); ++c) {
    const auto n = moved.cell_nodes(c);
    for (int e = 0; e < 3; ++e) {
      const Vec<2> mid = 0.5 * (moved.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>(e)])] +
                                moved.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>((e + 1) % 3)])]);
      EXPECT_LT((moved.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>(3 + e)])] - mid).norm(), 1e-14);
    }
  }
  EXPECT_LT(corner_patch_area(moved), 0.5 * corner_patch_area(mesh));
}

// An indicator that is already equidistributed (η_K² ∝ |K|², the P1 indicator of a uniform
// second derivative) grades nothing: the nodes only smooth, and the spread of the cell areas
// does not grow.
TEST(ErrorRelocation, AnEquidistributedIndicatorGradesNothing) {
  PolygonDomain d;
  d.outer.vertices = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  d.outer.edge_names = {"bottom", "right", "top", "left"};
  PolygonMeshOptions o;
  o.max_edge_length = 0.1;
  const Mesh<2> mesh = mesh_polygon(d, o);
  const auto areas = [](const Mesh<2>& m) {
    std::vector<double> a;
    for (Index c = 0; c < m.n_cells(); ++c) {
      const auto n = m.cell_nodes(c);
      const Vec<2> p = m.nodes[static_cast<std::size_t>(n[0])], q = m.nodes[static_cast<std::size_t>(n[1])],
                   r = m.nodes[static_cast<std::size_t>(n[2])];
      a.push_back(0.5 * ((q - p)[0] * (r - p)[1] - (q - p)[1] * (r - p)[0]));
    }
    return a;
  };
  std::vector<double> eta2 = areas(mesh);
  for (double& e : eta2) e *= e;
  const Mesh<2> moved = relocate_nodes(mesh, eta2, {});
  const auto spread = [](const std::vector<double>& a) {
    return *std::max_element(a.begin(), a.end()) / *std::min_element(a.begin(), a.end());
  };
  EXPECT_LT(spread(areas(moved)), 1.2 * spread(areas(mesh)));
}

TEST(ErrorRelocation, RefusesQuadrilateralsAndAWrongIndicatorLength) {
  Mesh<2> quads;
  quads.cell_type = CellType::Q4;
  EXPECT_THROW(relocate_nodes(quads, {}, {}), InputError);
  const Mesh<2> mesh = l_shape(false);
  EXPECT_THROW(relocate_nodes(mesh, std::vector<double>(3, 1.0), {}), Error);
}

}  // namespace
}  // namespace xefg
