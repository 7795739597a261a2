// The boundary of a deformed 2D body as polygon loops for re-meshing (R-adaptivity as LS-DYNA
// means it: a new discretisation of the deformed body): the boundary facets of the mesh,
// chained into closed loops through their vertex nodes at the given (current) positions, each
// edge named after its boundary group. Vertices closer than min_spacing to the last one kept
// are dropped (crowded, compressed stretches), except where the group name changes, so the
// mesher sees neither near-duplicate points nor lost corners. The loop of largest area is the
// outer one; the others are holes.
#pragma once

#include <vector>

#include "framework/mesh/polygon_mesher.hpp"

namespace xefg {

PolygonDomain deformed_domain(const Mesh<2>& mesh, const std::vector<Vec<2>>& positions, double min_spacing);

/// Signed area of a loop (counter-clockwise positive).
double signed_area(const std::vector<Vec<2>>& loop);

}  // namespace xefg
