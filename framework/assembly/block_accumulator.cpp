#include "framework/assembly/block_accumulator.hpp"

#include <algorithm>
#include <string>

#include <Eigen/Core>

#include "framework/core/error.hpp"

namespace xefg {

void BlockAccumulator::reset(Index n_basis, int nc, int capacity) {
  // An add left unflushed (an exception): its columns back to zero, its ids out of the block.
  const auto used_rows = (members_.size() + 1) * static_cast<std::size_t>(nc_);
  for (std::size_t m = 0; m < members_.size() * static_cast<std::size_t>(nc_); ++m)
    std::fill_n(block_.begin() + static_cast<std::ptrdiff_t>(m * static_cast<std::size_t>(rows_)), used_rows, 0.0);
  for (const Index i : members_) local_[static_cast<std::size_t>(i)] = 0;
  members_.clear();
  if (local_.size() < static_cast<std::size_t>(n_basis)) local_.resize(static_cast<std::size_t>(n_basis), 0);
  nc_ = nc;
  capacity_ = capacity;
  rows_ = static_cast<Index>(capacity + 1) * nc;
  // The block is all zero here (flush() zeroes what it used), whatever its layout was.
  const std::size_t size = static_cast<std::size_t>(rows_) * static_cast<std::size_t>(capacity * nc);
  if (block_.size() < size) block_.resize(size, 0.0);
}

void BlockAccumulator::add(std::span<const Index> ids, const double* ke, Index ld, const BasisGraphView& graph,
                           double* values) {
  if (ids.size() > static_cast<std::size_t>(capacity_))
    throw Error("BlockAccumulator: a cell of " + std::to_string(ids.size()) + " shapes in a block of " +
                std::to_string(capacity_));
  std::size_t fresh = 0;
  for (const Index i : ids) fresh += local_[static_cast<std::size_t>(i)] == 0;
  if (members_.size() + fresh > static_cast<std::size_t>(capacity_)) flush(graph, values);
  cell_local_.resize(ids.size());
  for (std::size_t a = 0; a < ids.size(); ++a) {
    Index& l = local_[static_cast<std::size_t>(ids[a])];
    if (l == 0) {
      members_.push_back(ids[a]);
      l = static_cast<Index>(members_.size());
    }
    cell_local_[a] = l;
  }
  if (nc_ == 2)
    add_cell<2>(ids, ke, ld);
  else if (nc_ == 3)
    add_cell<3>(ids, ke, ld);
  else
    add_cell<0>(ids, ke, ld);
}

template <int NC>
void BlockAccumulator::add_cell(std::span<const Index> ids, const double* ke, Index ld) {
  const int nc = NC > 0 ? NC : nc_;
  const auto n = static_cast<int>(ids.size());
  for (int b = 0; b < n; ++b)
    for (int l = 0; l < nc; ++l) {
      // Block column (member of b)·nc + l; block rows (1 + member of a)·nc + k.
      double* __restrict col =
          block_.data() + static_cast<std::size_t>((cell_local_[static_cast<std::size_t>(b)] - 1) * nc + l) *
                              static_cast<std::size_t>(rows_);
      const double* __restrict src = ke + static_cast<std::ptrdiff_t>(b * nc + l) * ld;
      for (int a = 0; a < n; ++a) {
        double* dst = col + static_cast<std::size_t>(cell_local_[static_cast<std::size_t>(a)] * nc);
        if constexpr (NC == 2) {  // one SIMD add per node block row
          Eigen::Map<Eigen::Array2d>(dst) += Eigen::Map<const Eigen::Array2d>(src + 2 * a);
        } else {
          for (int k = 0; k < nc; ++k) dst[k] += src[a * nc + k];
        }
      }
    }
}

void BlockAccumulator::flush(const BasisGraphView& graph, double* values) {
  if (members_.empty()) return;
  if (nc_ == 2)
    flush_block<2>(graph, values);
  else if (nc_ == 3)
    flush_block<3>(graph, values);
  else
    flush_block<0>(graph, values);
  for (const Index i : members_) local_[static_cast<std::size_t>(i)] = 0;
  members_.clear();
}

template <int NC>
void BlockAccumulator::flush_block(const BasisGraphView& graph, double* values) {
  const int nc = NC > 0 ? NC : nc_;
  const auto used_rows = static_cast<std::size_t>((members_.size() + 1) * static_cast<std::size_t>(nc));
  for (std::size_t m = 0; m < members_.size(); ++m) {
    const auto b = static_cast<std::size_t>(members_[m]);
    const Index* row = graph.cols + graph.offsets[b];
    const Index row_len = graph.offsets[b + 1] - graph.offsets[b];
    const std::size_t base = static_cast<std::size_t>(graph.offsets[b]) * static_cast<std::size_t>(nc * nc);
    for (int l = 0; l < nc; ++l) {
      double* __restrict dst = values + base + static_cast<std::size_t>(l) * static_cast<std::size_t>(row_len * nc);
      double* __restrict src = block_.data() + (m * static_cast<std::size_t>(nc) + static_cast<std::size_t>(l)) *
                                                   static_cast<std::size_t>(rows_);
      // Every graph column: a member's rows, or the zero row block 0 (no branch).
      for (Index p = 0; p < row_len; ++p) {
        const double* from = src + static_cast<std::size_t>(local_[static_cast<std::size_t>(row[p])] * nc);
        for (int k = 0; k < nc; ++k) dst[static_cast<std::size_t>(p * nc + k)] += from[k];
      }
      std::fill(src, src + used_rows, 0.0);
    }
  }
}

}  // namespace xefg
