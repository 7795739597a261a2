// The corner rule of framework/assembly/edge_multipliers.hpp: a slope row at a corner of two
// constrained edges is left out exactly when the other edge's value rows imply it. Cases on a
// 2 × 2 box of Q4 cells: a clamped plate (implied), two symmetry planes of a shell (not implied:
// each fixes another displacement component than the rotation's), a rigid diaphragm beside a
// symmetry plane (implied: the diaphragm holds the rotation's direction), and a sheared box whose
// corners are not right angles (implied only where the slope's own edge also holds the value),
// the same on quadratic facets (T6, Q9: a face lists its vertices, then its mid-side node), and
// two collinear edges (never implied).
#include <gtest/gtest.h>

#include <set>
#include <utility>
#include <vector>

#include "framework/assembly/edge_multipliers.hpp"
#include "framework/mesh/structured_mesh.hpp"

namespace xefg {
namespace {

Mesh<2> box(CellType type = CellType::Q4) {
  BoxSpec<2> spec;
  spec.divisions = {2, 2};
  spec.cell_type = type;
  return structured_mesh(spec);
}

EdgeConstraint value(const std::string& boundary, int axis) {
  return {boundary, false, [axis](const Vec<2>&) { return Vec<3>(Vec<3>::Unit(axis)); }, {}, 0};
}

EdgeConstraint slope(const std::string& boundary, int axis) {
  return {boundary, true, [axis](const Vec<2>&) { return Vec<3>(Vec<3>::Unit(axis)); }, {}, 0};
}

Index corner(const Mesh<2>& mesh, double x, double y) {
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
    if ((mesh.nodes[i] - Vec<2>(x, y)).norm() < 1e-12) return static_cast<Index>(i);
  return -1;
}

TEST(EdgeMultiplierCorners, AClampedPlatesCornerSlopesFollowFromTheOtherEdgesDeflection) {
  const Mesh<2> mesh = box();
  const std::vector<EdgeConstraint> c{value("xmin", 0), slope("xmin", 0), value("ymin", 0), slope("ymin", 0)};
  const auto implied = implied_corner_slopes(mesh, c, 1);
  const Index o = corner(mesh, 0.0, 0.0);
  EXPECT_EQ(implied, (std::set<std::pair<std::size_t, Index>>{{1, o}, {3, o}}));
}

TEST(EdgeMultiplierCorners, TwoSymmetryPlanesKeepBothRotationRowsAtTheirCorner) {
  // A shell's symmetry edge: the plane's normal component and the rotation u,n · a3 (a3 = z here).
  const Mesh<2> mesh = box();
  const std::vector<EdgeConstraint> c{value("xmax", 0), slope("xmax", 2), value("ymin", 1), slope("ymin", 2)};
  EXPECT_TRUE(implied_corner_slopes(mesh, c, 3).empty());
}

TEST(EdgeMultiplierCorners, ADiaphragmHoldsTheSymmetryPlanesRotationAtTheirCorner) {
  // The diaphragm fixes y and z on xmin; the symmetry edge ymin's rotation row has direction z.
  const Mesh<2> mesh = box();
  const std::vector<EdgeConstraint> c{value("xmin", 1), value("xmin", 2), value("ymin", 1), slope("ymin", 2)};
  const auto implied = implied_corner_slopes(mesh, c, 3);
  EXPECT_EQ(implied, (std::set<std::pair<std::size_t, Index>>{{3, corner(mesh, 0.0, 0.0)}}));
}

TEST(EdgeMultiplierCorners, AtACornerThatIsNotARightAngleTheSlopesOwnEdgeMustHoldTheValueToo) {
  // Shear the box (x += y / 2): the corners of xmin with ymin and ymax are 63.4° and 116.6°.
  Mesh<2> mesh = box();
  for (Vec<2>& x : mesh.nodes) x[0] += 0.5 * x[1];
  // ymin clamped (w and slope), xmin a symmetry edge (slope only): ∂w/∂n on xmin also takes the
  // derivative along xmin, which nothing holds, so the rotation row stays; ymin's slope row at
  // the same corner does not follow from xmin either (xmin holds no value).
  const std::vector<EdgeConstraint> symmetry{value("ymin", 0), slope("ymin", 0), slope("xmin", 0)};
  EXPECT_TRUE(implied_corner_slopes(mesh, symmetry, 1).empty());
  // Both clamped: each corner slope follows from the two edges' deflection rows.
  const std::vector<EdgeConstraint> clamped{value("ymin", 0), slope("ymin", 0), value("xmin", 0), slope("xmin", 0)};
  const Index o = corner(mesh, 0.0, 0.0);
  EXPECT_EQ(implied_corner_slopes(mesh, clamped, 1), (std::set<std::pair<std::size_t, Index>>{{1, o}, {3, o}}));
  // On the unsheared box the symmetry edge's rotation at the clamped corner is implied.
  EXPECT_EQ(implied_corner_slopes(box(), symmetry, 1), (std::set<std::pair<std::size_t, Index>>{{2, o}}));
}

TEST(EdgeMultiplierCorners, QuadraticFacetsGiveTheCornersAngleFromTheirVertices) {
  for (const CellType type : {CellType::Q9, CellType::T6}) {
    Mesh<2> mesh = box(type);
    for (Vec<2>& x : mesh.nodes) x[0] += 0.5 * x[1];
    const Index o = corner(mesh, 0.0, 0.0);
    const std::vector<EdgeConstraint> symmetry{value("ymin", 0), slope("ymin", 0), slope("xmin", 0)};
    EXPECT_TRUE(implied_corner_slopes(mesh, symmetry, 1).empty()) << static_cast<int>(type);
    const std::vector<EdgeConstraint> clamped{value("ymin", 0), slope("ymin", 0), value("xmin", 0), slope("xmin", 0)};
    EXPECT_EQ(implied_corner_slopes(mesh, clamped, 1), (std::set<std::pair<std::size_t, Index>>{{1, o}, {3, o}}))
        << static_cast<int>(type);
    EXPECT_EQ(implied_corner_slopes(box(type), symmetry, 1), (std::set<std::pair<std::size_t, Index>>{{2, o}}))
        << static_cast<int>(type);
  }
}

TEST(EdgeMultiplierCorners, TwoCollinearClampedEdgesKeepTheirSlopeRows) {
  // ymin split at x = 0.5 into two named edges: ∂w/∂n there follows from no tangential derivative.
  Mesh<2> mesh = box();
  const auto& ymin = mesh.boundaries.at("ymin");
  ASSERT_EQ(ymin.size(), 2u);
  mesh.boundaries["left"] = {ymin[0]};
  mesh.boundaries["right"] = {ymin[1]};
  const std::vector<EdgeConstraint> c{value("left", 0), slope("left", 0), value("right", 0), slope("right", 0)};
  EXPECT_TRUE(implied_corner_slopes(mesh, c, 1).empty());
}

}  // namespace
}  // namespace xefg
