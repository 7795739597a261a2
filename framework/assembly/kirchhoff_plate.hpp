// Kirchhoff (thin) plate bending, the deflection w the one unknown per basis function:
//   a(w, v) = ∫_Ω κ(v)ᵀ D_b κ(w) dΩ,  κ(w) = (w,xx, w,yy, 2 w,xy),
//   D_b = D [1 ν 0; ν 1 0; 0 0 (1 − ν)/2],  D = E t³ / (12 (1 − ν²))
// (Timoshenko & Woinowsky-Krieger 1959, §10, the strain energy of bending; Krysl & Belytschko
// 1995, eq. 5), and the load ∫_Ω q v dΩ. Free edges and corners are natural in this form.
// Moments M = (M_x, M_y, M_xy) = −D_b κ(w), Timoshenko's signs (M_x = −D (w,xx + ν w,yy)).
// Needs H²-conforming shape functions (PointValues::hessian): the MLS with a quadratic basis.
#pragma once

#include <functional>
#include <string>

#include "framework/assembly/integrand.hpp"

namespace xefg {

/// A homogeneous isotropic plate of thickness t.
struct PlateSection {
  double E = 0.0;
  double nu = 0.0;
  double thickness = 0.0;
  /// D = E t³ / (12 (1 − ν²)).
  [[nodiscard]] double bending_stiffness() const;
  /// D_b (maps κ = (w,xx, w,yy, 2 w,xy) to −M).
  [[nodiscard]] Eigen::Matrix3d bending_matrix() const;
};

/// κ(φ_i) at point q: (φ,xx, φ,yy, 2 φ,xy).
inline Eigen::Vector3d plate_curvature(const PointValues<2>& pv, int i, int q) {
  const Mat<2>& h = pv.hessian(i, q);
  return {h(0, 0), h(1, 1), 2.0 * h(0, 1)};
}

class KirchhoffPlate final : public Integrand<2> {
 public:
  explicit KirchhoffPlate(const PlateSection& section) : d_(section.bending_matrix()) {}
  [[nodiscard]] bool has_matrix() const override { return true; }
  [[nodiscard]] bool has_vector() const override { return false; }
  [[nodiscard]] bool needs_hessians() const override { return true; }
  void add_cell_matrix(const PointValues<2>& pv, MatrixRef ke) const override;
  [[nodiscard]] std::string name() const override { return "kirchhoff-plate"; }

 private:
  Eigen::Matrix3d d_;
};

/// How clamped edges get their slope (the registry's slope conditions): symmetric Nitsche terms
/// (no rows, so the saddle system keeps only the w rows) or Lagrange multipliers (slope rows
/// beside the w rows).
enum class SlopeCondition : int { Nitsche, Lagrange };
std::string to_string(SlopeCondition condition);

/// The normal slope ∂w/∂n = g on a clamped edge by Nitsche's method (symmetric; on boundary points
/// with normals and second derivatives, one integration cell per facet of length h):
///   − ∮ M̃_nn(w) ∂v/∂n − ∮ M̃_nn(v) ∂w/∂n + β D/h ∮ ∂w/∂n ∂v/∂n = − ∮ M̃_nn(v) g + β D/h ∮ g ∂v/∂n,
/// M̃_nn(φ) = D ((1 − ν) n·∇∇φ·n + ν Δφ), the bending moment across the edge that the energy's
/// integration by parts leaves (Timoshenko §22; Nitsche 1971, as for plates in Benzaken et al.
/// 2021). Consistent: the exact w satisfies it; stable for β above a constant of the basis.
class PlateSlopeNitsche final : public Integrand<2> {
 public:
  PlateSlopeNitsche(const PlateSection& section, double beta, std::function<double(const Vec<2>&)> slope)
      : d_(section.bending_stiffness()), nu_(section.nu), beta_(beta), slope_(std::move(slope)) {}
  [[nodiscard]] bool has_matrix() const override { return true; }
  [[nodiscard]] bool has_vector() const override { return true; }
  [[nodiscard]] bool needs_hessians() const override { return true; }
  void add_cell_matrix(const PointValues<2>& pv, MatrixRef ke) const override;
  void add_cell_vector(const PointValues<2>& pv, VectorRef fe) const override;
  [[nodiscard]] std::string name() const override { return "plate-slope-nitsche"; }

 private:
  [[nodiscard]] double moment_nn(const PointValues<2>& pv, int i, int q) const;
  double d_, nu_, beta_;
  std::function<double(const Vec<2>&)> slope_;
};

/// ∫_Ω q φ_i dΩ, q the transverse load per unit area (positive along w) [Pa].
class PlateLoad final : public Integrand<2> {
 public:
  explicit PlateLoad(std::function<double(const Vec<2>&)> q) : q_(std::move(q)) {}
  [[nodiscard]] bool has_matrix() const override { return false; }
  [[nodiscard]] bool has_vector() const override { return true; }
  void add_cell_vector(const PointValues<2>& pv, VectorRef fe) const override;
  [[nodiscard]] std::string name() const override { return "plate-load"; }

 private:
  std::function<double(const Vec<2>&)> q_;
};

}  // namespace xefg
