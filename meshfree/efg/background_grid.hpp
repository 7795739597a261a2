// Gauss integration on a background grid of square cells independent of the nodes (the
// classical EFG choice, Belytschko, Lu & Gu 1994): grid cells outside the domain are culled,
// cut cells are integrated on their clipped part only. The domain is given by any 2D mesh
// covering it (e.g. the CGAL triangulation whose nodes carry the EFG basis): each grid cell is
// intersected with the mesh cells it overlaps (convex ∩ convex, Sutherland–Hodgman), the
// pieces are fan-triangulated and integrated with a triangle rule. Invariant: the weights of
// all points sum to the area of the (polygonal) domain.
#pragma once

#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

class BackgroundGridIntegration final : public QuadratureScheme<2> {
 public:
  /// cell_size: grid spacing [m]; degree: triangle-rule degree on every piece.
  BackgroundGridIntegration(const Mesh<2>& domain, double cell_size, int degree);
  [[nodiscard]] Index n_cells() const override { return static_cast<Index>(offsets_.size()) - 1; }
  void cell_points(Index c, std::vector<QuadraturePoint<2>>& out) const override;
  [[nodiscard]] std::string name() const override { return "background-grid"; }
  [[nodiscard]] Index n_culled() const { return n_culled_; }
  [[nodiscard]] Index n_cut() const { return n_cut_; }
  [[nodiscard]] double total_weight() const;

 private:
  std::vector<Index> offsets_;  ///< CSR: points of integration cell c
  std::vector<Vec<2>> x_;
  std::vector<double> w_;
  Index n_culled_ = 0, n_cut_ = 0;
};

}  // namespace xefg
