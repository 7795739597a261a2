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

namespace xefg {

/// The centroid of cell c's points (unweighted; the origin for a cell without points).
template <int dim>
Vec<dim> cell_centroid(const QuadratureScheme<dim>& scheme, Index c, std::vector<QuadraturePoint<dim>>& scratch);

template <int dim>
class RankScheme final : public QuadratureScheme<dim> {
 public:
  RankScheme(const QuadratureScheme<dim>& base, std::shared_ptr<const CoordinateBisection<dim>> parts, int rank);
  /// A rank's part of a scheme it owns (a boundary rule).
  RankScheme(std::unique_ptr<QuadratureScheme<dim>> base, std::shared_ptr<const CoordinateBisection<dim>> parts,
             int rank);

  /// The base's indices of the cells of this rank.
  [[nodiscard]] const std::vector<Index>& cells() const { return cells_; }

  [[nodiscard]] Index n_cells() const override { return static_cast<Index>(cells_.size()); }
  void cell_points(Index c, std::vector<QuadraturePoint<dim>>& out) const override {
    base_.cell_points(cells_[static_cast<std::size_t>(c)], out);
  }
  void reinit(Index c, const Approximation<dim>& approximation, PointValues<dim>& pv) const override {
    base_.reinit(cells_[static_cast<std::size_t>(c)], approximation, pv);
  }
  void cell_support(Index c, const Approximation<dim>& approximation, std::vector<Index>& ids) const override {
    base_.cell_support(cells_[static_cast<std::size_t>(c)], approximation, ids);
  }
  [[nodiscard]] std::string name() const override { return base_.name(); }
  [[nodiscard]] bool integration_constraint_applies() const override { return base_.integration_constraint_applies(); }
  /// This rank's facets of the base's rule.
  [[nodiscard]] std::unique_ptr<QuadratureScheme<dim>> boundary_rule(const Mesh<dim>& mesh, const std::string& group,
                                                                     int degree) const override;

 private:
  std::unique_ptr<QuadratureScheme<dim>> owned_;
  const QuadratureScheme<dim>& base_;
  std::shared_ptr<const CoordinateBisection<dim>> parts_;
  int rank_;
  std::vector<Index> cells_;
};

extern template class RankScheme<2>;
extern template class RankScheme<3>;

}  // namespace xefg
