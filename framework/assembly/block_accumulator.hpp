// Dense accumulation of neighbouring cells' matrices before they go into the global matrix.
// The cell matrices of a run of cells are summed into one dense block over the union of their
// basis functions; the block is then added into K once, walking each member's graph row. The
// per-cell alternative locates every (a, b) pair of every cell in the graph, which for large
// supports (MLS: ~75 shapes per cell, ~200 graph neighbours per basis) costs as much as the
// scatter itself. Invariants: between flushes, local_[i] = 1 + the block index of basis i
// (0 when i is not in the block), the block's row block 0 is zero (it absorbs graph columns
// outside the block), and after flush() the block is zero and local_ is all 0 again.
#pragma once

#include <span>
#include <vector>

#include "framework/core/types.hpp"

namespace xefg {

/// A CSR basis graph (row b: cols[offsets[b] .. offsets[b+1]), sorted) and the CSC value
/// layout make_matrix gives it: column dof(b, l) of K starts at offsets[b]·nc² + l·(row
/// length)·nc, and holds rows dof(cols[p], k) at p·nc + k.
struct BasisGraphView {
  const Index* offsets = nullptr;
  const Index* cols = nullptr;
};

class BlockAccumulator {
 public:
  /// Empties the block for a graph of n_basis functions with nc components, capacity bases.
  void reset(Index n_basis, int nc, int capacity);
  [[nodiscard]] int capacity() const { return capacity_; }
  /// Adds the n·nc square cell matrix ke (column-major, leading dimension ld; shape a's
  /// component k is row a·nc + k) of the shapes ids; flushes first when they do not fit.
  /// Needs n ≤ capacity (Error otherwise).
  void add(std::span<const Index> ids, const double* ke, Index ld, const BasisGraphView& graph, double* values);
  /// Adds the block into K's values (every (member, member) pair must be in the graph: only
  /// graph entries are written, the rest is dropped) and empties it.
  void flush(const BasisGraphView& graph, double* values);

 private:
  template <int NC>
  void add_cell(std::span<const Index> ids, const double* ke, Index ld);
  template <int NC>
  void flush_block(const BasisGraphView& graph, double* values);
  int nc_ = 1;
  int capacity_ = 0;
  Index rows_ = 0;              ///< (capacity + 1) · nc: the leading dimension of block_
  std::vector<Index> local_;    ///< per basis: 1 + block index, 0 outside
  std::vector<Index> members_;  ///< basis ids in block order
  std::vector<Index> cell_local_;
  std::vector<double> block_;  ///< column-major, rows_ × capacity·nc
};

}  // namespace xefg
