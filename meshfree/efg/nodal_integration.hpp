// Nodal integration of meshfree Galerkin methods: one integration point per node L, weight
// A_L = area of the node's Voronoi cell clipped to the (convex) domain.
//   direct   (DNI): gradients ∇φ_I(x_L) at the node — unstable (spurious low-energy modes)
//            and fails the linear patch test; kept to show how it fails.
//   smoothed (SCNI, Chen, Wu, Yoon & You 2001, IJNME 50:435, eq. 27):
//            b̃_I(x_L) = (1/A_L) ∮_{∂Ω_L} φ_I n dΓ  (Gauss points on the cell edges),
//            which satisfies the integration constraint exactly: linear patch test to round-off.
// Voronoi cells are built by clipping the domain polygon with the bisectors of the nodes
// within a search radius (cell list, O(N)); the cell areas must add up to the domain area,
// which is checked.
#pragma once

#include <memory>

#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

class NodalIntegration final : public QuadratureScheme<2> {
 public:
  /// nodes: the approximation's nodes; domain: convex polygon, counter-clockwise.
  NodalIntegration(const std::vector<Vec<2>>& nodes, const std::vector<Vec<2>>& domain, bool smoothed,
                   int edge_gauss_points = 2);
  /// The convex hull of a mesh's nodes as the domain (checked against the mesh area).
  static std::vector<Vec<2>> convex_domain_of(const Mesh<2>& mesh);

  [[nodiscard]] Index n_cells() const override { return static_cast<Index>(nodes_.size()); }
  void cell_points(Index c, std::vector<QuadraturePoint<2>>& out) const override;
  void reinit(Index c, const Approximation<2>& approximation, PointValues<2>& pv) const override;
  void cell_support(Index c, const Approximation<2>& approximation, std::vector<Index>& ids) const override;
  [[nodiscard]] std::string name() const override { return smoothed_ ? "scni" : "direct-nodal"; }
  /// The Voronoi cells' edges on the domain boundary, with the same edge rule: boundary
  /// integrals (tractions) on it are consistent with the smoothed gradients, so the linear
  /// patch test holds to round-off.
  [[nodiscard]] std::unique_ptr<QuadratureScheme<2>> boundary_scheme() const;
  [[nodiscard]] const std::vector<Vec<2>>& cell_polygon(Index c) const { return cells_[static_cast<std::size_t>(c)]; }
  [[nodiscard]] double cell_area(Index c) const { return areas_[static_cast<std::size_t>(c)]; }

 private:
  std::vector<Vec<2>> nodes_;
  std::vector<Vec<2>> domain_;
  std::vector<std::vector<Vec<2>>> cells_;
  std::vector<double> areas_;
  bool smoothed_;
  ReferenceRule edge_rule_;
};

}  // namespace xefg
