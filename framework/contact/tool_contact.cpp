#include "framework/contact/tool_contact.hpp"

#include "framework/core/error.hpp"

namespace xefg {

template <int dim>
ToolContact<dim>::ToolContact(ElasticModel model, std::shared_ptr<const RigidTool<dim>> tool, double penalty,
                              double friction, double tangential_penalty)
    : model_(model),
      tool_(std::move(tool)),
      penalty_(penalty),
      friction_(friction),
      tangential_penalty_(tangential_penalty > 0.0 ? tangential_penalty : penalty) {
  if (!(penalty > 0.0)) throw InputError("contact with '" + tool_->name() + "': the penalty must be positive");
  if (!(friction >= 0.0))
    throw InputError("contact with '" + tool_->name() + "': the friction coefficient must be >= 0");
  if (dim != 2 && friction > 0.0)
    throw InputError("contact with '" + tool_->name() + "': friction is implemented in 2D only");
}

template <int dim>
void ToolContact<dim>::add_cell(const CellContext<dim>& ctx, MatrixRef ke, VectorRef fe) const {
  const PointValues<dim>& pv = ctx.pv;
  const int n = pv.n_shapes();
  const bool friction = friction_ > 0.0;
  for (int q = 0; q < pv.n_points(); ++q) {
    Vec<dim> x = pv.x(q);
    for (int a = 0; a < n; ++a)
      for (int k = 0; k < dim; ++k) x[k] += pv.shape(a, q) * ctx.u[static_cast<std::size_t>(a * dim + k)];
    Vec<dim> normal;
    Mat<dim> dnormal;
    const double d = tool_->distance(x, ctx.time, normal, &dnormal);
    const double w = pv.JxW(q) * measure_factor(model_, pv.x(q)[0]);
    double* state = friction ? ctx.trial.data() + static_cast<std::size_t>(q * (dim + 1)) : nullptr;
    const double* history = friction ? ctx.history.data() + static_cast<std::size_t>(q * (dim + 1)) : nullptr;
    const Vec<dim> y = x - tool_->translation(ctx.time);  // in the tool's frame
    if (d >= 0.0) {  // free: remember where the point is, so a contact in the next step slips from there
      if (state) {
        for (int k = 0; k < dim; ++k) state[k] = y[k];
        state[dim] = 2.0;
      }
      continue;
    }
    // Force on the body F = F_N n + F_T τ; the residual is −F φ_a; its derivative below.
    const double normal_force = -penalty_ * w * d;  // F_N > 0
    Vec<dim> force = normal_force * normal;
    // ∂F/∂x = −ε w (n nᵀ + d ∂n/∂x): the second term is the tool's curvature (fillets).
    Mat<dim> dforce = -(penalty_ * w) * (normal * normal.transpose() + d * dnormal);
    if (friction) {
      Vec<dim> tangent = Vec<dim>::Zero();  // friction is 2D only (checked by the constructor)
      if constexpr (dim == 2) tangent = Vec<dim>(-normal[1], normal[0]);
      Vec<dim> stick;
      // The stick point: kept while in contact (flag 1), the last free position (flag 2), or, in
      // the first step of a discretisation (flag 0), the reference position X (where the point
      // was when it started) in the tool frame of load time 0: exact for tools translated along
      // their normal (platens), whose tangential position does not change.
      for (int k = 0; k < dim; ++k)
        stick[k] = history[dim] > 0.0 ? history[k] : pv.x(q)[k] - tool_->translation(0.0)[k];
      const double slip = (y - stick).dot(tangent);
      const double trial = -tangential_penalty_ * w * slip, limit = friction_ * normal_force;
      if (std::abs(trial) <= limit) {  // stick
        force += trial * tangent;
        dforce -= (tangential_penalty_ * w) * (tangent * tangent.transpose());
      } else {  // slide: F_T = −μ F_N sign(g_T); the stick point keeps the elastic slip
        const double sign = slip > 0.0 ? 1.0 : -1.0;
        force -= limit * sign * tangent;
        dforce += (friction_ * penalty_ * w * sign) * (tangent * normal.transpose());
        stick = y - (limit * sign / (tangential_penalty_ * w)) * tangent;
      }
      for (int k = 0; k < dim; ++k) state[k] = stick[k];
      state[dim] = 1.0;
    }
    for (int a = 0; a < n; ++a) {
      const double fa = pv.shape(a, q);
      if (fe.size() > 0) fe.template segment<dim>(a * dim) -= fa * force;
      if (ke.size() == 0) continue;
      for (int b = 0; b < n; ++b) ke.template block<dim, dim>(a * dim, b * dim) -= (fa * pv.shape(b, q)) * dforce;
    }
  }
}

template class ToolContact<2>;
template class ToolContact<3>;

}  // namespace xefg
