// Longest-edge bisection (adaptivity/refine): the refined mesh is conforming (every interior
// edge in two triangles, every boundary edge in one boundary group), covers the same area with
// counter-clockwise triangles, keeps each boundary group's length, splits every marked cell,
// keeps the smallest angle above half the initial one over repeated corner refinement, and a
// T6 mesh gets shared midside nodes at its new edges' midpoints. Oracles: geometry computed here.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <numbers>

#include "adaptivity/loop/adaptive_strategies.hpp"
#include "adaptivity/refine/longest_edge_bisection.hpp"
#include "framework/core/error.hpp"
#include "framework/mesh/polygon_mesher.hpp"
#include "framework/mesh/reference_element.hpp"

namespace xefg {
namespace {

Mesh<2> l_shape_mesh(bool quadratic) {
  PolygonDomain d;
  d.outer.vertices = {{-1, -1}, {0, -1}, {0, 0}, {1, 0}, {1, 1}, {-1, 1}};
  d.outer.edge_names = {"bottom", "notch_x", "notch_y", "right", "top", "left"};
  PolygonMeshOptions o;
  o.max_edge_length = 0.4;
  o.quadratic = quadratic;
  return mesh_polygon(d, o);
}

double signed_area(const Mesh<2>& m, Index c) {
  const auto n = m.cell_nodes(c);
  const Vec<2> a = m.nodes[static_cast<std::size_t>(n[0])], b = m.nodes[static_cast<std::size_t>(n[1])],
               p = m.nodes[static_cast<std::size_t>(n[2])];
  return 0.5 * ((b - a)[0] * (p - a)[1] - (b - a)[1] * (p - a)[0]);
}

double smallest_angle(const Mesh<2>& m) {
  double smallest = std::numbers::pi;
  for (Index c = 0; c < m.n_cells(); ++c) {
    const auto n = m.cell_nodes(c);
    for (int k = 0; k < 3; ++k) {
      const Vec<2> a = m.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>(k)])];
      const Vec<2> u = m.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>((k + 1) % 3)])] - a;
      const Vec<2> v = m.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>((k + 2) % 3)])] - a;
      smallest = std::min(smallest, std::acos(u.dot(v) / (u.norm() * v.norm())));
    }
  }
  return smallest;
}

/// Conformity, area, orientation and boundary lengths of a refined mesh against the original.
void check_valid(const Mesh<2>& coarse, const Mesh<2>& fine) {
  double area = 0.0, coarse_area = 0.0;
  for (Index c = 0; c < coarse.n_cells(); ++c) coarse_area += signed_area(coarse, c);
  std::map<std::pair<Index, Index>, int> uses;
  for (Index c = 0; c < fine.n_cells(); ++c) {
    const double a = signed_area(fine, c);
    EXPECT_GT(a, 0.0) << "cell " << c;
    area += a;
    const auto n = fine.cell_nodes(c);
    for (int k = 0; k < 3; ++k) {
      const Index p = n[static_cast<std::size_t>(k)], q = n[static_cast<std::size_t>((k + 1) % 3)];
      ++uses[{std::min(p, q), std::max(p, q)}];
    }
  }
  EXPECT_NEAR(area, coarse_area, 1e-12);
  int boundary_edges = 0;
  for (const auto& [edge, count] : uses) {
    EXPECT_LE(count, 2);
    boundary_edges += count == 1;
  }
  int facets = 0;
  for (const auto& [name, group] : fine.boundaries) {
    facets += static_cast<int>(group.size());
    const auto length = [](const Mesh<2>& m, const std::vector<BoundaryFacet>& g) {
      double l = 0.0;
      for (const BoundaryFacet& f : g) {
        const auto fn = face_nodes(m.cell_type, f.face);
        const auto n = m.cell_nodes(f.cell);
        l += (m.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>(fn[0])])] -
              m.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>(fn[1])])])
                 .norm();
      }
      return l;
    };
    EXPECT_NEAR(length(fine, group), length(coarse, coarse.boundaries.at(name)), 1e-12) << name;
  }
  EXPECT_EQ(facets, boundary_edges) << "every boundary edge in one group, no interior edge in any";
}

