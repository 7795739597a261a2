// Load terms of elasticity: body force ∫ v · b dΩ over a domain scheme and traction
// ∫ v · t dΓ over a boundary scheme (t may depend on x and the outward normal n, so an exact
// stress field can be prescribed as t = σ n). Axisymmetric measures include 2πr.
#pragma once

#include <functional>

#include "framework/assembly/integrand.hpp"
#include "framework/materials/elastic_model.hpp"

namespace xefg {

template <int dim>
using VectorFunction = std::function<Vec<dim>(const Vec<dim>& x)>;
template <int dim>
using SurfaceFunction = std::function<Vec<dim>(const Vec<dim>& x, const Vec<dim>& n)>;

/// ∫ Σ_k v_k s_k dμ for a vector source s evaluated at each point (body force or traction).
template <int dim>
class VectorSource final : public Integrand<dim> {
 public:
  VectorSource(ElasticModel model, SurfaceFunction<dim> source, std::string name);
  static VectorSource body_force(ElasticModel model, VectorFunction<dim> b);
  static VectorSource traction(ElasticModel model, SurfaceFunction<dim> t);
  [[nodiscard]] bool has_matrix() const override { return false; }
  [[nodiscard]] bool has_vector() const override { return true; }
  void add_cell_vector(const PointValues<dim>& pv, VectorRef fe) const override;
  [[nodiscard]] std::string name() const override { return name_; }

 private:
  ElasticModel model_;
  SurfaceFunction<dim> source_;
  std::string name_;
};

extern template class VectorSource<2>;
extern template class VectorSource<3>;

}  // namespace xefg
