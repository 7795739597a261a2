// Unstructured triangle meshes (T3 or T6) of a polygonal domain with holes, by constrained
// Delaunay refinement (CGAL Mesh_2; CGAL is included only by the .cpp). Output invariants:
// triangles are counter-clockwise, every edge is at most the local size, boundary groups and
// node sets are keyed by input edge names, and T6 midpoints are shared and exact midpoints.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "framework/core/types.hpp"
#include "framework/mesh/mesh.hpp"

namespace xefg {

/// A closed simple polygon; edge i runs from vertex i to vertex (i + 1) mod n. Either
/// orientation is accepted.
struct PolygonLoop {
  std::vector<Vec<2>> vertices;
  /// Optional name of each edge (size n). Empty vector, or an empty entry, means the edge
  /// takes the loop name.
  std::vector<std::string> edge_names;
  /// Loop name; when empty it defaults to "outer" for the outer loop and "hole<k>" for hole k.
  std::string name;
};

/// The region inside `outer` and outside every hole. Holes must lie strictly inside the
/// outer loop and must neither touch each other, the outer loop nor be nested.
struct PolygonDomain {
  PolygonLoop outer;
  std::vector<PolygonLoop> holes;
};

struct PolygonMeshOptions {
  /// Global size bound h > 0: no triangle edge is longer than h.
  double max_edge_length = 0.0;
  /// Lower bound on the smallest triangle angle, in [0, 34] degrees. Refinement provably
  /// terminates up to 20.7 degrees (CGAL Mesh_2 manual, Delaunay_mesh_criteria_2); larger
  /// bounds work in practice (Shewchuk, "Triangle", 1996, reports termination up to ~33.8).
  /// Near input angles smaller than this bound some triangles may stay below it.
  double min_angle_deg = 25.0;
  /// false: T3 cells; true: T6 cells with midpoints of the straight edges, shared by the
  /// neighbouring triangles (boundary midpoints lie on the input edges).
  bool quadratic = false;
  /// Optional local size h(x) > 0. The size bound of a triangle is
  /// min(max_edge_length, size_field(centroid)); the field must be positive and finite.
  std::function<double(const Vec<2>&)> size_field;
  /// Safety limit on the number of mesh vertices (corner nodes); refinement stops with an
  /// InputError once it is exceeded (guards against a size that is too small by mistake).
  std::size_t max_vertices = 2'000'000;
};

/// The fewest vertices a mesh of a region of `area` with `n_holes` holes needs at max_edge_length
/// h (the bound mesh_polygon checks against max_vertices before meshing).
double polygon_mesh_min_vertices(double area, double h, std::size_t n_holes);

/// Meshes the domain. Boundary group and node set names are the edge names: the group holds
/// every (cell, local face) whose face, in face_nodes order, lies on an input edge of that
/// name (input edges are split into several facets); the node set holds all nodes on those
/// edges (midpoints included for T6), sorted and unique. Each loop corner between two
/// differently named edges is also a one-node set "<edge ending there>_<edge starting there>"
/// (e.g. "left_bottom"), for point constraints. Throws InputError for invalid input:
/// fewer than 3 vertices, non-finite coordinates, repeated consecutive vertices,
/// self-intersecting or touching loops, holes outside the outer loop or nested, edge_names of
/// the wrong size, max_edge_length <= 0, min_angle_deg outside [0, 34], a non-positive size
/// field value, or exceeding max_vertices.
Mesh<2> mesh_polygon(const PolygonDomain& domain, const PolygonMeshOptions& options);

}  // namespace xefg
