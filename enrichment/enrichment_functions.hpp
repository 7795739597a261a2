// A family of enrichment functions F_k(x), k < count(): what the partition of unity multiplies
// (Melenk & Babuška 1996). Implementations: the crack's Heaviside and tip branch functions
// (enrichment/crack/crack_functions.hpp) and the material interface's ridge
// (enrichment/interface/material_interface.hpp); the registered kinds that place them on nodes
// are enrichment_kind.hpp's. Stateless and const: one instance is evaluated by all threads.
#pragma once

#include <string>

#include "framework/approx/approximation.hpp"

namespace xefg {

template <int dim>
class EnrichmentFunctions {
 public:
  /// The largest count() a family may have (the decorator's per-point scratch is fixed-size).
  static constexpr int max_count = 4;
  virtual ~EnrichmentFunctions() = default;
  [[nodiscard]] virtual int count() const = 0;
  /// F_k(x) and ∇F_k(x) for k < count(). At a point where a gradient is singular (a crack tip)
  /// it reports zero; quadrature never samples such a point.
  /// The hint is the point's cell in the base's mesh (functions built from the base's shape
  /// functions, like the ridge, evaluate them there).
  virtual void evaluate(const Vec<dim>& x, const PointHint<dim>& hint, double* values, Vec<dim>* grads) const = 0;
  [[nodiscard]] virtual std::string name() const = 0;
};

}  // namespace xefg
