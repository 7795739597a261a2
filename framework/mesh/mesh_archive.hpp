// A mesh as the records of a checkpoint section ("mesh", framework/io/checkpoint.hpp; the
// records of framework/core/binary_io.hpp): cell type, nodes, connectivity, boundary groups,
// node sets and regions, exactly (bit for bit), so that a run restarted on a re-discretised
// body rebuilds the same approximation. The reader validates what it reads (a checkpoint is
// untrusted): a known cell type, finite nodes, every index in range, and a size the memory
// guard accepts.
#pragma once

#include <iosfwd>

#include "framework/core/binary_io.hpp"
#include "framework/mesh/mesh.hpp"

namespace xefg {

template <int dim>
void put_mesh(std::ostream& out, const Mesh<dim>& mesh);
/// Reads a mesh put_mesh wrote; InputError "corrupt checkpoint (...)" naming the file when it
/// is short or inconsistent, the memory guard's InputError when it is too large.
template <int dim>
Mesh<dim> get_mesh(binary::CheckpointReader& in);

}  // namespace xefg
