#include "meshfree/search/cell_list.hpp"

#include <algorithm>
#include <cmath>

#include "framework/core/error.hpp"

namespace xefg {

template <int dim>
CellList<dim>::CellList(const std::vector<Vec<dim>>& points, double bin_size) : h_(bin_size) {
  if (!(bin_size > 0.0)) throw Error("CellList: bin size must be > 0");
  if (points.empty()) throw Error("CellList: no points");
  lo_ = points.front();
  Vec<dim> hi = lo_;
  for (const auto& p : points) lo_ = lo_.cwiseMin(p), hi = hi.cwiseMax(p);
  std::size_t total = 1;
  for (int k = 0; k < dim; ++k) {
    n_[k] = std::max(1, static_cast<int>(std::floor((hi[k] - lo_[k]) / h_)) + 1);
    total *= static_cast<std::size_t>(n_[k]);
  }
  if (total > 50'000'000)
    throw Error("CellList: " + std::to_string(total) + " bins; the bin size is far too small for the domain");
  std::vector<Index> bin(points.size());
  start_.assign(total + 1, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto c = bin_of(points[i]);
    int b = c[dim - 1];
    for (int k = dim - 2; k >= 0; --k) b = b * n_[k] + c[k];
    bin[i] = b;
    ++start_[static_cast<std::size_t>(b) + 1];
  }
  for (std::size_t b = 0; b < total; ++b) start_[b + 1] += start_[b];
  items_.resize(points.size());
  std::vector<Index> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i)
    items_[static_cast<std::size_t>(fill[static_cast<std::size_t>(bin[i])]++)] = static_cast<Index>(i);
}

template <int dim>
std::array<int, dim> CellList<dim>::bin_of(const Vec<dim>& x) const {
  std::array<int, dim> c;
  for (int k = 0; k < dim; ++k) c[k] = std::clamp(static_cast<int>(std::floor((x[k] - lo_[k]) / h_)), 0, n_[k] - 1);
  return c;
}

template class CellList<2>;
template class CellList<3>;

}  // namespace xefg
