// The explicit residual estimator of FEM elasticity on triangles (Babuška & Rheinboldt 1978;
// Verfürth, A Posteriori Error Estimation Techniques, 2013, §4.2): per cell K
//   η_K² = (1/E_K) [ h_K² ‖f + div σ_h‖²_K + ½ Σ_{E ⊂ ∂K interior} h_E ‖⟦σ_h n⟧‖²_E
//                    + Σ_{E ⊂ ∂K Neumann} h_E ‖t − σ_h n‖²_E ],
// h_K the cell's diameter, h_E the edge's length, ⟦·⟧ the jump across the edge. It bounds the
// energy-norm error from above and below up to constants that depend on the cells' shape and ν
// and are not computed: the estimate drives marking, but it is not calibrated (its effectivity
// is reported; GetFEM's gradient-jump indicator measures 4.7–7.2 on the L-shape). Edges of a
// boundary group with a Dirichlet condition carry no term; every other boundary edge is Neumann
// (the scene's tractions on its group, or traction-free). div σ_h is exact: zero on T3, and on
// T6 σ_h is linear in the cell and its gradient is fitted from three points.
// Invariant: Lagrange FE fields (interpolating, the mesh's own cells); plane models only.
#pragma once

#include "adaptivity/estimate/error_estimator.hpp"
#include "adaptivity/estimate/recovery_estimator.hpp"
#include "framework/assembly/static_elasticity.hpp"

namespace xefg {

/// InputError for a non-triangle mesh or an axisymmetric or 3D model. `scheme` integrates
/// ‖u_h‖²_E (the relative estimate's denominator); edges use `edge_points` Gauss points.
ErrorEstimate residual_estimate(const Mesh<2>& mesh, const Field<2>& field, const QuadratureScheme<2>& scheme,
                                const ElasticityProblem<2>& problem, int edge_points = 3);

/// residual_estimate behind the ErrorEstimator interface: Lagrange FE only (it needs the
/// interpolating field's jumps on the mesh's own cells), so it refuses meshfree methods.
class ResidualEstimator final : public ErrorEstimator {
 public:
  [[nodiscard]] std::string name() const override { return "residual"; }
  [[nodiscard]] std::string refusal(const MethodInfo& method) const override;
  [[nodiscard]] ErrorEstimate estimate(const EstimatorInput& input) const override;
};

}  // namespace xefg
