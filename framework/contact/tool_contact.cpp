#include "framework/contact/tool_contact.hpp"

#include "framework/core/error.hpp"

namespace xefg {

template <int dim>
ToolContact<dim>::ToolContact(ElasticModel model, std::shared_ptr<const RigidTool<dim>> tool, double penalty)
    : model_(model), tool_(std::move(tool)), penalty_(penalty) {
  if (!(penalty > 0.0)) throw InputError("contact with '" + tool_->name() + "': the penalty must be positive");
}

template <int dim>
void ToolContact<dim>::add_cell(const CellContext<dim>& ctx, MatrixRef ke, VectorRef fe) const {
  const PointValues<dim>& pv = ctx.pv;
  const int n = pv.n_shapes();
  for (int q = 0; q < pv.n_points(); ++q) {
    Vec<dim> x = pv.x(q);
    for (int a = 0; a < n; ++a)
      for (int k = 0; k < dim; ++k) x[k] += pv.shape(a, q) * ctx.u[static_cast<std::size_t>(a * dim + k)];
    Vec<dim> normal;
    const double d = tool_->distance(x, ctx.time, normal);
    if (d >= 0.0) continue;
    const double w = penalty_ * pv.JxW(q) * measure_factor(model_, pv.x(q)[0]);
    for (int a = 0; a < n; ++a) {
      const double fa = pv.shape(a, q);
      if (fe.size() > 0) fe.template segment<dim>(a * dim) += (w * d * fa) * normal;
      if (ke.size() == 0) continue;
      for (int b = 0; b < n; ++b)
        ke.template block<dim, dim>(a * dim, b * dim) += (w * fa * pv.shape(b, q)) * (normal * normal.transpose());
    }
  }
}

template class ToolContact<2>;
template class ToolContact<3>;

}  // namespace xefg
