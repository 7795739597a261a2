// A mesh as a binary record of a checkpoint (framework/io/binary_io.hpp): cell type, nodes,
// connectivity, boundary groups, node sets and regions, exactly (bit for bit), so that a run
// restarted on a re-discretised body rebuilds the same approximation.
#pragma once

#include <iosfwd>

#include "framework/mesh/mesh.hpp"

namespace xefg {

template <int dim>
void put_mesh(std::ostream& out, const Mesh<dim>& mesh);
/// Reads a mesh put_mesh wrote; the stream is left failed when it is short or inconsistent.
template <int dim>
Mesh<dim> get_mesh(std::istream& in);

}  // namespace xefg
