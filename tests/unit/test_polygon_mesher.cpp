// Tests of mesh_polygon: exact area of the meshed region, positive (counter-clockwise)
// triangles, the size and angle bounds, holes, named boundary groups and node sets, T6
// midpoints and Euler counts, refinement scaling, a size field and the input errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/mesh/polygon_mesher.hpp"
#include "framework/mesh/reference_element.hpp"

namespace xefg {
namespace {

using V2 = Vec<2>;

PolygonLoop unit_square() {
  PolygonLoop s;
  s.vertices = {V2(0, 0), V2(1, 0), V2(1, 1), V2(0, 1)};
  s.edge_names = {"bottom", "right", "top", "left"};
  s.name = "square";
  return s;
}

// A regular n-gon (counter-clockwise unless reversed).
PolygonLoop ngon(int n, V2 centre, double r, const std::string& name, bool reversed = false) {
  PolygonLoop p;
  p.name = name;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    p.vertices.push_back(centre + r * V2(std::cos(t), std::sin(t)));
  }
  if (reversed) std::reverse(p.vertices.begin(), p.vertices.end());
  return p;
}

double cross(const V2& a, const V2& b) {
  return a[0] * b[1] - a[1] * b[0];
}

V2 node(const Mesh<2>& m, Index c, int a) {
  return m.nodes[static_cast<std::size_t>(m.cell_nodes(c)[static_cast<std::size_t>(a)])];
}

double signed_area(const Mesh<2>& m, Index c) {
  return 0.5 * cross(node(m, c, 1) - node(m, c, 0), node(m, c, 2) - node(m, c, 0));
}

double total_area(const Mesh<2>& m) {
  double a = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) a += signed_area(m, c);
  return a;
}

double shoelace(const std::vector<V2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return std::abs(0.5 * a);
}

double perimeter(const std::vector<V2>& p) {
  double l = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) l += (p[(i + 1) % p.size()] - p[i]).norm();
  return l;
}

// Crossing-number point-in-polygon (the points tested are never on the boundary).
bool inside(const V2& x, const std::vector<V2>& p) {
  bool in = false;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    if ((p[i][1] > x[1]) != (p[j][1] > x[1]) &&
        x[0] < (p[j][0] - p[i][0]) * (x[1] - p[i][1]) / (p[j][1] - p[i][1]) + p[i][0])
      in = !in;
  }
  return in;
}

double distance_to_segment(const V2& x, const V2& a, const V2& b) {
  const V2 t = b - a;
  const double s = std::clamp((x - a).dot(t) / t.squaredNorm(), 0.0, 1.0);
  return (x - (a + s * t)).norm();
}

double max_edge(const Mesh<2>& m, Index c) {
  double l = 0.0;
  for (int e = 0; e < 3; ++e) l = std::max(l, (node(m, c, (e + 1) % 3) - node(m, c, e)).norm());
  return l;
}

double min_angle_deg(const Mesh<2>& m, Index c) {
  double amin = 180.0;
  for (int e = 0; e < 3; ++e) {
    const V2 u = node(m, c, (e + 1) % 3) - node(m, c, e);
    const V2 v = node(m, c, (e + 2) % 3) - node(m, c, e);
    amin = std::min(amin, std::atan2(std::abs(cross(u, v)), u.dot(v)) * 180.0 / std::numbers::pi);
  }
  return amin;
}

void expect_valid(const Mesh<2>& m) {
  ASSERT_GT(m.n_cells(), 0);
  ASSERT_EQ(m.connectivity.size(), static_cast<std::size_t>(m.n_cells() * m.nodes_per_cell()));
  for (Index n : m.connectivity) {
    ASSERT_GE(n, 0);
    ASSERT_LT(n, m.n_nodes());
  }
  for (Index c = 0; c < m.n_cells(); ++c) EXPECT_GT(signed_area(m, c), 0.0) << "cell " << c;
  for (const auto& [name, facets] : m.boundaries)
    for (const BoundaryFacet& f : facets) {
      ASSERT_GE(f.cell, 0);
      ASSERT_LT(f.cell, m.n_cells());
      ASSERT_GE(f.face, 0);
      ASSERT_LT(f.face, 3);
    }
}

