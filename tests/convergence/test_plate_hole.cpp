// Kirsch plate (quarter model, exact tractions, meshes refined towards the hole): σ_xx(0, a)
// against 3σ₀ and energy-error convergence, EFG and T6 FEM on CGAL triangles, Q4 and Q9 FEM on
// the structured Coons quadrilaterals (whose geometry is checked first).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "apps/plate_hole/plate_hole.hpp"
#include "apps/plate_hole/quarter_plate_mesh.hpp"
#include "framework/approx/lagrange_fe.hpp"
#include "framework/mesh/reference_element.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"
#include "meshfree/register_meshfree.hpp"

namespace xefg::apps {
namespace {

nlohmann::json run(const MethodInfo& method, double size, std::string bc) {
  PlateHoleOptions o;
  o.method = method;
  o.mesh_size = size;
  o.bc.method = bc;
  return run_plate_hole(o);
}

MethodInfo efg() {
  MlsOptions m;
  m.dilation = 2.0;
  return efg_method(m, 5);
}

TEST(PlateHole, EfgStressConcentrationWithinTwoPercent) {
  const auto r = run(efg(), 0.25, "lagrange");
  EXPECT_NEAR(r["stress_concentration_ratio"].get<double>(), 1.0, 0.02);
}

TEST(PlateHole, EfgEnergyErrorFallsWithRefinement) {
  const double e1 = run(efg(), 1.0, "nitsche")["errors"]["energy_rel"].get<double>();
  const double e2 = run(efg(), 0.5, "nitsche")["errors"]["energy_rel"].get<double>();
  // Measured 1.7 (1.0 → 0.5); at least 1 for a linear basis, below the quadratic 2.
  EXPECT_GT(std::log2(e1 / e2), 1.0);
  EXPECT_LT(std::log2(e1 / e2), 2.0);
}

TEST(PlateHole, T6EnergyRateAndStressConcentration) {
  const auto coarse = run(fem_method("fem-t6"), 0.5, "direct");
  const auto fine = run(fem_method("fem-t6"), 0.25, "direct");
  // Measured 1.7: the polygonal hole (chords) limits T6 below its smooth-case rate 2.
  const double rate =
      std::log2(coarse["errors"]["energy_rel"].get<double>() / fine["errors"]["energy_rel"].get<double>());
  EXPECT_GT(rate, 1.4);
  EXPECT_LT(rate, 2.2);
  EXPECT_NEAR(fine["stress_concentration_ratio"].get<double>(), 1.0, 0.03);
}

}  // namespace
}  // namespace xefg::apps

namespace xefg::apps {
namespace {

TEST(PlateHole, EfgOnACulledAndClippedBackgroundGrid) {
  MlsOptions m;
  MethodInfo method = efg_method(m, 4, "background", 0.2);
  const auto r = run(method, 0.25, "nitsche");
  EXPECT_EQ(r["integration"].get<std::string>(), "background-grid");
  EXPECT_NEAR(r["stress_concentration_ratio"].get<double>(), 1.0, 0.02);
  EXPECT_LT(r["errors"]["energy_rel"].get<double>(), 1e-2);
}

}  // namespace
}  // namespace xefg::apps

