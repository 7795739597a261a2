#include "framework/assembly/loads.hpp"

namespace xefg {

template <int dim>
VectorSource<dim>::VectorSource(ElasticModel model, SurfaceFunction<dim> source, std::string name)
    : model_(model), source_(std::move(source)), name_(std::move(name)) {}

template <int dim>
VectorSource<dim> VectorSource<dim>::body_force(ElasticModel model, VectorFunction<dim> b) {
  return VectorSource(
      model, [b = std::move(b)](const Vec<dim>& x, const Vec<dim>&) { return b(x); }, "body-force");
}

template <int dim>
VectorSource<dim> VectorSource<dim>::traction(ElasticModel model, SurfaceFunction<dim> t) {
  return VectorSource(model, std::move(t), "traction");
}

template <int dim>
void VectorSource<dim>::add_cell_vector(const PointValues<dim>& pv, VectorRef fe) const {
  for (int q = 0; q < pv.n_points(); ++q) {
    const auto& p = pv.point(q);
    const Vec<dim> s = source_(p.x, p.normal) * (p.JxW * measure_factor(model_, p.x[0]));
    for (int a = 0; a < pv.n_shapes(); ++a) fe.template segment<dim>(a * dim) += pv.shape(a, q) * s;
  }
}

template class VectorSource<2>;
template class VectorSource<3>;

}  // namespace xefg
