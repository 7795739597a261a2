// What an a-posteriori error estimator returns for one solved cycle: the indicator η_K² of
// each mesh cell, its share per node, Σ η_K² and the discrete energy ‖u_h‖_E² that makes the
// estimate relative. Invariant: cell_eta2 has one entry per mesh cell, node_eta2 one per node.
#pragma once

#include <vector>

#include "framework/mesh/mesh.hpp"

namespace xefg {

struct ErrorEstimate {
  std::vector<double> cell_eta2;  ///< η_K² per mesh cell
  std::vector<double> node_eta2;  ///< per mesh node: a third of each adjacent cell's η_K²
  double total2 = 0.0;            ///< Σ η_K²
  double energy2 = 0.0;           ///< ‖u_h‖_E² = ∫ σ_hᵀ D⁻¹ σ_h
  /// The relative estimate η / √(‖u_h‖² + η²) (the exact energy norm's estimate in the
  /// denominator, as ‖u‖² = ‖u_h‖² + ‖u − u_h‖² for a Galerkin projection).
  [[nodiscard]] double relative() const;
};

/// Σ η_K², and node_eta2 (a third of each adjacent cell's η_K² to each corner) from cell_eta2:
/// the common tail of every estimator.
void finish_estimate(const Mesh<2>& mesh, ErrorEstimate& estimate);

}  // namespace xefg
