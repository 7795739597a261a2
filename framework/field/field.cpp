#include "framework/field/field.hpp"

#include "framework/core/error.hpp"

namespace xefg {

template <int dim>
Field<dim>::Field(const Approximation<dim>& approximation, const DofMap& dofs, Vector coefficients)
    : approximation_(approximation), dofs_(dofs), coefficients_(std::move(coefficients)) {
  if (coefficients_.size() < dofs.n_field_dofs())
    throw Error("Field: " + std::to_string(coefficients_.size()) + " coefficients for " +
                std::to_string(dofs.n_field_dofs()) + " field dofs");
  coefficients_.conservativeResize(dofs.n_field_dofs());
}

template <int dim>
void Field<dim>::require_vector_field() const {
  if (n_components() != dim)
    throw Error("Field: the vector accessors need " + std::to_string(dim) + " components, this field has " +
                std::to_string(n_components()) + "; use evaluate_components()");
}

template <int dim>
void Field<dim>::evaluate_components(const ShapeSet<dim>& s, Vector& values, Matrix& gradients) const {
  const int n = n_components();
  if (values.size() != n) values.resize(n);
  if (gradients.rows() != n || gradients.cols() != dim) gradients.resize(n, dim);
  values.setZero();
  gradients.setZero();
  for (std::size_t a = 0; a < s.ids.size(); ++a) {
    const auto ua = coefficients_.segment(dofs_.dof(s.ids[a], 0), n);
    values += s.values[a] * ua;
    gradients += ua * s.grads[a].transpose();
  }
}

template <int dim>
Vector Field<dim>::components(const Vec<dim>& x, const PointHint<dim>& hint) const {
  ShapeSet<dim> s;
  approximation_.evaluate(x, hint, s);
  Vector values;
  Matrix gradients;
  evaluate_components(s, values, gradients);
  return values;
}

template <int dim>
void Field<dim>::evaluate(const ShapeSet<dim>& s, Vec<dim>& u, Mat<dim>& grad) const {
  require_vector_field();
  u.setZero();
  grad.setZero();
  for (std::size_t a = 0; a < s.ids.size(); ++a) {
    const Vec<dim> ua = coefficients_.template segment<dim>(dofs_.dof(s.ids[a], 0));
    u += s.values[a] * ua;
    grad += ua * s.grads[a].transpose();
  }
}

template <int dim>
void Field<dim>::evaluate_at(const Vec<dim>& x, const PointHint<dim>& hint, Vec<dim>& u, Mat<dim>& grad) const {
  thread_local ShapeSet<dim> s;
  approximation_.evaluate(x, hint, s);
  evaluate(s, u, grad);
}

template <int dim>
Vec<dim> Field<dim>::value(const Vec<dim>& x, const PointHint<dim>& hint) const {
  Vec<dim> u;
  Mat<dim> g;
  evaluate_at(x, hint, u, g);
  return u;
}

template <int dim>
Mat<dim> Field<dim>::gradient(const Vec<dim>& x, const PointHint<dim>& hint) const {
  Vec<dim> u;
  Mat<dim> g;
  evaluate_at(x, hint, u, g);
  return g;
}

template class Field<2>;
template class Field<3>;

}  // namespace xefg
