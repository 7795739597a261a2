// The unit square [0, 1]² meshed by the polygon mesher into triangles of at most `size` edge
// length (T6 when quadratic), its sides named bottom, right, top, left: the tests' common patch.
#pragma once

#include "framework/mesh/polygon_mesher.hpp"

namespace xefg::test {

inline Mesh<2> unit_square_mesh(double size, bool quadratic = false) {
  PolygonDomain d;
  d.outer.vertices = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  d.outer.edge_names = {"bottom", "right", "top", "left"};
  PolygonMeshOptions o;
  o.max_edge_length = size;
  o.quadratic = quadratic;
  return mesh_polygon(d, o);
}

}  // namespace xefg::test
