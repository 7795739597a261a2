#include "meshfree/search/support_search.hpp"

#include <algorithm>
#include <cmath>

namespace xefg {

template <int dim>
SupportSearch<dim>::SupportSearch(const std::vector<Vec<dim>>& nodes, const std::vector<double>& radius) {
  if (nodes.empty()) return;
  const double largest = *std::max_element(radius.begin(), radius.end());
  constexpr int max_levels = 48;  // radii below largest / 2^48 share the last level
  std::vector<std::vector<Index>> ids(max_levels);
  std::vector<double> level_radius(max_levels, 0.0);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const int l = std::clamp(static_cast<int>(std::floor(std::log2(largest / radius[i]))), 0, max_levels - 1);
    ids[static_cast<std::size_t>(l)].push_back(static_cast<Index>(i));
    level_radius[static_cast<std::size_t>(l)] = std::max(level_radius[static_cast<std::size_t>(l)], radius[i]);
  }
  for (int l = 0; l < max_levels; ++l) {
    if (ids[static_cast<std::size_t>(l)].empty()) continue;
    Level level;
    level.radius = level_radius[static_cast<std::size_t>(l)];
    level.ids = std::move(ids[static_cast<std::size_t>(l)]);
    std::vector<Vec<dim>> points;
    points.reserve(level.ids.size());
    for (const Index I : level.ids) points.push_back(nodes[static_cast<std::size_t>(I)]);
    // Bins of half the level's radius: a query box x ± r overlaps about 5^dim of them.
    level.cells = CellList<dim>(points, 0.5 * level.radius);
    levels_.push_back(std::move(level));
  }
}

template class SupportSearch<2>;
template class SupportSearch<3>;

}  // namespace xefg
