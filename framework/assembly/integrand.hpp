// One weak-form term at cell granularity (MFEM's integrator): from the shape data of one
// integration cell it adds a cell matrix and/or a cell vector. Local dof ordering is
// i · n_components + k, with i the cell-local basis index of PointValues and k the component.
// Integrands are stateless and const: one instance is shared by the assembly threads.
#pragma once

#include <string>

#include "framework/core/types.hpp"
#include "framework/quadrature/point_values.hpp"

namespace xefg {

using MatrixRef = Eigen::Ref<Matrix>;
using VectorRef = Eigen::Ref<Vector>;

template <int dim>
class Integrand {
 public:
  virtual ~Integrand() = default;
  [[nodiscard]] virtual bool has_matrix() const = 0;
  [[nodiscard]] virtual bool has_vector() const = 0;
  /// Adds this term's cell matrix to ke (pre-sized, zeroed by the caller).
  virtual void add_cell_matrix(const PointValues<dim>& /*pv*/, MatrixRef /*ke*/) const {}
  /// Adds this term's cell vector to fe (pre-sized, zeroed by the caller).
  virtual void add_cell_vector(const PointValues<dim>& /*pv*/, VectorRef /*fe*/) const {}
  [[nodiscard]] virtual std::string name() const = 0;
};

}  // namespace xefg
