// Recursive coordinate bisection (Berger & Bokhari 1987): space cut by planes normal to the
// longest side of each part's bounding box, at the weighted median of the points it holds, until
// there are n_parts parts. It partitions the cells of a distributed run (by their points'
// centroid) and, with the same cuts, the nodes, boundary facets and any other point, identically
// on every rank without communication. Invariants: part_of(x) ∈ [0, n_parts); the point set's
// parts hold weights proportional to their share of the parts (up to ties at a cut).
#pragma once

#include <span>
#include <vector>

#include "framework/core/types.hpp"

namespace xefg {

template <int dim>
class CoordinateBisection {
 public:
  /// Cuts for `points` (weights: one per point, > 0; empty: all 1) into n_parts ≥ 1 parts.
  CoordinateBisection(std::span<const Vec<dim>> points, std::span<const double> weights, int n_parts);

  [[nodiscard]] int n_parts() const { return n_parts_; }
  /// The part of the region x lies in: points with x[axis] < the cut go to the lower side.
  [[nodiscard]] int part_of(const Vec<dim>& x) const;

 private:
  /// A cut (part < 0: axis, position, children) or a leaf (its part).
  struct Node {
    int part = -1;
    int axis = 0;
    double at = 0.0;
    int below = -1, above = -1;
  };
  int build(std::vector<Index>& ids, std::span<const Vec<dim>> points, std::span<const double> weights, int first_part,
            int n_parts);
  std::vector<Node> nodes_;
  int n_parts_ = 1;
};

extern template class CoordinateBisection<2>;
extern template class CoordinateBisection<3>;

}  // namespace xefg
