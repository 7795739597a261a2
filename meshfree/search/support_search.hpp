// Nodes with support radii of any spread, searched by the supports that may meet a box: the
// nodes are grouped into levels whose radii lie within a factor 2 (level ℓ: r ∈ (R/2^(ℓ+1),
// R/2^ℓ], R the largest radius), each level a cell list with bins of half its own largest
// radius, and a query visits each level's bins within that level's reach. On a graded node set
// (an adaptive mesh's radii span decades) a query visits O(levels) bins of nearby nodes, where
// one list with bins of the largest radius visits every node within it. One level for
// quasi-uniform nodes (the plain cell list). Invariant: a query visits a superset of the nodes
// whose box support [x_I − r_I, x_I + r_I] meets the query box (r_I the node's largest
// half-width), each node once.
#pragma once

#include <vector>

#include "meshfree/search/cell_list.hpp"

namespace xefg {

template <int dim>
class SupportSearch {
 public:
  SupportSearch() = default;
  /// radius[I] > 0: node I's largest support half-width.
  SupportSearch(const std::vector<Vec<dim>>& nodes, const std::vector<double>& radius);

  /// Calls f(I) for every node whose support may meet the box [lo, hi], level after level (so
  /// not in ascending order when there are several levels).
  template <class F>
  void for_each_near_box(const Vec<dim>& lo, const Vec<dim>& hi, F&& f) const {
    for (const Level& level : levels_) {
      const Vec<dim> reach = Vec<dim>::Constant(level.radius);
      level.cells.for_each_in_box(lo - reach, hi + reach, [&](Index k) { f(level.ids[static_cast<std::size_t>(k)]); });
    }
  }
  [[nodiscard]] std::size_t n_levels() const { return levels_.size(); }

 private:
  struct Level {
    double radius = 0.0;     ///< the largest radius of its nodes
    std::vector<Index> ids;  ///< its nodes, ascending
    CellList<dim> cells;     ///< over those nodes (indices into ids)
  };
  std::vector<Level> levels_;
};

extern template class SupportSearch<2>;
extern template class SupportSearch<3>;

}  // namespace xefg