namespace xefg::apps {
namespace {

QuarterPlateMeshSpec coarse_quads(CellType type) {
  QuarterPlateMeshSpec s;
  s.radius = 1.0;
  s.half_width = 5.0;
  s.n_circ = 4;
  s.n_radial = 3;
  s.radial_grading = 4.0;
  s.cell_type = type;
  return s;
}

// Σ JxW over 3×3 Gauss: exact for Q4 and Q9 (det J of a biquadratic map has degree 3 per
// direction); MeshGauss also throws if det J ≤ 0 at a Gauss point.
double mesh_area(const Mesh<2>& m) {
  const auto gauss = MeshGauss<2>::with_points_per_direction(m, 3);
  std::vector<QuadraturePoint<2>> points;
  double area = 0.0;
  for (Index c = 0; c < gauss.n_cells(); ++c) {
    gauss.cell_points(c, points);
    for (const auto& p : points) area += p.JxW;
  }
  return area;
}

// Smallest det J over the nodes (corners included) and 4×4 Gauss points of every cell.
double min_jacobian(const Mesh<2>& m) {
  std::vector<Vec<2>> xis;
  for (int a = 0; a < m.nodes_per_cell(); ++a) {
    Vec<2> xi;
    reference_node(m.cell_type, a, xi.data());
    xis.push_back(xi);
  }
  const ReferenceRule rule = tensor_gauss(2, 4);
  for (int q = 0; q < rule.n_points(); ++q) xis.emplace_back(rule.point(q)[0], rule.point(q)[1]);
  double N[max_nodes_per_cell], dN[2 * max_nodes_per_cell];
  double min_det = std::numeric_limits<double>::infinity();
  for (Index c = 0; c < m.n_cells(); ++c) {
    for (const Vec<2>& xi : xis) {
      Vec<2> x;
      Mat<2> J;
      cell_map(m, c, xi, x, J, N, dN);
      min_det = std::min(min_det, J.determinant());
    }
  }
  return min_det;
}

TEST(PlateHoleQuadMesh, AreaIsExactUpToTheArcAndJacobiansArePositive) {
  const QuarterPlateMeshSpec s = coarse_quads(CellType::Q4);
  const double a = s.radius, w = s.half_width;
  const double exact = w * w - 0.25 * std::numbers::pi * a * a;
  // Q4: the hole is the polygon of the 2 n_circ chords, each cutting a segment off the disc.
  const double chords = 2 * s.n_circ * 0.5 * a * a * std::sin(0.25 * std::numbers::pi / s.n_circ);
  const double polygon_error = 0.25 * std::numbers::pi * a * a - chords;
  const Mesh<2> q4 = quarter_plate_mesh(s);
  const double area_q4 = mesh_area(q4);
  EXPECT_NEAR(area_q4, w * w - chords, 1e-12 * w * w);
  EXPECT_NEAR(area_q4 - exact, polygon_error, 1e-12 * w * w);
  EXPECT_GT(min_jacobian(q4), 0.0);
  // Q9: each hole edge is a parabola through three points of the arc. Measured error 2.4e-6
  // against the chords' 5.0e-3 (ratio 4.8e-4); with the hole mid-nodes on the chords it is 1.
  const Mesh<2> q9 = quarter_plate_mesh(coarse_quads(CellType::Q9));
  const double area_q9 = mesh_area(q9);
  EXPECT_LT(std::abs(area_q9 - exact), 2e-3 * polygon_error);
  EXPECT_GT(min_jacobian(q9), 0.0);
}

TEST(PlateHoleQuadMesh, DiagonalIsConformingAndHoleNodesLieOnTheArc) {
  for (const CellType type : {CellType::Q4, CellType::Q9}) {
    const QuarterPlateMeshSpec s = coarse_quads(type);
    const Mesh<2> m = quarter_plate_mesh(s);
    const int p = cell_info(type).order;
    // One lattice of (p n_radial + 1) × (2 p n_circ + 1) nodes: the diagonal column once.
    ASSERT_EQ(m.n_nodes(), (p * s.n_radial + 1) * (2 * p * s.n_circ + 1));
    double min_distance = std::numeric_limits<double>::infinity();
    for (Index i = 0; i < m.n_nodes(); ++i)
      for (Index j = i + 1; j < m.n_nodes(); ++j)
        min_distance = std::min(min_distance,
                                (m.nodes[static_cast<std::size_t>(i)] - m.nodes[static_cast<std::size_t>(j)]).norm());
    EXPECT_GT(min_distance, 1e-3);
    const auto& hole = m.node_sets.at("hole");
    EXPECT_EQ(static_cast<int>(hole.size()), 2 * p * s.n_circ + 1);
    for (const Index n : hole) EXPECT_NEAR(m.nodes[static_cast<std::size_t>(n)].norm(), s.radius, 1e-14);
    EXPECT_EQ(m.boundary("ymin").size(), m.boundary("xmin").size());
    EXPECT_EQ(static_cast<int>(m.boundary("xmax").size()), s.n_circ);
    EXPECT_EQ(static_cast<int>(m.boundary("ymax").size()), s.n_circ);
    for (const Index n : m.node_sets.at("xmax"))
      EXPECT_DOUBLE_EQ(m.nodes[static_cast<std::size_t>(n)][0], s.half_width);
    for (const Index n : m.node_sets.at("ymax"))
      EXPECT_DOUBLE_EQ(m.nodes[static_cast<std::size_t>(n)][1], s.half_width);
    for (const Index n : m.node_sets.at("xmin")) EXPECT_EQ(m.nodes[static_cast<std::size_t>(n)][0], 0.0);
    for (const Index n : m.node_sets.at("ymin")) EXPECT_EQ(m.nodes[static_cast<std::size_t>(n)][1], 0.0);
  }
}

struct Rates {
  double energy, l2;
};

// Observed orders from mesh.size 0.5 to 0.25, which doubles n_circ and n_radial of one fixed
// graded map (quarter_plate_spec: 10 × 15 → 20 × 30 cells per patch).
Rates quad_rates(const std::string& method) {
  const auto coarse = run(fem_method(method), 0.5, "direct");
  const auto fine = run(fem_method(method), 0.25, "direct");
  auto rate = [&](const char* norm) {
    return std::log2(coarse["errors"][norm].get<double>() / fine["errors"][norm].get<double>());
  };
  return {rate("energy_rel"), rate("l2_rel")};
}

TEST(PlateHole, Q4EnergyRateIsOne) {
  // Measured 0.99 (energy errors 2.61e-2 → 1.32e-2).
  EXPECT_NEAR(quad_rates("fem-q4").energy, 1.0, 0.2);
}

TEST(PlateHole, Q9EnergyRateIsTwoAndL2RateThree) {
  // Measured 1.98 (2.04e-3 → 5.19e-4) and L2 3.12. The L2 rate is what sees the isoparametric
  // hole: with Q9 hole mid-nodes moved onto the chords it drops to 2.07 (energy rate still 2.0).
  const Rates r = quad_rates("fem-q9");
  EXPECT_NEAR(r.energy, 2.0, 0.2);
  EXPECT_NEAR(r.l2, 3.0, 0.3);
}

TEST(PlateHole, Q9StressConcentrationWithinTwoPercent) {
  const auto r = run(fem_method("fem-q9"), 0.5, "direct");
  EXPECT_EQ(r["mesh"].get<std::string>(), "coons-quadrilaterals");
  EXPECT_NEAR(r["stress_concentration_ratio"].get<double>(), 1.0, 0.02);  // measured 1.0036
}

}  // namespace
}  // namespace xefg::apps
