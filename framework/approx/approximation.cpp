#include "framework/approx/approximation.hpp"

namespace xefg {

template <int dim>
void Approximation<dim>::support(const Vec<dim>& x, const PointHint<dim>& hint, std::vector<Index>& ids) const {
  thread_local ShapeSet<dim> scratch;
  evaluate(x, hint, scratch);
  ids.assign(scratch.ids.begin(), scratch.ids.end());
}

template class Approximation<2>;
template class Approximation<3>;

}  // namespace xefg
