// The compressible neo-Hookean solid (Bonet & Wood 2008, §6.4.3; Simo & Hughes 1998,
// §9.2): stored energy Ψ = ½μ(tr C − 3) − μ ln J + ½λ (ln J)², hence the Kirchhoff stress
//   τ = μ (b − I) + λ ln J I,    b = F Fᵀ, J = det F,
// with the Lamé constants of E and ν; at F = I its tangent is that of linear elasticity. No
// history. Registered as "neo-hookean" behind FiniteStrainMaterial.
#pragma once

#include <string>
#include <vector>

#include "framework/materials/finite_strain_material.hpp"

namespace xefg {

struct NeoHookeanLaw {
  static constexpr const char* name = "neo-hookean";
  IsotropicElastic elastic;  ///< E, ν (Lamé: μ = E / 2(1 + ν), λ = Eν / (1 + ν)(1 − 2ν))

  [[nodiscard]] std::vector<std::string> history_names() const { return {}; }
  /// Scalar: double, Dual<6> or Dual<10> (explicitly instantiated).
  template <class Scalar>
  Mat3Of<Scalar> kirchhoff_stress(const Mat3Of<Scalar>& F, const double* in, double* out) const;
  [[nodiscard]] IsotropicElastic small_strain_elastic() const { return elastic; }
};

using NeoHookeanMaterial = FiniteStrainMaterialOf<NeoHookeanLaw>;

}  // namespace xefg