// Length of the facet's straight edge (its first two face nodes are the vertices).
std::pair<V2, V2> facet_ends(const Mesh<2>& m, const BoundaryFacet& f) {
  const auto fn = face_nodes(m.cell_type, f.face);
  return {node(m, f.cell, fn[0]), node(m, f.cell, fn[1])};
}

TEST(PolygonMesher, SquareAreaPositiveCellsAndSizeBound) {
  for (bool reversed : {false, true}) {
    PolygonDomain d{unit_square(), {}};
    if (reversed) {
      std::reverse(d.outer.vertices.begin(), d.outer.vertices.end());
      d.outer.edge_names.clear();
    }
    PolygonMeshOptions o;
    o.max_edge_length = 0.1;
    const Mesh<2> m = mesh_polygon(d, o);
    EXPECT_EQ(m.cell_type, CellType::T3);
    expect_valid(m);
    EXPECT_NEAR(total_area(m), 1.0, 1e-12);
    // CGAL's size criterion marks every face whose longest edge exceeds h as imperatively
    // bad and refines until none is left, so the bound holds up to round-off only.
    double lmax = 0.0, amin = 180.0;
    for (Index c = 0; c < m.n_cells(); ++c) {
      lmax = std::max(lmax, max_edge(m, c));
      amin = std::min(amin, min_angle_deg(m, c));
    }
    EXPECT_LE(lmax, 0.1 * (1.0 + 1e-12));
    // The square has no input angle below 25 degrees, so the shape bound holds everywhere.
    EXPECT_GE(amin, 25.0 - 1e-9);
    // About area / (sqrt(3)/4 h^2) = 462 equilateral triangles; Delaunay refinement is coarser
    // than that ideal only by a modest factor in either direction.
    EXPECT_GT(m.n_cells(), 150);
    EXPECT_LT(m.n_cells(), 1000);
  }
}

TEST(PolygonMesher, SquareWithPolygonalHole) {
  const PolygonLoop hole = ngon(32, V2(0.5, 0.5), 0.25, "hole", /*reversed=*/true);
  PolygonDomain d{unit_square(), {hole}};
  PolygonMeshOptions o;
  o.max_edge_length = 0.08;
  const Mesh<2> m = mesh_polygon(d, o);
  expect_valid(m);
  EXPECT_NEAR(total_area(m), 1.0 - shoelace(hole.vertices), 1e-12);
  for (Index c = 0; c < m.n_cells(); ++c) {
    const V2 g = (node(m, c, 0) + node(m, c, 1) + node(m, c, 2)) / 3.0;
    EXPECT_FALSE(inside(g, hole.vertices)) << "centroid in the hole: " << g.transpose();
    EXPECT_LE(max_edge(m, c), 0.08 * (1.0 + 1e-12));
    EXPECT_GE(min_angle_deg(m, c), 25.0 - 1e-9);  // no input angle is below the bound
  }
  ASSERT_TRUE(m.boundaries.count("hole"));
  double hole_length = 0.0;
  for (const BoundaryFacet& f : m.boundaries.at("hole")) {
    const auto [a, b] = facet_ends(m, f);
    hole_length += (b - a).norm();
    // Sub-edge ends lie on the chords, between the apothem and the circumradius.
    const double sagitta = 0.25 * (1.0 - std::cos(std::numbers::pi / 32));
    EXPECT_NEAR((a - V2(0.5, 0.5)).norm(), 0.25, sagitta + 1e-12);
  }
  EXPECT_NEAR(hole_length, perimeter(hole.vertices), 1e-12);
}

