// A 2D domain bounded by loops of straight edges and circular arcs, each edge with a boundary
// name: what a scene describes as geometry.type = "polygon". discretise() turns arcs into
// chords (vertices exactly on the circle) for the CGAL mesher; a size field grades the mesh
// towards named edges or points. Invariant: each loop is closed (the last edge ends at the
// loop's start); a loop with one arc edge back to its start is a full circle.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "framework/mesh/polygon_mesher.hpp"

namespace xefg {

struct CurveEdge {
  Vec<2> to = Vec<2>::Zero();    ///< end point; the start is the previous edge's end
  std::string name;              ///< boundary name ("" → the loop's name)
  std::optional<Vec<2>> center;  ///< set: a circular arc about it (from and to equidistant)
  bool clockwise = false;        ///< arc direction
  int segments = 0;              ///< arc chords; 0: from the local mesh size
};

struct CurveLoop {
  Vec<2> start = Vec<2>::Zero();
  std::vector<CurveEdge> edges;
  std::string name;  ///< default boundary name of its edges
};

struct CurvedPolygon {
  CurveLoop outer;
  std::vector<CurveLoop> holes;
};

/// Local refinement: the mesh size grows from `size` at the named edges (or at a point) by
/// `growth` per unit distance, h(x) = size + growth · dist(x, target) (capped by the global size).
struct SizeRefinement {
  std::string boundary;         ///< edges of this name, or
  std::optional<Vec<2>> point;  ///< this point
  double size = 0.0;
  double growth = 0.5;
};

/// The polygon the mesher takes: arcs split into chords no longer than the local size (at
/// least `segments`, at least 2 per quarter circle). Throws InputError for an arc whose ends
/// are not equidistant from its centre (relative 1e-6), a zero-length edge, or an open loop.
PolygonDomain discretise(const CurvedPolygon& domain, double max_size,
                         const std::vector<SizeRefinement>& refinements = {});

/// h(x) = min over refinements of size_r + growth_r · dist(x, target_r), on the discretised
/// edges of the domain; empty function when there are no refinements. Throws InputError
/// naming an unknown boundary (with the known names).
std::function<double(const Vec<2>&)> refinement_size_field(const PolygonDomain& domain,
                                                           const std::vector<SizeRefinement>& refinements);

/// The domain's circular arcs as a projection: a point of a boundary whose edges are all arcs of
/// one circle is moved radially onto it; a point of any other boundary (one with a straight edge,
/// or arcs of two circles) is returned unchanged.
using ArcProjection = std::function<Vec<2>(const std::string& boundary, const Vec<2>& x)>;
ArcProjection arc_projection(const CurvedPolygon& domain);

/// Moves every node of the mesh's boundary groups onto their arcs (after mesh_polygon, whose
/// Steiner points and T6 midpoints lie on the chords): the boundary is then interpolated, not
/// a polygon, and T6 cells on an arc become curved (isoparametric). A move is at most the
/// chord's sagitta, c^2 / (8 r) for a chord c.
void snap_to_arcs(Mesh<2>& mesh, const ArcProjection& project);

}  // namespace xefg
