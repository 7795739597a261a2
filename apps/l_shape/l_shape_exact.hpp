// The L-shaped panel's exact mode-I corner field (Szabó & Babuška 1991; formulas and values in
// shared/references/adaptivity.md): L = [−1, 1]² minus (0, 1) × (−1, 0), re-entrant corner at
// the origin (interior angle 3π/2), notch faces traction-free. u ∝ r^λ and σ ∝ r^(λ−1) with λ
// the smallest root of sin(λω) + λ sin ω = 0 (0.5444837…, found here by Newton); the stress does
// not depend on the material. Invariant: θ ∈ [−3π/4, 3π/4] about the bisector, continuous on L.
#pragma once

#include "framework/field/error_norms.hpp"
#include "framework/materials/elastic_model.hpp"

namespace xefg::apps {

class LShapeExact {
 public:
  LShapeExact(double amplitude, const IsotropicElastic& m, ElasticModel model);
  [[nodiscard]] static double exponent();  ///< λ of mode I, ω = 3π/2
  [[nodiscard]] Vec<2> displacement(const Vec<2>& x) const;
  /// (σ_xx, σ_yy, σ_xy)
  [[nodiscard]] Vec<3> stress(const Vec<2>& x) const;
  [[nodiscard]] Vec<2> traction(const Vec<2>& x, const Vec<2>& n) const;
  /// u and a "gradient" whose symmetric part is the exact strain D⁻¹σ (what the energy norm uses).
  [[nodiscard]] ExactSolution<2> as_exact_solution() const;

 private:
  double a_, mu_, kappa_, lambda_, q_;
  VoigtMatrix compliance_;
};

}  // namespace xefg::apps