TEST(LongestEdgeBisection, RefinesMarkedCellsConformingAndKeepsTheAngles) {
  Mesh<2> mesh = l_shape_mesh(false);
  const Mesh<2> initial = mesh;
  const double initial_angle = smallest_angle(mesh);
  for (int round = 0; round < 6; ++round) {
    std::vector<char> marked(static_cast<std::size_t>(mesh.n_cells()), 0);
    Index count = 0;
    for (Index c = 0; c < mesh.n_cells(); ++c) {
      Vec<2> centroid = Vec<2>::Zero();
      for (const Index v : mesh.cell_nodes(c)) centroid += mesh.nodes[static_cast<std::size_t>(v)] / 3.0;
      if (centroid.norm() < 0.5 * std::pow(0.7, round)) marked[static_cast<std::size_t>(c)] = 1, ++count;
    }
    ASSERT_GT(count, 0);
    const Mesh<2> fine = refine_longest_edge(mesh, marked);
    check_valid(mesh, fine);
    EXPECT_GE(fine.n_cells(), mesh.n_cells() + count) << "each marked cell is split";
    for (Index v = 0; v < mesh.n_nodes(); ++v)
      EXPECT_EQ(fine.nodes[static_cast<std::size_t>(v)], mesh.nodes[static_cast<std::size_t>(v)]) << "old nodes stay";
    EXPECT_EQ(fine.node_sets.at("top_left"), mesh.node_sets.at("top_left"));
    mesh = fine;
  }
  check_valid(initial, mesh);
  EXPECT_GE(smallest_angle(mesh), 0.5 * initial_angle);
}

// The grading rule: conforming bisection with the angle bound keeps neighbouring nodes' spacings
// (the mean length of a node's edges) within a ratio of 3 of each other, however strong the
// refinement towards a point (measured: at most 2.3 on the adaptive L-shape's EFG run, whose
// spacings span 7,800x).
TEST(LongestEdgeBisection, NeighbouringSpacingsStayWithinTheGradingRatio) {
  Mesh<2> mesh = l_shape_mesh(false);
  for (int round = 0; round < 16; ++round) {
    std::vector<char> marked(static_cast<std::size_t>(mesh.n_cells()), 0);
    for (Index c = 0; c < mesh.n_cells(); ++c)
      for (const Index v : mesh.cell_nodes(c))
        if (mesh.nodes[static_cast<std::size_t>(v)].norm() < 1e-12) marked[static_cast<std::size_t>(c)] = 1;
    mesh = refine_longest_edge(mesh, marked);
  }
  std::map<std::pair<Index, Index>, double> edges;
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const auto n = mesh.cell_nodes(c);
    for (int k = 0; k < 3; ++k) {
      const Index p = n[static_cast<std::size_t>(k)], q = n[static_cast<std::size_t>((k + 1) % 3)];
      edges[{std::min(p, q), std::max(p, q)}] =
          (mesh.nodes[static_cast<std::size_t>(p)] - mesh.nodes[static_cast<std::size_t>(q)]).norm();
    }
  }
  std::vector<double> sum(static_cast<std::size_t>(mesh.n_nodes()), 0.0), count(sum.size(), 0.0);
  for (const auto& [e, length] : edges)
    for (const Index v : {e.first, e.second})
      sum[static_cast<std::size_t>(v)] += length, ++count[static_cast<std::size_t>(v)];
  const auto spacing = [&](Index v) { return sum[static_cast<std::size_t>(v)] / count[static_cast<std::size_t>(v)]; };
  double worst = 1.0, smallest = 1e300, largest = 0.0;
  for (const auto& [e, length] : edges) {
    const double a = spacing(e.first), b = spacing(e.second);
    worst = std::max(worst, std::max(a / b, b / a));
    smallest = std::min(smallest, std::min(a, b));
    largest = std::max(largest, std::max(a, b));
  }
  std::cerr << "neighbour spacing ratio " << worst << ", spacings span " << largest / smallest << "\n";
  EXPECT_GT(largest / smallest, 100.0) << "the refinement is strongly graded";
  EXPECT_LE(worst, 3.0);
}

