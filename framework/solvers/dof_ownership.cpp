#include "framework/solvers/dof_ownership.hpp"

#include <string>

#include "framework/core/error.hpp"

namespace xefg {

DofOwnership own_dofs(std::span<const int> rank_of_basis, int n_components, int n_ranks) {
  DofOwnership out;
  out.first.assign(static_cast<std::size_t>(n_ranks) + 1, 0);
  for (const int r : rank_of_basis) {
    if (r < 0 || r >= n_ranks)
      throw Error("dof ownership: rank " + std::to_string(r) + " of " + std::to_string(n_ranks) + " ranks");
    out.first[static_cast<std::size_t>(r) + 1] += n_components;
  }
  for (std::size_t r = 1; r < out.first.size(); ++r) out.first[r] += out.first[r - 1];
  std::vector<Index> next(out.first.begin(), out.first.end() - 1);
  out.global.resize(rank_of_basis.size() * static_cast<std::size_t>(n_components));
  for (std::size_t i = 0; i < rank_of_basis.size(); ++i) {
    Index& row = next[static_cast<std::size_t>(rank_of_basis[i])];
    for (int k = 0; k < n_components; ++k) out.global[i * static_cast<std::size_t>(n_components) + k] = row++;
  }
  return out;
}

}  // namespace xefg
