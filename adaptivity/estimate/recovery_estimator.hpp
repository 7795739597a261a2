// The Zienkiewicz–Zhu recovery estimator (Zienkiewicz & Zhu 1987) for any 2D elasticity field
// on a triangle mesh (FEM T3/T6, or EFG with the mesh as its background): the stress σ_h of the
// field is projected onto the continuous piecewise-polynomial space P_k of the mesh's straight
// triangles (corners, plus the edges for k = 2), and the indicator of cell K is
// η_K² = ∫_K (σ* − σ_h)ᵀ D⁻¹ (σ* − σ_h), the estimate of the energy-norm error ‖u − u_h‖_E².
// Projections: "consistent" (the global L2 projection M σ* = ∫ N σ_h, one CHOLMOD factor for
// the stress components; reproduces any P_k stress exactly) or "lumped" (k = 1 only:
// σ*_v = ∫ N_v σ_h / ∫ N_v, a nodal average that is exact for a constant stress only).
// Invariant: the scheme's cell c is mesh cell c (Gauss on the mesh cells).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "adaptivity/estimate/error_estimator.hpp"
#include "framework/field/field.hpp"
#include "framework/materials/elastic_model.hpp"
#include "framework/materials/material_map.hpp"
#include "framework/mesh/mesh.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

struct RecoveryOptions {
  /// k of the recovered space P_k: 1 or 2; 0 takes the mesh's own order (T3: 1, T6: 2). EFG on
  /// a T3 background recovers into P1 whatever its basis: measured on the adaptive L-shape, a P2
  /// recovery of EFG stresses is nearly the EFG stress itself (effectivity 0.1–0.2).
  int degree = 0;
  std::string projection = "consistent";  ///< "consistent" or "lumped" (k = 1)
};

/// InputError for a non-triangle mesh, a degree other than 0, 1 or 2, or a lumped P2 projection.
ErrorEstimate recovery_estimate(const Mesh<2>& mesh, const Field<2>& field, const QuadratureScheme<2>& scheme,
                                ElasticModel model, const MaterialMap& material, const RecoveryOptions& options = {});

/// recovery_estimate behind the ErrorEstimator interface: any method on a triangle mesh.
class RecoveryEstimator final : public ErrorEstimator {
 public:
  explicit RecoveryEstimator(RecoveryOptions options) : options_(std::move(options)) {}
  [[nodiscard]] std::string name() const override { return "recovery"; }
  [[nodiscard]] ErrorEstimate estimate(const EstimatorInput& input) const override;

 private:
  RecoveryOptions options_;
};

}  // namespace xefg
