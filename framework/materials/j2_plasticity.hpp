// J2 (von Mises) plasticity with isotropic hardening: the radial return of a trial deviatoric
// stress (Simo & Hughes 1998, Box 3.1; Wilkins 1964's scaling for rate-form codes). With
// σ_eq = √(3/2 s:s) and the yield stress σ_y(ε_p) (linear σ_y0 + H ε_p, or a piecewise-linear
// table): when σ_eq^trial > σ_y(ε_p), Δε_p solves σ_eq^trial − 3G Δε_p = σ_y(ε_p + Δε_p) and
//   s = s^trial · (1 − 3G Δε_p / σ_eq^trial),
// which puts the returned stress on the hardened yield surface. One piece of code for SPH
// solids (doubles) and the finite-strain solids (framework/materials/finite_strain_j2.hpp,
// dual numbers: the derivative of Δε_p follows from the implicit function theorem, so the
// consistent tangent is exact). The deviator is a full 3×3 tensor (plane strain: s_zz in it).
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "framework/core/dual.hpp"
#include "framework/core/types.hpp"

namespace xefg {

struct J2Material {
  double shear_modulus = 0.0;  ///< G, Pa
  double yield_stress = 0.0;   ///< σ_y0, Pa (0: elastic)
  double hardening = 0.0;      ///< H = dσ_y/dε_p, Pa (linear hardening; beyond the table's end)
  /// Optional tabulated hardening: (ε_p, σ_y) pairs with increasing ε_p, the first at ε_p = 0
  /// (σ_y0 is then table[0][1]); piecewise linear, extrapolated with `hardening` past the end.
  std::vector<std::array<double, 2>> table;

  /// σ_y(ε_p).
  [[nodiscard]] double yield(double plastic_strain) const;
  /// dσ_y/dε_p at ε_p (the right-hand slope at a breakpoint).
  [[nodiscard]] double slope(double plastic_strain) const;
  [[nodiscard]] bool is_plastic() const { return table.empty() ? yield_stress > 0.0 : table.front()[1] > 0.0; }
};

/// √(3/2 s:s) of a deviator.
template <class Scalar>
Scalar von_mises(const Eigen::Matrix<Scalar, 3, 3>& s) {
  using std::sqrt;
  Scalar sum = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) sum += s(i, j) * s(i, j);
  return sqrt(1.5 * sum);
}

/// The plastic strain increment Δε_p of a trial equivalent stress (0 when elastic); for a
/// dual trial its derivative dΔε_p = dσ_eq / (3G + H(ε_p + Δε_p)).
template <class Scalar>
Scalar j2_plastic_increment(const J2Material& m, double plastic_strain, const Scalar& trial) {
  const double q = value_of(trial);
  if (!m.is_plastic() || q <= m.yield(plastic_strain)) return Scalar(0.0);
  const double G3 = 3.0 * m.shear_modulus;
  double dg = (q - m.yield(plastic_strain)) / (G3 + m.slope(plastic_strain));
  for (int it = 0; it < 50 && !m.table.empty(); ++it) {  // piecewise linear: Newton, exact per piece
    const double r = q - G3 * dg - m.yield(plastic_strain + dg);
    const double step = r / (G3 + m.slope(plastic_strain + dg));
    dg += step;
    if (std::abs(step) <= 1e-15 * (1.0 + dg)) break;
  }
  const double tangent = G3 + m.slope(plastic_strain + dg);
  return (trial - q) / tangent + dg;  // value dg, derivative dσ_eq / tangent
}

/// Returns the plastic strain increment (0 when elastic) and scales s onto the yield surface.
template <class Scalar>
Scalar j2_radial_return(const J2Material& m, double plastic_strain, Eigen::Matrix<Scalar, 3, 3>& s) {
  const Scalar trial = von_mises(s);
  const Scalar increment = j2_plastic_increment(m, plastic_strain, trial);
  if (value_of(increment) > 0.0) s *= Scalar(1.0) - 3.0 * m.shear_modulus * increment / trial;
  return increment;
}

}  // namespace xefg
