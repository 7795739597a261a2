// Contact of a body with a rigid tool (framework/contact/rigid_tool.hpp) by a penalty on the
// penetration at contact points (Wriggers 2006, §5.2): on the points of a boundary rule (the
// vertex rule: contact at the nodes, collocated for meshfree bases through their shape values)
// with the current position x = X + u_h(X) and the tool's signed distance d(x, t),
//   Π = ½ ε Σ_p w_p ⟨−d_p⟩²,  r_a = −ε w_p ⟨−d_p⟩ φ_a(X_p) n_p,
//   K_ab = ε w_p φ_a φ_b (n_p n_pᵀ + d_p ∂n/∂x)   (∂n/∂x: the tool's curvature, zero on flats),
// with w_p the point's weight (axisymmetric: × 2πR) and ε the penalty [force / length³].
// Coulomb friction (2D, μ > 0) by a tangential penalty ε_T with a return map (Wriggers 2006,
// §5.2.2; Simo & Laursen 1992): each point keeps its stick point y_s in the tool's frame
// (y = x − tool translation); the trial force −ε_T w g_T τ of the slip g_T = (y − y_s)·τ sticks
// while |F_T| ≤ μ F_N, else slides at F_T = −μ F_N sign(g_T) with y_s moved to keep the elastic
// slip; a free point records its position, from which a new contact slips. The sliding
// tangent is not symmetric. The friction part of the tangent omits the rotation of the
// tangent direction on curved tools (exact on flat tools and straight segments).
#pragma once

#include <memory>

#include "framework/assembly/integrand.hpp"
#include "framework/contact/rigid_tool.hpp"
#include "framework/materials/elastic_model.hpp"

namespace xefg {

template <int dim>
class ToolContact final : public Integrand<dim> {
 public:
  /// friction μ ≥ 0 (2D only when > 0); tangential_penalty ε_T (0: the normal penalty).
  ToolContact(ElasticModel model, std::shared_ptr<const RigidTool<dim>> tool, double penalty, double friction = 0.0,
              double tangential_penalty = 0.0);
  [[nodiscard]] bool has_matrix() const override { return true; }
  [[nodiscard]] bool has_vector() const override { return true; }
  [[nodiscard]] bool uses_cell_context() const override { return true; }
  /// Per point: the stick point y_s (dim values) and a flag: 1 in contact, 2 free (y_s is then
  /// the last position), 0 not evaluated yet (the reference position serves).
  [[nodiscard]] int state_size() const override { return friction_ > 0.0 ? dim + 1 : 0; }
  [[nodiscard]] bool symmetric_tangent() const override { return !(friction_ > 0.0); }
  void add_cell(const CellContext<dim>& context, MatrixRef ke, VectorRef fe) const override;
  [[nodiscard]] std::string name() const override { return "contact(" + tool_->name() + ")"; }
  [[nodiscard]] const RigidTool<dim>& tool() const { return *tool_; }

 private:
  ElasticModel model_;
  std::shared_ptr<const RigidTool<dim>> tool_;
  double penalty_;
  double friction_;
  double tangential_penalty_;
};

extern template class ToolContact<2>;
extern template class ToolContact<3>;

}  // namespace xefg