TEST(PolygonMesher, ConcaveHoleAndDefaultNames) {
  // L-shaped outer loop with a C-shaped (non-convex) hole; no names given.
  PolygonLoop outer;
  outer.vertices = {V2(0, 0), V2(2, 0), V2(2, 1), V2(1, 1), V2(1, 2), V2(0, 2)};
  PolygonLoop hole;
  hole.vertices = {V2(0.2, 0.2), V2(0.8, 0.2), V2(0.8, 0.3), V2(0.3, 0.3),
                   V2(0.3, 0.7), V2(0.8, 0.7), V2(0.8, 0.8), V2(0.2, 0.8)};
  PolygonMeshOptions o;
  o.max_edge_length = 0.1;
  const Mesh<2> m = mesh_polygon({outer, {hole}}, o);
  expect_valid(m);
  EXPECT_NEAR(total_area(m), 3.0 - shoelace(hole.vertices), 1e-12);
  for (Index c = 0; c < m.n_cells(); ++c) {
    const V2 g = (node(m, c, 0) + node(m, c, 1) + node(m, c, 2)) / 3.0;
    EXPECT_FALSE(inside(g, hole.vertices));
    EXPECT_TRUE(inside(g, outer.vertices));
  }
  EXPECT_EQ(m.boundaries.size(), 2u);
  ASSERT_TRUE(m.boundaries.count("outer"));
  ASSERT_TRUE(m.boundaries.count("hole0"));
  double lo = 0.0, lh = 0.0;
  for (const auto& f : m.boundaries.at("outer")) {
    const auto [a, b] = facet_ends(m, f);
    lo += (b - a).norm();
  }
  for (const auto& f : m.boundaries.at("hole0")) {
    const auto [a, b] = facet_ends(m, f);
    lh += (b - a).norm();
  }
  EXPECT_NEAR(lo, perimeter(outer.vertices), 1e-12);
  EXPECT_NEAR(lh, perimeter(hole.vertices), 1e-12);
}

TEST(PolygonMesher, BoundaryGroupsAndNodeSets) {
  PolygonMeshOptions o;
  o.max_edge_length = 0.15;
  const PolygonLoop sq = unit_square();
  const Mesh<2> m = mesh_polygon({sq, {}}, o);
  expect_valid(m);
  EXPECT_EQ(m.boundaries.size(), 4u);
  // One node set per edge, and one per corner named "<edge ending there>_<edge starting there>".
  EXPECT_EQ(m.node_sets.size(), 8u);
  const std::vector<std::pair<std::string, V2>> corners{
      {"left_bottom", V2(0, 0)}, {"bottom_right", V2(1, 0)}, {"right_top", V2(1, 1)}, {"top_left", V2(0, 1)}};
  for (const auto& [name, at] : corners) {
    ASSERT_TRUE(m.node_sets.count(name)) << name;
    ASSERT_EQ(m.node_sets.at(name).size(), 1u) << name;
    EXPECT_EQ(m.nodes[static_cast<std::size_t>(m.node_sets.at(name).front())], at) << name;
  }
  const std::vector<V2> outward = {V2(0, -1), V2(1, 0), V2(0, 1), V2(-1, 0)};
  for (int e = 0; e < 4; ++e) {
    const std::string& name = sq.edge_names[static_cast<std::size_t>(e)];
    const V2 a = sq.vertices[static_cast<std::size_t>(e)];
    const V2 b = sq.vertices[static_cast<std::size_t>((e + 1) % 4)];
    ASSERT_TRUE(m.boundaries.count(name)) << name;
    double length = 0.0;
    std::set<Index> facet_nodes;
    for (const BoundaryFacet& f : m.boundaries.at(name)) {
      const auto [p, q] = facet_ends(m, f);
      length += (q - p).norm();
      EXPECT_LE(distance_to_segment(p, a, b), 1e-15);
      EXPECT_LE(distance_to_segment(q, a, b), 1e-15);
      // The cell lies to the left of p -> q, so the right-hand normal points outward.
      const V2 t = q - p;
      const V2 normal = V2(t[1], -t[0]).normalized();
      EXPECT_NEAR(normal.dot(outward[static_cast<std::size_t>(e)]), 1.0, 1e-12);
      for (int k : face_nodes(m.cell_type, f.face))
        facet_nodes.insert(m.cell_nodes(f.cell)[static_cast<std::size_t>(k)]);
    }
    EXPECT_NEAR(length, 1.0, 1e-12) << name;
    // The node set is exactly the set of nodes on the edge.
    const auto& ns = m.node_sets.at(name);
    EXPECT_TRUE(std::is_sorted(ns.begin(), ns.end()));
    EXPECT_EQ(std::set<Index>(ns.begin(), ns.end()), facet_nodes);
    std::set<Index> on_edge;
    for (Index n = 0; n < m.n_nodes(); ++n)
      if (distance_to_segment(m.nodes[static_cast<std::size_t>(n)], a, b) < 1e-12) on_edge.insert(n);
    EXPECT_EQ(on_edge, facet_nodes) << name;
    EXPECT_EQ(ns.size(), m.boundaries.at(name).size() + 1);
  }
}

