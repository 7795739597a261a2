// Scene expressions (muParser behind io/expression.hpp) and curved polygons (arcs, closed loops,
// graded size fields). Oracles: the formulas evaluated in C++, the exact area of the meshed
// domain, the circle the arc vertices must lie on.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <thread>

#include "framework/core/error.hpp"
#include "framework/geometry/curved_polygon.hpp"
#include "framework/io/expression.hpp"
#include "framework/io/scene.hpp"

namespace xefg {
namespace {

TEST(Expression, EvaluatesVariablesConstantsAndFunctions) {
  const Expression e("x + 2*y^2 - z + sin(pi/2)", "test");
  EXPECT_FALSE(e.is_constant());
  EXPECT_EQ(e.variables(), (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_DOUBLE_EQ(e({1.0, 2.0, 3.0}), 1.0 + 8.0 - 3.0 + 1.0);
  EXPECT_DOUBLE_EQ(e.at<2>(Vec<2>(0.5, -1.0)), 0.5 + 2.0 + 1.0);  // z = 0 in 2D
  const Expression c("2.5e3 * 2", "test");
  EXPECT_TRUE(c.is_constant());
  EXPECT_DOUBLE_EQ(c({7.0, 8.0, 9.0}), 5e3);
}

TEST(Expression, BadExpressionsAreInputErrorsWithTheirPlace) {
  auto message = [](const std::string& s) -> std::string {
    try {
      const Expression e(s, "scene.toml:3:5: key 'traction[0].t[1]'");
    } catch (const InputError& err) {
      return err.what();
    }
    return "";
  };
  const std::string syntax = message("1e-3 * (x + ");
  EXPECT_NE(syntax.find("scene.toml:3:5: key 'traction[0].t[1]'"), std::string::npos) << syntax;
  EXPECT_NE(syntax.find("position"), std::string::npos) << syntax;
  EXPECT_NE(message("2 * q").find("q"), std::string::npos);  // unknown variable named
  EXPECT_NE(message("  ").find("empty expression"), std::string::npos);
  EXPECT_NE(message("1/0").find("not finite"), std::string::npos);
}

TEST(Expression, IsThreadSafe) {
  const Expression e("3*x - y*y + 0.5*z", "test");
  std::vector<double> worst(2, 0.0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 20000; ++i) {
        const double x = 0.001 * i + t, y = -0.002 * i, z = t - 0.5;
        worst[static_cast<std::size_t>(t)] =
            std::max(worst[static_cast<std::size_t>(t)], std::abs(e({x, y, z}) - (3 * x - y * y + 0.5 * z)));
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_LT(std::max(worst[0], worst[1]), 1e-12);
}

TEST(Expression, SchemaExpressionKeysAcceptNumbersAndStrings) {
  Schema s("test");
  s.add_string("value", "0", "an expression").expression();
  s.add_string_list("t", {}, "expressions").expression();
  const auto p = validate(s, parse_scene_string("value = 1.5e-3\nt = [0, \"2*x\", 3]\n", "scene.toml"));
  EXPECT_EQ(Expression(p.get_string("value"), "")({0, 0, 0}), 1.5e-3);
  EXPECT_EQ(p.get_string_list("t"), (std::vector<std::string>{"0", "2*x", "3"}));
  EXPECT_THROW(validate(s, parse_scene_string("value = true\n", "scene.toml")), InputError);
}

TEST(CurvedPolygon, AFullCircleArcHasItsVerticesOnTheCircle) {
  CurvedPolygon d;
  d.outer.start = Vec<2>(0.0, 0.0);
  d.outer.edges = {{Vec<2>(4, 0), "a", {}, false, 0},
                   {Vec<2>(4, 4), "b", {}, false, 0},
                   {Vec<2>(0, 4), "c", {}, false, 0},
                   {Vec<2>(0, 0), "d", {}, false, 0}};
  CurveLoop hole;
  hole.name = "hole";
  hole.start = Vec<2>(2.5, 2.0);
  hole.edges = {{Vec<2>(2.5, 2.0), "", Vec<2>(2.0, 2.0), false, 0}};
  d.holes.push_back(hole);
  const double h = 0.1;
  const PolygonDomain p = discretise(d, h);
  ASSERT_EQ(p.holes.size(), 1u);
  const auto& v = p.holes[0].vertices;
  EXPECT_GE(v.size(), static_cast<std::size_t>(std::ceil(2 * std::numbers::pi * 0.5 / h)));
  for (const auto& x : v) EXPECT_NEAR((x - Vec<2>(2.0, 2.0)).norm(), 0.5, 1e-14);
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_LE((v[(i + 1) % v.size()] - v[i]).norm(), h * (1 + 1e-12));
  for (const auto& name : p.holes[0].edge_names) EXPECT_EQ(name, "hole");
}

TEST(CurvedPolygon, BadLoopsAreInputErrors) {
  CurvedPolygon open;
  open.outer.start = Vec<2>(0, 0);
  open.outer.edges = {{Vec<2>(1, 0), "", {}, false, 0}, {Vec<2>(1, 1), "", {}, false, 0}};
  EXPECT_THROW(discretise(open, 0.1), InputError);
  CurvedPolygon bad_arc;
  bad_arc.outer.start = Vec<2>(1, 0);
  bad_arc.outer.edges = {{Vec<2>(0, 2), "", Vec<2>(0, 0), false, 0}, {Vec<2>(1, 0), "", {}, false, 0}};
  EXPECT_THROW(discretise(bad_arc, 0.1), InputError);
}

// The L-bracket of apps/solid/bracket-t6.toml: L of area 3, a bolt hole of radius 0.2 and a
// fillet of radius 0.25 filling the re-entrant corner (a square 0.25² less a quarter circle).
TEST(CurvedPolygon, MeshedBracketHasTheExactArea) {
  CurvedPolygon d;
  d.outer.start = Vec<2>(0, 0);
  d.outer.edges = {{Vec<2>(2, 0), "bottom", {}, false, 0}, {Vec<2>(2, 1), "load", {}, false, 0},
                   {Vec<2>(1.25, 1), "top", {}, false, 0}, {Vec<2>(1, 1.25), "fillet", Vec<2>(1.25, 1.25), true, 0},
                   {Vec<2>(1, 2), "inner", {}, false, 0},  {Vec<2>(0, 2), "fixed", {}, false, 0},
                   {Vec<2>(0, 0), "left", {}, false, 0}};
  CurveLoop hole;
  hole.start = Vec<2>(0.7, 0.5);
  hole.edges = {{Vec<2>(0.7, 0.5), "hole", Vec<2>(0.5, 0.5), false, 0}};
  d.holes.push_back(hole);
  const double exact = 3.0 - std::numbers::pi * 0.04 + (0.0625 - std::numbers::pi * 0.0625 / 4.0);
  double previous = 1.0;
  for (const double h : {0.08, 0.02}) {
    const std::vector<SizeRefinement> refine{{"fillet", {}, 0.5 * h, 0.3}};
    const PolygonDomain p = discretise(d, h, refine);
    PolygonMeshOptions o;
    o.max_edge_length = h;
    o.size_field = refinement_size_field(p, refine);
    const Mesh<2> m = mesh_polygon(p, o);
    double area = 0.0;
    for (Index c = 0; c < m.n_cells(); ++c) {
      const auto n = m.cell_nodes(c);
      const Vec<2> a = m.nodes[static_cast<std::size_t>(n[1])] - m.nodes[static_cast<std::size_t>(n[0])];
      const Vec<2> b = m.nodes[static_cast<std::size_t>(n[2])] - m.nodes[static_cast<std::size_t>(n[0])];
      area += 0.5 * (a[0] * b[1] - a[1] * b[0]);
    }
    // Chords cut O(h²) off each arc: the error falls with h² (×16 for h/4; allow ×8).
    const double error = std::abs(area - exact) / exact;
    EXPECT_LT(error, 2e-3) << h;
    EXPECT_LT(error, previous / 8.0) << h;
    previous = error;
    EXPECT_EQ(m.boundaries.count("fillet"), 1u);
    EXPECT_EQ(m.boundaries.count("hole"), 1u);
  }
}

TEST(CurvedPolygon, SnappedMeshHasEveryArcNodeOnItsCircleAndStraightEdgesUntouched) {
  // A quarter annulus between a straight outer square and an arc of radius 1 about the origin,
  // meshed in T6 with 3 chords given: the mesher puts Steiner points and midpoints on the
  // chords; snapping moves every node of the arc onto the circle (at most the sagitta) and no
  // other node.
  CurvedPolygon d;
  d.outer.start = Vec<2>(1, 0);
  d.outer.edges = {{Vec<2>(3, 0), "bottom", {}, false, 0},
                   {Vec<2>(3, 3), "right", {}, false, 0},
                   {Vec<2>(0, 3), "top", {}, false, 0},
                   {Vec<2>(0, 1), "left", {}, false, 0},
                   {Vec<2>(1, 0), "arc", Vec<2>(0, 0), true, 3}};
  PolygonMeshOptions o;
  o.max_edge_length = 0.2;
  o.quadratic = true;
  const Mesh<2> meshed = mesh_polygon(discretise(d, 1.0), o);  // 1.0: the chords stay 3 … 4
  Mesh<2> snapped = meshed;
  snap_to_arcs(snapped, arc_projection(d));
  const std::vector<Index> arc = meshed.boundary_nodes("arc");
  std::vector<char> on_arc(meshed.nodes.size(), 0);
  int moved = 0;
  const double sagitta = 1.0 - std::cos(std::numbers::pi / 12.0);  // 3 chords over 90°
  for (const Index i : arc) {
    const auto k = static_cast<std::size_t>(i);
    on_arc[k] = 1;
    EXPECT_NEAR(snapped.nodes[k].norm(), 1.0, 1e-14);
    const double move = (snapped.nodes[k] - meshed.nodes[k]).norm();
    EXPECT_LE(move, sagitta * (1 + 1e-12));
    moved += move > 1e-6;
  }
  EXPECT_GT(moved, 5) << "the mesher's chord nodes were moved";
  for (std::size_t k = 0; k < meshed.nodes.size(); ++k) {
    if (!on_arc[k]) {
      EXPECT_EQ(snapped.nodes[k], meshed.nodes[k]);
    }
  }
  // A boundary with a straight edge is not an arc: the projection keeps its points.
  EXPECT_EQ(arc_projection(d)("bottom", Vec<2>(2.0, 0.1)), Vec<2>(2.0, 0.1));
}

TEST(CurvedPolygon, SizeFieldGrowsFromTheNamedEdge) {
  PolygonDomain p;
  p.outer.vertices = {Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(1, 1), Vec<2>(0, 1)};
  p.outer.edge_names = {"bottom", "right", "top", "left"};
  const auto h = refinement_size_field(p, {{"bottom", {}, 0.01, 0.5}, {"", Vec<2>(1, 1), 0.02, 0.1}});
  EXPECT_DOUBLE_EQ(h(Vec<2>(0.3, 0.0)), 0.01);
  EXPECT_DOUBLE_EQ(h(Vec<2>(0.3, 0.2)), 0.01 + 0.5 * 0.2);
  EXPECT_NEAR(h(Vec<2>(1.0, 0.9)), 0.02 + 0.1 * 0.1, 1e-15);
  EXPECT_THROW(refinement_size_field(p, {{"botom", {}, 0.01, 0.5}}), InputError);
}

}  // namespace
}  // namespace xefg
