// A Field is an approximation plus a dof map plus coefficients: it evaluates the field
// u(x) = Σ_I φ_I(x) u_I, with any number of components (a scalar, a displacement, a recovered
// stress in Voigt order, a density) and its gradient anywhere, the same way for every method,
// so error norms, derived quantities and output never depend on which method produced it.
// Invariants: coefficients().size() == dofs.n_field_dofs() (multipliers are not part of u);
// the fixed-size vector accessors need n_components() == dim.
#pragma once

#include "framework/approx/approximation.hpp"
#include "framework/field/dof_map.hpp"

namespace xefg {

template <int dim>
class Field {
 public:
  Field(const Approximation<dim>& approximation, const DofMap& dofs, Vector coefficients);

  [[nodiscard]] int n_components() const { return dofs_.n_components(); }

  /// Any component count: values (n_components) and gradients (n_components × dim, G_ij =
  /// ∂u_i/∂x_j) from already evaluated shape data; the outputs are resized only when their
  /// size differs (no allocation per point in a loop).
  void evaluate_components(const ShapeSet<dim>& shapes, Vector& values, Matrix& gradients) const;
  /// The components at a point (allocates the result: for probes and tests, not hot loops).
  [[nodiscard]] Vector components(const Vec<dim>& x, const PointHint<dim>& hint = {}) const;

  /// Vector fields (n_components() == dim, else Error).
  [[nodiscard]] Vec<dim> value(const Vec<dim>& x, const PointHint<dim>& hint = {}) const;
  /// G_ij = ∂u_i / ∂x_j
  [[nodiscard]] Mat<dim> gradient(const Vec<dim>& x, const PointHint<dim>& hint = {}) const;
  /// Value and gradient from already evaluated shape data at a point.
  void evaluate(const ShapeSet<dim>& shapes, Vec<dim>& u, Mat<dim>& grad) const;
  /// Value and gradient at a point.
  void evaluate_at(const Vec<dim>& x, const PointHint<dim>& hint, Vec<dim>& u, Mat<dim>& grad) const;

  [[nodiscard]] const Approximation<dim>& approximation() const { return approximation_; }
  [[nodiscard]] const DofMap& dofs() const { return dofs_; }
  [[nodiscard]] const Vector& coefficients() const { return coefficients_; }

 private:
  void require_vector_field() const;
  const Approximation<dim>& approximation_;
  const DofMap& dofs_;
  Vector coefficients_;
};

extern template class Field<2>;
extern template class Field<3>;

}  // namespace xefg
