// The ranks' shares of the dofs in a distributed run: each basis function (all its components)
// belongs to one rank, and a global numbering gives each rank one contiguous range of rows
// (PETSc's row ownership): rank r owns [first[r], first[r + 1]), in xefg's dof order. Computed
// from data every rank holds, so it is identical on every rank without communication.
// Invariants: global is a permutation of [0, n_dofs); first is non-decreasing from 0 to n_dofs.
#pragma once

#include <span>
#include <vector>

#include "framework/core/types.hpp"

namespace xefg {

struct DofOwnership {
  std::vector<Index> global;  ///< xefg dof (basis · n_components + component) → global row
  std::vector<Index> first;   ///< n_ranks + 1 entries
  [[nodiscard]] int n_ranks() const { return static_cast<int>(first.size()) - 1; }
  [[nodiscard]] Index n_owned(int rank) const {
    return first[static_cast<std::size_t>(rank) + 1] - first[static_cast<std::size_t>(rank)];
  }
};

/// The ownership of the dofs of basis functions owned by rank_of_basis (values in [0, n_ranks)).
DofOwnership own_dofs(std::span<const int> rank_of_basis, int n_components, int n_ranks);

}  // namespace xefg
