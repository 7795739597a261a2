// The Saint Venant–Kirchhoff hyperelastic solid: the second Piola–Kirchhoff stress
// S = λ tr(E) I + 2μ E of the Green–Lagrange strain E = ½(FᵀF − I), and the first P = F S
// (Belytschko, Liu & Moran 2000, §5.4.2). Objective (a rigid rotation gives no stress) and
// exact linear elasticity for small strains; it softens under strong compression, so it
// serves elastic dynamics at moderate strain. In 2D it is plane strain (E_zz = 0, S_zz = λ tr E).
#pragma once

#include "framework/core/types.hpp"

namespace xefg {

struct LameParameters {
  double lambda = 0.0;  ///< λ, Pa (the 3D value, also in plane strain)
  double mu = 0.0;      ///< μ = G, Pa
  /// From the bulk modulus K and the shear modulus G: λ = K − 2G/3.
  static LameParameters from_bulk_shear(double bulk, double shear) { return {bulk - 2.0 * shear / 3.0, shear}; }
  [[nodiscard]] double young() const { return mu * (3.0 * lambda + 2.0 * mu) / (lambda + mu); }
};

/// Green–Lagrange strain of the deformation gradient F.
template <int dim>
Mat<dim> green_lagrange_strain(const Mat<dim>& F) {
  return 0.5 * (F.transpose() * F - Mat<dim>::Identity());
}

/// The second Piola–Kirchhoff stress S(F).
template <int dim>
Mat<dim> svk_second_piola(const Mat<dim>& F, const LameParameters& lame) {
  const Mat<dim> E = green_lagrange_strain<dim>(F);
  return lame.lambda * E.trace() * Mat<dim>::Identity() + 2.0 * lame.mu * E;
}

/// The out-of-plane second Piola–Kirchhoff stress of plane strain, S_zz = λ tr E.
inline double svk_plane_strain_szz(const Mat<2>& F, const LameParameters& lame) {
  return lame.lambda * green_lagrange_strain<2>(F).trace();
}

}  // namespace xefg
