// Timoshenko cantilever with a parabolic end shear (Timoshenko & Goodier 1970, §21; the
// signs of ../shared/references/elasticity.md): beam x ∈ [0, L], y ∈ [−D/2, D/2], unit
// thickness, exact displacements imposed at x = 0, traction σ n at x = L. Plane strain uses
// E → E/(1 − ν²), ν → ν/(1 − ν) in the displacement formulas; stresses are the same.
#pragma once

#include "framework/field/error_norms.hpp"
#include "framework/materials/elastic_model.hpp"

namespace xefg::apps {

struct CantileverGeometry {
  double length = 48.0;  ///< L [m]
  double depth = 12.0;   ///< D [m]
  double load = 1000.0;  ///< P [N] (resultant of the end shear)
};

class CantileverExact {
 public:
  CantileverExact(const CantileverGeometry& g, const IsotropicElastic& m, ElasticModel model);
  [[nodiscard]] Vec<2> displacement(const Vec<2>& x) const;
  [[nodiscard]] Mat<2> gradient(const Vec<2>& x) const;
  /// (σ_xx, σ_yy, σ_xy)
  [[nodiscard]] Vec<3> stress(const Vec<2>& x) const;
  [[nodiscard]] Vec<2> traction(const Vec<2>& x, const Vec<2>& n) const;
  [[nodiscard]] double tip_deflection() const { return displacement(Vec<2>(g_.length, 0.0))[1]; }
  [[nodiscard]] ExactSolution<2> as_exact_solution() const;

 private:
  CantileverGeometry g_;
  double E_, nu_, I_;
};

}  // namespace xefg::apps
