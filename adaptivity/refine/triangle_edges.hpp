// Undirected edges of a triangle mesh as (min, max) node pairs, hashable, shared by the
// refinement (bisection) and the relocation of triangle meshes. Corner k's edge is (k, k + 1),
// the same numbering as the triangles' local faces.
#pragma once

#include <array>
#include <functional>
#include <utility>
#include <vector>

#include "framework/core/types.hpp"
#include "framework/mesh/mesh.hpp"

namespace xefg {

using Edge = std::pair<Index, Index>;  ///< (min, max) node indices

inline Edge edge_of(Index a, Index b) {
  return a < b ? Edge{a, b} : Edge{b, a};
}

struct EdgeHash {
  std::size_t operator()(const Edge& e) const {
    return std::hash<Index>{}(e.first) * 0x9e3779b97f4a7c15ULL ^ std::hash<Index>{}(e.second);
  }
};

/// The corner triangles of a T3 or T6 mesh.
inline std::vector<std::array<Index, 3>> corner_triangles(const Mesh<2>& mesh) {
  std::vector<std::array<Index, 3>> tri(static_cast<std::size_t>(mesh.n_cells()));
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const auto n = mesh.cell_nodes(c);
    tri[static_cast<std::size_t>(c)] = {n[0], n[1], n[2]};
  }
  return tri;
}

}  // namespace xefg
