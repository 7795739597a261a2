#include "framework/assembly/boundary_terms.hpp"

#include <cmath>

#include "framework/materials/kinematics.hpp"

namespace xefg {

template <int dim>
double facet_size(const PointValues<dim>& pv) {
  double measure = 0.0;
  for (int q = 0; q < pv.n_points(); ++q) measure += pv.JxW(q);
  return dim == 2 ? measure : std::sqrt(measure);
}

template <int dim>
PenaltyTerm<dim>::PenaltyTerm(ElasticModel model, double beta_times_h, ComponentMask<dim> mask, VectorFunction<dim> g)
    : model_(model), beta_h_(beta_times_h), mask_(mask.as_vector()), g_(std::move(g)) {}

template <int dim>
void PenaltyTerm<dim>::add_cell_matrix(const PointValues<dim>& pv, MatrixRef ke) const {
  const double beta = beta_h_ / facet_size(pv);
  for (int q = 0; q < pv.n_points(); ++q) {
    const double w = beta * pv.JxW(q) * measure_factor(model_, pv.x(q)[0]);
    for (int a = 0; a < pv.n_shapes(); ++a)
      for (int b = 0; b < pv.n_shapes(); ++b)
        ke.template block<dim, dim>(a * dim, b * dim).diagonal() += (w * pv.shape(a, q) * pv.shape(b, q)) * mask_;
  }
}

template <int dim>
void PenaltyTerm<dim>::add_cell_vector(const PointValues<dim>& pv, VectorRef fe) const {
  const double beta = beta_h_ / facet_size(pv);
  for (int q = 0; q < pv.n_points(); ++q) {
    const double w = beta * pv.JxW(q) * measure_factor(model_, pv.x(q)[0]);
    const Vec<dim> pg = mask_.cwiseProduct(g_(pv.x(q)));
    for (int a = 0; a < pv.n_shapes(); ++a) fe.template segment<dim>(a * dim) += (w * pv.shape(a, q)) * pg;
  }
}

template <int dim>
NitscheTerm<dim>::NitscheTerm(ElasticModel model, const IsotropicElastic& material, double factor,
                              ComponentMask<dim> mask, VectorFunction<dim> g)
    : model_(model),
      D_(material.stiffness(model)),
      beta_h_(factor * material.youngs_modulus),
      mask_(mask.as_vector()),
      g_(std::move(g)) {}

template <int dim>
void NitscheTerm<dim>::add_cell_matrix(const PointValues<dim>& pv, MatrixRef ke) const {
  const double beta = beta_h_ / facet_size(pv);
  with_kinematics<dim>(model_, [&](auto kin) {
    using K = decltype(kin);
    constexpr int ns = K::ns;
    const Eigen::Matrix<double, ns, ns> D = D_.template topLeftCorner<ns, ns>();
    const Mat<dim> P = mask_.asDiagonal();
    thread_local std::vector<Mat<dim>> traction_ops;  // P T(n) D B_b
    traction_ops.resize(static_cast<std::size_t>(pv.n_shapes()));
    for (int q = 0; q < pv.n_points(); ++q) {
      const auto& p = pv.point(q);
      const double w = p.JxW * measure_factor(model_, p.x[0]);
      const auto T = K::traction_map(p.normal);
      for (int b = 0; b < pv.n_shapes(); ++b)
        traction_ops[static_cast<std::size_t>(b)] = P * T * D * K::strain_operator(pv.shape(b, q), pv.grad(b, q), p.x);
      for (int a = 0; a < pv.n_shapes(); ++a)
        for (int b = 0; b < pv.n_shapes(); ++b) {
          const double na = pv.shape(a, q), nb = pv.shape(b, q);
          ke.template block<dim, dim>(a * dim, b * dim) +=
              w * (-na * traction_ops[static_cast<std::size_t>(b)] -
                   nb * traction_ops[static_cast<std::size_t>(a)].transpose() + (beta * na * nb) * P);
        }
    }
  });
}

template <int dim>
void NitscheTerm<dim>::add_cell_vector(const PointValues<dim>& pv, VectorRef fe) const {
  const double beta = beta_h_ / facet_size(pv);
  with_kinematics<dim>(model_, [&](auto kin) {
    using K = decltype(kin);
    constexpr int ns = K::ns;
    const Eigen::Matrix<double, ns, ns> D = D_.template topLeftCorner<ns, ns>();
    const Mat<dim> P = mask_.asDiagonal();
    for (int q = 0; q < pv.n_points(); ++q) {
      const auto& p = pv.point(q);
      const double w = p.JxW * measure_factor(model_, p.x[0]);
      const Vec<dim> pg = P * g_(p.x);
      const auto T = K::traction_map(p.normal);
      for (int a = 0; a < pv.n_shapes(); ++a) {
        const Mat<dim> Ta = P * T * D * K::strain_operator(pv.shape(a, q), pv.grad(a, q), p.x);
        fe.template segment<dim>(a * dim) += w * (-Ta.transpose() * pg + (beta * pv.shape(a, q)) * pg);
      }
    }
  });
}

template double facet_size<2>(const PointValues<2>&);
template double facet_size<3>(const PointValues<3>&);
template class PenaltyTerm<2>;
template class PenaltyTerm<3>;
template class NitscheTerm<2>;
template class NitscheTerm<3>;

}  // namespace xefg
