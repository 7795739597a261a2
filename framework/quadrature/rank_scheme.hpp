// The part of a quadrature scheme that one rank of a distributed run integrates: the cells whose
// points' centroid lies in the rank's region of a CoordinateBisection, and likewise the facets
// of every boundary rule it makes (tractions, weak essential-BC terms). Over the ranks, every
// cell and every facet is integrated exactly once, so the ranks' assembled parts sum to the
// serial system. Invariant: the base (and the bisection) outlive the scheme; cells are in the
// base's order.
#pragma once

#include <memory>
#include <vector>

#include "framework/mesh/coordinate_bisection.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"
#include "framework/quadrature/subset_scheme.hpp"

namespace xefg {

/// The centroid of cell c's points (unweighted; the origin for a cell without points).
template <int dim>
Vec<dim> cell_centroid(const QuadratureScheme<dim>& scheme, Index c, std::vector<QuadraturePoint<dim>>& scratch);

template <int dim>
class RankScheme final : public SubsetScheme<dim> {
 public:
  RankScheme(const QuadratureScheme<dim>& base, std::shared_ptr<const CoordinateBisection<dim>> parts, int rank);
  /// A rank's part of a scheme it owns (a boundary rule).
  RankScheme(std::unique_ptr<QuadratureScheme<dim>> base, std::shared_ptr<const CoordinateBisection<dim>> parts,
             int rank);

  /// This rank's facets of the base's rule.
  [[nodiscard]] std::unique_ptr<QuadratureScheme<dim>> boundary_rule(const Mesh<dim>& mesh, const std::string& group,
                                                                     int degree) const override;

 private:
  std::unique_ptr<QuadratureScheme<dim>> owned_;
  std::shared_ptr<const CoordinateBisection<dim>> parts_;
  int rank_;
};

extern template class RankScheme<2>;
extern template class RankScheme<3>;

}  // namespace xefg
