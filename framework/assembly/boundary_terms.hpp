// Weak essential-BC terms on a boundary scheme, for u_k = g_k on the components k selected by
// a mask P = diag(mask):
//   penalty:  β ∫ v·P u dΓ = β ∫ v·P g dΓ,  β = factor · E / h  (consistent only as β → ∞)
//   Nitsche (symmetric; Nitsche 1971, Griebel & Schweitzer 2003 for meshfree):
//     − ∫ v·P σ(u)n − ∫ (σ(v)n)·P u + β ∫ v·P u  =  − ∫ (σ(v)n)·P g + β ∫ v·P g,
//     β = factor · E / h; coercive for factor above an element-dependent constant (≈ 10 for
//     bilinear elements; the default 100 leaves a margin). h = facet size.
#pragma once

#include <array>
#include <functional>

#include "framework/assembly/integrand.hpp"
#include "framework/assembly/loads.hpp"
#include "framework/materials/elastic_model.hpp"

namespace xefg {

template <int dim>
struct ComponentMask {
  std::array<bool, dim> on{};
  [[nodiscard]] Vec<dim> as_vector() const {
    Vec<dim> m;
    for (int k = 0; k < dim; ++k) m[k] = on[static_cast<std::size_t>(k)] ? 1.0 : 0.0;
    return m;
  }
  static ComponentMask all() {
    ComponentMask m;
    m.on.fill(true);
    return m;
  }
};

template <int dim>
class PenaltyTerm final : public Integrand<dim> {
 public:
  PenaltyTerm(ElasticModel model, double beta_times_h, ComponentMask<dim> mask, VectorFunction<dim> g);
  [[nodiscard]] bool has_matrix() const override { return true; }
  [[nodiscard]] bool has_vector() const override { return true; }
  void add_cell_matrix(const PointValues<dim>& pv, MatrixRef ke) const override;
  void add_cell_vector(const PointValues<dim>& pv, VectorRef fe) const override;
  [[nodiscard]] std::string name() const override { return "penalty"; }

 private:
  ElasticModel model_;
  double beta_h_;
  Vec<dim> mask_;
  VectorFunction<dim> g_;
};

template <int dim>
class NitscheTerm final : public Integrand<dim> {
 public:
  NitscheTerm(ElasticModel model, const IsotropicElastic& material, double factor, ComponentMask<dim> mask,
              VectorFunction<dim> g);
  [[nodiscard]] bool has_matrix() const override { return true; }
  [[nodiscard]] bool has_vector() const override { return true; }
  void add_cell_matrix(const PointValues<dim>& pv, MatrixRef ke) const override;
  void add_cell_vector(const PointValues<dim>& pv, VectorRef fe) const override;
  [[nodiscard]] std::string name() const override { return "nitsche"; }

 private:
  ElasticModel model_;
  VoigtMatrix D_;
  double beta_h_;
  Vec<dim> mask_;
  VectorFunction<dim> g_;
};

/// Size h of the facet an integration cell of a boundary scheme covers: (Σ JxW)^(1/(dim−1)).
template <int dim>
double facet_size(const PointValues<dim>& pv);

extern template class PenaltyTerm<2>;
extern template class PenaltyTerm<3>;
extern template class NitscheTerm<2>;
extern template class NitscheTerm<3>;

}  // namespace xefg
