// Gauss on the cells of a triangle mesh, with a graded Duffy rule in the cells that have a corner
// at a singular point (a re-entrant corner, a crack tip): there the triangle is the image of the
// unit square under x = p + ρ((1 − t)(b − p) + t(c − p)), ρ = s^q (Duffy 1982, graded as in
// Schwab 1998 ch. 4), so dx = q s^(2q−1) |det(b − p, c − p)| ds dt, and an n × n Gauss–Legendre
// rule in (s, t) integrates r^(2λ−2) energy densities (λ > 1/2 for any integrable stress
// singularity) to high accuracy where plain Gauss under-counts the corner cells by a few %.
// Invariants: cell c of the scheme is mesh cell c; the rule's weights sum to the cell's area.
#pragma once

#include <vector>

#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

template <int dim>
class SingularVertexGauss final : public QuadratureScheme<dim> {
 public:
  /// degree: the regular cells' Gauss degree; n: points per direction of the graded rule; q: its
  /// radial grading exponent. Singular points that are no mesh corner are ignored.
  SingularVertexGauss(const Mesh<dim>& mesh, int degree, const std::vector<Vec<dim>>& singular_points, int n = 12,
                      double q = 3.0);
  [[nodiscard]] Index n_cells() const override { return regular_.n_cells(); }
  void cell_points(Index c, std::vector<QuadraturePoint<dim>>& out) const override;
  void cell_support(Index c, const Approximation<dim>& approximation, std::vector<Index>& ids) const override {
    regular_.cell_support(c, approximation, ids);
  }
  [[nodiscard]] std::string name() const override { return "mesh-gauss+singular-vertex"; }
  /// The number of cells integrated by the graded rule.
  [[nodiscard]] Index n_singular_cells() const;

 private:
  const Mesh<dim>& mesh_;
  MeshGauss<dim> regular_;
  std::vector<int> singular_corner_;  ///< per cell: the local corner at a singular point, or −1
  ReferenceRule graded_[3];           ///< the graded rule towards reference corner 0, 1, 2
};

extern template class SingularVertexGauss<2>;
extern template class SingularVertexGauss<3>;

}  // namespace xefg