// The parent map, and k bisections per cycle (BisectionStrategy, [adaptivity] bisections = 1, 2,
// 3, every value the schema allows): each marked cell's area is then covered by at least 2^k
// cells, every one of them inside its parent (centroid test), and the mesh stays valid.
TEST(LongestEdgeBisection, KBisectionsPerCycleGiveEachMarkedCellTwoToTheKDescendants) {
  const Mesh<2> mesh = l_shape_mesh(false);
  std::vector<char> marked(static_cast<std::size_t>(mesh.n_cells()), 0);
  marked[0] = marked[static_cast<std::size_t>(mesh.n_cells() / 2)] = 1;
  std::vector<Index> parent;
  const Mesh<2> once = refine_longest_edge(mesh, marked, {}, &parent);
  ASSERT_EQ(parent.size(), static_cast<std::size_t>(once.n_cells()));
  const auto centroid = [](const Mesh<2>& m, Index c) {
    Vec<2> x = Vec<2>::Zero();
    for (const Index v : m.cell_nodes(c)) x += m.nodes[static_cast<std::size_t>(v)] / 3.0;
    return x;
  };
  const auto inside = [&](const Vec<2>& x, Index c) {  // x in cell c of `mesh` (counter-clockwise)
    const auto n = mesh.cell_nodes(c);
    for (int e = 0; e < 3; ++e) {
      const Vec<2> a = mesh.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>(e)])];
      const Vec<2> b = mesh.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>((e + 1) % 3)])];
      if ((b - a)[0] * (x - a)[1] - (b - a)[1] * (x - a)[0] < -1e-14) return false;
    }
    return true;
  };
  for (Index k = 0; k < once.n_cells(); ++k)
    EXPECT_TRUE(inside(centroid(once, k), parent[static_cast<std::size_t>(k)]));
  for (const int bisections : {1, 2, 3}) {
    const BisectionStrategy strategy(false, {}, bisections);
    const Mesh<2> fine = strategy.adapt(mesh, ErrorEstimate{}, marked);
    check_valid(mesh, fine);
    for (const Index c : {Index{0}, mesh.n_cells() / 2}) {
      int descendants = 0;
      for (Index k = 0; k < fine.n_cells(); ++k) descendants += inside(centroid(fine, k), c) ? 1 : 0;
      EXPECT_GE(descendants, 1 << bisections) << "cell " << c << ", " << bisections << " bisections";
    }
  }
}

TEST(LongestEdgeBisection, QuadraticMeshesGetSharedMidsideNodes) {
  const Mesh<2> mesh = l_shape_mesh(true);
  std::vector<char> marked(static_cast<std::size_t>(mesh.n_cells()), 0);
  for (Index c = 0; c < mesh.n_cells(); c += 3) marked[static_cast<std::size_t>(c)] = 1;
  const Mesh<2> fine = refine_longest_edge(mesh, marked);
  check_valid(mesh, fine);
  std::map<std::pair<Index, Index>, Index> midside_of;
  for (Index c = 0; c < fine.n_cells(); ++c) {
    const auto n = fine.cell_nodes(c);
    for (int k = 0; k < 3; ++k) {
      const Index p = n[static_cast<std::size_t>(k)], q = n[static_cast<std::size_t>((k + 1) % 3)];
      const Index m = n[static_cast<std::size_t>(3 + k)];
      EXPECT_LT((fine.nodes[static_cast<std::size_t>(m)] -
                 0.5 * (fine.nodes[static_cast<std::size_t>(p)] + fine.nodes[static_cast<std::size_t>(q)]))
                    .norm(),
                1e-14);
      const auto [it, inserted] = midside_of.try_emplace({std::min(p, q), std::max(p, q)}, m);
      EXPECT_EQ(it->second, m) << "one midside node per edge";
    }
  }
}

TEST(LongestEdgeBisection, RefusesQuadrilaterals) {
  Mesh<2> q;
  q.cell_type = CellType::Q4;
  EXPECT_THROW(refine_longest_edge(q, {}), InputError);
}

}  // namespace
}  // namespace xefg
