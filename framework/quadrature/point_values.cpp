#include "framework/quadrature/point_values.hpp"

namespace xefg {

template <int dim>
PointValues<dim>::PointValues(Index n_basis) : local_of_(static_cast<std::size_t>(n_basis), -1) {}

template <int dim>
void PointValues<dim>::evaluate(const Approximation<dim>& approximation) {
  const std::size_t nq = points_.size();
  if (per_point_.size() < nq) per_point_.resize(nq);
  ids_.clear();
  for (std::size_t q = 0; q < nq; ++q) {
    approximation.evaluate(points_[q].x, points_[q].hint, per_point_[q]);
    for (const Index id : per_point_[q].ids) {
      auto& local = local_of_[static_cast<std::size_t>(id)];
      if (local < 0) {
        local = static_cast<Index>(ids_.size());
        ids_.push_back(id);
      }
    }
  }
  const std::size_t ns = ids_.size();
  values_.assign(ns * nq, 0.0);
  grads_.assign(ns * nq, Vec<dim>::Zero());
  for (std::size_t q = 0; q < nq; ++q) {
    const ShapeSet<dim>& s = per_point_[q];
    for (std::size_t k = 0; k < s.ids.size(); ++k) {
      const auto i = static_cast<std::size_t>(local_of_[static_cast<std::size_t>(s.ids[k])]);
      values_[q * ns + i] = s.values[k];
      grads_[q * ns + i] = s.grads[k];
    }
  }
  for (const Index id : ids_) local_of_[static_cast<std::size_t>(id)] = -1;
}

template <int dim>
void PointValues<dim>::assign_single_point(const std::vector<Index>& ids, const std::vector<double>& values,
                                           const std::vector<Vec<dim>>& grads) {
  points_.resize(1);
  ids_.assign(ids.begin(), ids.end());
  values_.assign(values.begin(), values.end());
  grads_.assign(grads.begin(), grads.end());
}

template class PointValues<2>;
template class PointValues<3>;

}  // namespace xefg