TEST(PolygonMesher, QuadraticMidpointsAndEulerCounts) {
  const PolygonLoop hole = ngon(32, V2(0.5, 0.5), 0.25, "hole");
  PolygonMeshOptions o;
  o.max_edge_length = 0.1;
  const Mesh<2> m3 = mesh_polygon({unit_square(), {hole}}, o);
  o.quadratic = true;
  const Mesh<2> m6 = mesh_polygon({unit_square(), {hole}}, o);
  EXPECT_EQ(m6.cell_type, CellType::T6);
  expect_valid(m6);
  ASSERT_EQ(m6.n_cells(), m3.n_cells());  // refinement is deterministic
  EXPECT_NEAR(total_area(m6), total_area(m3), 1e-14);
  // Euler for a triangulated disc with k holes: V - E + F = 1 - k, so the T6 node count is
  // V + E = 2V + F - 1 + k.
  const Index V = m3.n_nodes(), F = m3.n_cells();
  EXPECT_EQ(m6.n_nodes(), 2 * V + F - 1 + 1);
  // Midpoints are exact edge midpoints; each is shared by the two cells of an interior edge.
  std::map<Index, int> uses;
  for (Index c = 0; c < m6.n_cells(); ++c)
    for (int e = 0; e < 3; ++e) {
      const V2 mid = 0.5 * (node(m6, c, e) + node(m6, c, (e + 1) % 3));
      EXPECT_LE((node(m6, c, 3 + e) - mid).norm(), 1e-15);
      ++uses[m6.cell_nodes(c)[static_cast<std::size_t>(3 + e)]];
    }
  std::size_t boundary_mids = 0;
  for (const auto& [n, k] : uses) {
    EXPECT_TRUE(k == 1 || k == 2);
    if (k == 1) ++boundary_mids;
  }
  std::size_t n_facets = 0;
  for (const auto& [name, facets] : m6.boundaries) n_facets += facets.size();
  EXPECT_EQ(boundary_mids, n_facets);
  // No two nodes coincide (midpoints not duplicated).
  std::vector<std::pair<double, double>> xy;
  for (const V2& x : m6.nodes) xy.emplace_back(x[0], x[1]);
  std::sort(xy.begin(), xy.end());
  EXPECT_EQ(std::adjacent_find(xy.begin(), xy.end()), xy.end());
  // Boundary node sets include the midpoints, which lie on the straight edges.
  const auto& bottom = m6.node_sets.at("bottom");
  EXPECT_EQ(bottom.size(), 2 * m6.boundaries.at("bottom").size() + 1);
  for (Index n : bottom) EXPECT_EQ(m6.nodes[static_cast<std::size_t>(n)][1], 0.0);
  for (const BoundaryFacet& f : m6.boundaries.at("hole")) {
    const auto fn = face_nodes(CellType::T6, f.face);
    ASSERT_EQ(fn.size(), 3u);
    const V2 p = node(m6, f.cell, fn[0]), q = node(m6, f.cell, fn[1]), r = node(m6, f.cell, fn[2]);
    EXPECT_LE((r - 0.5 * (p + q)).norm(), 1e-15);
  }
}

TEST(PolygonMesher, HalvingTheSizeQuadruplesTheCells) {
  const PolygonLoop hole = ngon(32, V2(0.5, 0.5), 0.2, "hole");
  PolygonMeshOptions o;
  Index previous = 0;
  for (double h : {0.1, 0.05, 0.025}) {
    o.max_edge_length = h;
    const Mesh<2> m = mesh_polygon({unit_square(), {hole}}, o);
    if (previous > 0) {
      // Cell count ~ area / h^2, so halving h multiplies it by about 4 (less the boundary).
      const double ratio = static_cast<double>(m.n_cells()) / previous;
      EXPECT_GE(ratio, 3.0) << "h = " << h;
      EXPECT_LE(ratio, 5.5) << "h = " << h;
    }
    previous = m.n_cells();
  }
}

