// Kirsch's infinite plate with a circular hole of radius a under remote tension σ₀ along x
// (Kirsch 1898; Timoshenko & Goodier 1970 §35; formulas as in shared/references/
// elasticity.md), in polar coordinates (r, θ) about the hole centre. κ = 3 − 4ν (plane
// strain) or (3 − ν)/(1 + ν) (plane stress). Checks: σ_xx(0, a) = 3σ₀, σ_yy(a, 0) = −σ₀.
#pragma once

#include "framework/field/error_norms.hpp"
#include "framework/materials/elastic_model.hpp"

namespace xefg::apps {

class KirschExact {
 public:
  KirschExact(double radius, double remote_stress, const IsotropicElastic& m, ElasticModel model);
  [[nodiscard]] Vec<2> displacement(const Vec<2>& x) const;
  /// (σ_xx, σ_yy, σ_xy)
  [[nodiscard]] Vec<3> stress(const Vec<2>& x) const;
  [[nodiscard]] Vec<2> traction(const Vec<2>& x, const Vec<2>& n) const;
  /// u and a displacement "gradient" whose symmetric part is the exact strain D⁻¹σ (all the
  /// energy norm needs; the rotation part is not used).
  [[nodiscard]] ExactSolution<2> as_exact_solution() const;

 private:
  double a_, s0_, mu_, kappa_;
  VoigtMatrix compliance_;
};

}  // namespace xefg::apps
