// Contact of a body with a rigid tool (framework/contact/rigid_tool.hpp) by a penalty on the
// penetration at contact points (Wriggers 2006, §5.2): on the points of a boundary rule (the
// vertex rule: contact at the nodes, collocated for meshfree bases through their shape values)
// with the current position x = X + u_h(X) and the tool's signed distance d(x, t),
//   Π = ½ ε Σ_p w_p ⟨−d_p⟩²,  r_a = −ε w_p ⟨−d_p⟩ φ_a(X_p) n_p,  K_ab = ε w_p φ_a φ_b n_p n_pᵀ,
// with w_p the point's weight (axisymmetric: × 2πR) and ε the penalty [force / length³].
// Frictionless (a Coulomb law with stick needs the slip history; not built yet). The tangent
// omits the normal's rotation (exact on flat tools and segments' interiors).
#pragma once

#include <memory>

#include "framework/assembly/integrand.hpp"
#include "framework/contact/rigid_tool.hpp"
#include "framework/materials/elastic_model.hpp"

namespace xefg {

template <int dim>
class ToolContact final : public Integrand<dim> {
 public:
  ToolContact(ElasticModel model, std::shared_ptr<const RigidTool<dim>> tool, double penalty);
  [[nodiscard]] bool has_matrix() const override { return true; }
  [[nodiscard]] bool has_vector() const override { return true; }
  [[nodiscard]] bool uses_cell_context() const override { return true; }
  void add_cell(const CellContext<dim>& context, MatrixRef ke, VectorRef fe) const override;
  [[nodiscard]] std::string name() const override { return "contact(" + tool_->name() + ")"; }
  [[nodiscard]] const RigidTool<dim>& tool() const { return *tool_; }

 private:
  ElasticModel model_;
  std::shared_ptr<const RigidTool<dim>> tool_;
  double penalty_;
};

extern template class ToolContact<2>;
extern template class ToolContact<3>;

}  // namespace xefg