TEST(PolygonMesher, SizeFieldGradesTheMesh) {
  PolygonMeshOptions o;
  o.max_edge_length = 0.2;
  const auto field = [](const V2& x) { return 0.02 + 0.15 * x[0]; };
  o.size_field = field;
  const Mesh<2> m = mesh_polygon({unit_square(), {}}, o);
  expect_valid(m);
  EXPECT_NEAR(total_area(m), 1.0, 1e-12);
  int left = 0, right = 0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    const V2 g = (node(m, c, 0) + node(m, c, 1) + node(m, c, 2)) / 3.0;
    // The criterion evaluates the field at the centroid.
    EXPECT_LE(max_edge(m, c), std::min(0.2, field(g)) * (1.0 + 1e-12));
    (g[0] < 0.5 ? left : right)++;
  }
  EXPECT_GT(left, 3 * right);
}

TEST(PolygonMesher, SmallInputAngleTerminates) {
  // A 10 degree wedge: below the 25 degree bound, handled by CGAL's clusters.
  const double t = 10.0 * std::numbers::pi / 180.0;
  PolygonLoop w;
  w.vertices = {V2(0, 0), V2(1, 0), V2(std::cos(t), std::sin(t))};
  w.edge_names = {"a", "b", "c"};
  PolygonMeshOptions o;
  o.max_edge_length = 0.05;
  const Mesh<2> m = mesh_polygon({w, {}}, o);
  expect_valid(m);
  EXPECT_NEAR(total_area(m), shoelace(w.vertices), 1e-12);
}

void expect_input_error(const PolygonDomain& d, const PolygonMeshOptions& o, const std::string& words) {
  try {
    (void)mesh_polygon(d, o);
    ADD_FAILURE() << "expected InputError containing '" << words << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(PolygonMesher, BadInputThrowsInputError) {
  PolygonMeshOptions o;
  o.max_edge_length = 0.1;
  PolygonLoop two;
  two.vertices = {V2(0, 0), V2(1, 0)};
  expect_input_error({two, {}}, o, "at least 3");

  PolygonMeshOptions zero = o;
  zero.max_edge_length = 0.0;
  expect_input_error({unit_square(), {}}, zero, "max_edge_length");
  PolygonMeshOptions steep = o;
  steep.min_angle_deg = 40.0;
  expect_input_error({unit_square(), {}}, steep, "min_angle_deg");

  PolygonLoop bowtie;
  bowtie.vertices = {V2(0, 0), V2(1, 1), V2(1, 0), V2(0, 1)};
  expect_input_error({bowtie, {}}, o, "self-intersecting");
  PolygonLoop folded;
  folded.vertices = {V2(0, 0), V2(2, 0), V2(1, 0)};
  expect_input_error({folded, {}}, o, "self-intersecting");
  PolygonLoop repeated = unit_square();
  repeated.vertices.insert(repeated.vertices.begin() + 1, V2(0, 0));
  repeated.edge_names.clear();
  expect_input_error({repeated, {}}, o, "repeats vertex");

  expect_input_error({unit_square(), {ngon(8, V2(2, 2), 0.2, "far")}}, o, "not inside");
  expect_input_error({unit_square(), {ngon(8, V2(1, 0.5), 0.2, "crossing")}}, o, "intersect or touch");
  expect_input_error({unit_square(), {ngon(8, V2(0.5, 0.5), 0.3, "big"), ngon(8, V2(0.5, 0.5), 0.1, "small")}}, o,
                     "nested");

  PolygonLoop names = unit_square();
  names.edge_names.pop_back();
  expect_input_error({names, {}}, o, "edge_names");

  PolygonMeshOptions bad_field = o;
  bad_field.size_field = [](const V2&) { return 0.0; };
  expect_input_error({unit_square(), {}}, bad_field, "size_field");
  PolygonMeshOptions tiny = o;
  tiny.max_edge_length = 1e-4;
  tiny.max_vertices = 1000;
  expect_input_error({unit_square(), {}}, tiny, "max_vertices");  // caught before meshing
  PolygonMeshOptions tiny_field = o;
  tiny_field.size_field = [](const V2&) { return 1e-4; };
  tiny_field.max_vertices = 1000;
  expect_input_error({unit_square(), {}}, tiny_field, "max_vertices");  // during refinement
}

}  // namespace
}  // namespace xefg
