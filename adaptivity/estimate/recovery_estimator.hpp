// The Zienkiewicz–Zhu recovery estimator (Zienkiewicz & Zhu 1987) for any 2D elasticity field
// on a triangle mesh (FEM T3/T6, or EFG with the mesh as its background): the stress σ_h of the
// field is projected onto the continuous piecewise-linear space of the mesh's corner nodes
// (lumped L2 projection: σ*_v = ∫ N_v σ_h / ∫ N_v), and the indicator of cell K is
// η_K² = ∫_K (σ* − σ_h)ᵀ D⁻¹ (σ* − σ_h), the estimate of the energy-norm error ‖u − u_h‖_E².
// Invariant: the scheme's cell c is mesh cell c (Gauss on the mesh cells).
#pragma once

#include <vector>

#include "framework/field/field.hpp"
#include "framework/materials/elastic_model.hpp"
#include "framework/materials/material_map.hpp"
#include "framework/mesh/mesh.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

struct ErrorEstimate {
  std::vector<double> cell_eta2;  ///< η_K² per mesh cell
  double total2 = 0.0;            ///< Σ η_K²
  double energy2 = 0.0;           ///< ‖u_h‖_E² = ∫ σ_hᵀ D⁻¹ σ_h
  /// The relative estimate η / √(‖u_h‖² + η²) (the exact energy norm's estimate in the
  /// denominator, as ‖u‖² = ‖u_h‖² + ‖u − u_h‖² for a Galerkin projection).
  [[nodiscard]] double relative() const;
};

ErrorEstimate recovery_estimate(const Mesh<2>& mesh, const Field<2>& field, const QuadratureScheme<2>& scheme,
                                ElasticModel model, const MaterialMap& material);

}  // namespace xefg
