// Stress intensity factors by the domain interaction integral (Yau, Wang & Corten 1980; Moës,
// Dolbow & Belytschko 1999, eq. 40), in the tip frame:
//   I = ∫_A [σ_ij ∂u_i^aux/∂x₁ + σ_ij^aux ∂u_i/∂x₁ − σ_ik ε_ik^aux δ_1j] ∂q/∂x_j dA,
// K_I = E' I(mode I aux, K = 1) / 2, K_II = E' I(mode II aux) / 2, and the J integral
// J = ∫_A [σ_ij ∂u_i/∂x₁ − ½ σ_ik ε_ik δ_1j] ∂q/∂x_j dA. The weight q interpolates nodal values
// with the approximation's nodal functions: q_I = 1 for nodes within `radius` of the tip, 0
// otherwise, so ∂q/∂x is non-zero only in the ring of cells the circle r = radius crosses.
// Integrated with the solve's scheme (cut cells split along the crack). One material (the
// crack's), plane stress or plane strain.
#pragma once

#include "enrichment/crack/crack.hpp"
#include "framework/field/field.hpp"
#include "framework/materials/elastic_model.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

struct FractureParameters {
  double K_I = 0.0, K_II = 0.0;
  double J = 0.0;         ///< the J integral itself
  double J_from_K = 0.0;  ///< (K_I² + K_II²) / E'
  double q_radius = 0.0;
  Index q_nodes = 0;  ///< nodes with q = 1
};

FractureParameters interaction_integral(const Field<2>& field, const QuadratureScheme<2>& scheme, ElasticModel model,
                                        const IsotropicElastic& material, const TipFrame& tip, double radius);

/// The same on a model of the half on the tip frame's +e2 side of the crack line, for a body and
/// load symmetric about it (mode I): the full ring's integrals are twice the half's for the
/// symmetric actual and mode-I auxiliary fields, and the mode-II one vanishes, so K_I and J
/// are doubled and K_II = 0.
FractureParameters symmetric_half_interaction_integral(const Field<2>& field, const QuadratureScheme<2>& scheme,
                                                       ElasticModel model, const IsotropicElastic& material,
                                                       const TipFrame& tip, double radius);

}  // namespace xefg
