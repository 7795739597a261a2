// A Field is an approximation plus a dof map plus coefficients: it evaluates the vector
// field u(x) = Σ_I φ_I(x) u_I and its gradient anywhere, the same way for every method, so
// error norms, derived quantities and output never depend on which method produced it.
// Invariant: coefficients().size() == dofs.n_field_dofs() (multipliers are not part of u).
#pragma once

#include "framework/approx/approximation.hpp"
#include "framework/field/dof_map.hpp"

namespace xefg {

template <int dim>
class Field {
 public:
  Field(const Approximation<dim>& approximation, const DofMap& dofs, Vector coefficients);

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
  const Approximation<dim>& approximation_;
  const DofMap& dofs_;
  Vector coefficients_;
};

extern template class Field<2>;
extern template class Field<3>;

}  // namespace xefg
