#include "framework/mesh/coordinate_bisection.hpp"

#include <algorithm>
#include <numeric>

#include "framework/core/error.hpp"

namespace xefg {

template <int dim>
CoordinateBisection<dim>::CoordinateBisection(std::span<const Vec<dim>> points, std::span<const double> weights,
                                              int n_parts)
    : n_parts_(n_parts) {
  if (n_parts < 1) throw Error("coordinate bisection into " + std::to_string(n_parts) + " parts");
  if (!weights.empty() && weights.size() != points.size())
    throw Error("coordinate bisection: " + std::to_string(weights.size()) + " weights for " +
                std::to_string(points.size()) + " points");
  std::vector<Index> ids(points.size());
  std::iota(ids.begin(), ids.end(), 0);
  build(ids, points, weights, 0, n_parts);
}

template <int dim>
int CoordinateBisection<dim>::build(std::vector<Index>& ids, std::span<const Vec<dim>> points,
                                    std::span<const double> weights, int first_part, int n_parts) {
  const int here = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  if (n_parts == 1) {
    nodes_[static_cast<std::size_t>(here)].part = first_part;
    return here;
  }
  const auto x = [&](Index i) -> const Vec<dim>& { return points[static_cast<std::size_t>(i)]; };
  const auto w = [&](Index i) { return weights.empty() ? 1.0 : weights[static_cast<std::size_t>(i)]; };
  int axis = 0;
  if (!ids.empty()) {
    Vec<dim> lo = x(ids.front()), hi = lo;
    for (const Index i : ids) lo = lo.cwiseMin(x(i)), hi = hi.cwiseMax(x(i));
    (hi - lo).maxCoeff(&axis);
  }
  // The weighted median for n_below of n_parts parts; ties in the coordinate broken by index so
  // that the order (and the cut) is the same on every rank.
  const int n_below = n_parts / 2;
  std::sort(ids.begin(), ids.end(),
            [&](Index a, Index b) { return x(a)[axis] < x(b)[axis] || (x(a)[axis] == x(b)[axis] && a < b); });
  double total = 0.0;
  for (const Index i : ids) total += w(i);
  const double target = total * n_below / n_parts;
  double below = 0.0;
  std::size_t split = 0;
  while (split < ids.size() && below + 0.5 * w(ids[split]) < target) below += w(ids[split++]);
  // The plane halfway between the last point below and the first above; points on the plane
  // (equal coordinates) all go above, as part_of sends them.
  double at = 0.0;
  if (ids.empty())
    at = 0.0;
  else if (split == 0)
    at = x(ids.front())[axis];
  else if (split == ids.size())
    at = x(ids.back())[axis] + 1.0;
  else
    at = 0.5 * (x(ids[split - 1])[axis] + x(ids[split])[axis]);
  std::vector<Index> lower, upper;
  for (const Index i : ids) (x(i)[axis] < at ? lower : upper).push_back(i);
  ids.clear();
  ids.shrink_to_fit();
  const int b = build(lower, points, weights, first_part, n_below);
  const int a = build(upper, points, weights, first_part + n_below, n_parts - n_below);
  Node& node = nodes_[static_cast<std::size_t>(here)];
  node.axis = axis;
  node.at = at;
  node.below = b;
  node.above = a;
  return here;
}

template <int dim>
int CoordinateBisection<dim>::part_of(const Vec<dim>& x) const {
  const Node* node = &nodes_.front();
  while (node->part < 0) node = &nodes_[static_cast<std::size_t>(x[node->axis] < node->at ? node->below : node->above)];
  return node->part;
}

template class CoordinateBisection<2>;
template class CoordinateBisection<3>;

}  // namespace xefg
