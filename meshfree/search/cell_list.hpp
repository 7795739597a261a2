// Uniform-grid cell list over a fixed point set (nodes, particles): points are sorted into
// bins of edge `bin_size` once (O(N), counting sort into CSR storage), and a query visits
// the 3^dim bins around x, so a fixed-radius search costs O(1) per query when bin_size is the
// search radius. Shared by EFG supports and SPH neighbour lists. Points outside the initial
// bounding box are clamped into the border bins (queries stay correct, just slower).
#pragma once

#include <array>
#include <vector>

#include "framework/core/types.hpp"

namespace xefg {

template <int dim>
class CellList {
 public:
  CellList(const std::vector<Vec<dim>>& points, double bin_size);

  /// Calls f(i) for every point i in the bins within `reach` bins of x (a superset of the
  /// points within reach · bin_size of x); f filters by its own distance test. A finer grid
  /// with reach 2 tests fewer candidates than reach 1 (about 2× fewer in 3D).
  template <class F>
  void for_each_candidate(const Vec<dim>& x, F&& f, int reach = 1) const {
    std::array<int, dim> c = bin_of(x);
    std::array<int, dim> lo, hi;
    for (int k = 0; k < dim; ++k) lo[k] = std::max(0, c[k] - reach), hi[k] = std::min(n_[k] - 1, c[k] + reach);
    if constexpr (dim == 2) {
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) visit(i + n_[0] * j, f);
    } else {
      for (int l = lo[2]; l <= hi[2]; ++l)
        for (int j = lo[1]; j <= hi[1]; ++j)
          for (int i = lo[0]; i <= hi[0]; ++i) visit(i + n_[0] * (j + n_[1] * l), f);
    }
  }
  [[nodiscard]] double bin_size() const { return h_; }

 private:
  template <class F>
  void visit(int bin, F& f) const {
    for (Index e = start_[static_cast<std::size_t>(bin)]; e < start_[static_cast<std::size_t>(bin) + 1]; ++e)
      f(items_[static_cast<std::size_t>(e)]);
  }
  [[nodiscard]] std::array<int, dim> bin_of(const Vec<dim>& x) const;
  Vec<dim> lo_;
  double h_;
  std::array<int, dim> n_{};
  std::vector<Index> start_;  ///< CSR offsets per bin
  std::vector<Index> items_;  ///< point indices sorted by bin
};

extern template class CellList<2>;
extern template class CellList<3>;

}  // namespace xefg
