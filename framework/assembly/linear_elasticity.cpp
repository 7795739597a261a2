#include "framework/assembly/linear_elasticity.hpp"

#include "framework/assembly/kinematics.hpp"
#include "framework/core/error.hpp"

#include <cmath>

namespace xefg {

template <int dim>
LinearElasticity<dim>::LinearElasticity(ElasticModel model, const IsotropicElastic& material)
    : model_(model), D_(material.stiffness(model)) {
  if (model_dim(model) != dim)
    throw InputError("elastic model " + to_string(model) + " needs a " + std::to_string(model_dim(model)) + "D scene");
}

template <int dim>
void LinearElasticity<dim>::add_cell_matrix(const PointValues<dim>& pv, MatrixRef ke) const {
  with_kinematics<dim>(model_, [&](auto kin) {
    using K = decltype(kin);
    using B = typename K::B;
    constexpr int ns = K::ns;
    const Eigen::Matrix<double, ns, ns> D = D_.template topLeftCorner<ns, ns>();
    const int n = pv.n_shapes();
    if (n > 9) {
      // Many shapes per cell (meshfree supports): one dense GEMM per point, ke += Bᵀ (w D B),
      // with B the full n_strains × (n · dim) operator — vectorised by Eigen.
      // D = Uᵀ U (Cholesky), so Bᵀ D B w = Cᵀ C with C = √w U B: a symmetric rank-ns update.
      const Eigen::Matrix<double, ns, ns> U = D.llt().matrixU();
      thread_local Matrix b_full, c_full;
      Matrix& bf = b_full;
      Matrix& cf = c_full;
      bf.resize(ns, n * dim);
      cf.resize(ns, n * dim);
      for (int q = 0; q < pv.n_points(); ++q) {
        const double w = pv.JxW(q) * measure_factor(model_, pv.x(q)[0]);
        for (int a = 0; a < n; ++a)
          bf.template block<ns, dim>(0, a * dim) = K::strain_operator(pv.shape(a, q), pv.grad(a, q), pv.x(q));
        cf.noalias() = (std::sqrt(w) * U) * bf;
        ke.template selfadjointView<Eigen::Upper>().rankUpdate(cf.transpose());
      }
      ke.template triangularView<Eigen::StrictlyLower>() = ke.transpose();
      return;
    }
    thread_local std::vector<B> b_ops;
    thread_local std::vector<Eigen::Matrix<double, ns, dim>> db_ops;
    b_ops.resize(static_cast<std::size_t>(n));
    db_ops.resize(static_cast<std::size_t>(n));
    for (int q = 0; q < pv.n_points(); ++q) {
      const double w = pv.JxW(q) * measure_factor(model_, pv.x(q)[0]);
      for (int a = 0; a < n; ++a) {
        b_ops[static_cast<std::size_t>(a)] = K::strain_operator(pv.shape(a, q), pv.grad(a, q), pv.x(q));
        db_ops[static_cast<std::size_t>(a)] = w * (D * b_ops[static_cast<std::size_t>(a)]);
      }
      // Symmetric: fill the upper block triangle, mirror afterwards.
      for (int b = 0; b < n; ++b)
        for (int a = 0; a <= b; ++a)
          ke.template block<dim, dim>(a * dim, b * dim).noalias() +=
              b_ops[static_cast<std::size_t>(a)].transpose() * db_ops[static_cast<std::size_t>(b)];
    }
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < b; ++a)
        ke.template block<dim, dim>(b * dim, a * dim) = ke.template block<dim, dim>(a * dim, b * dim).transpose();
  });
}

template class LinearElasticity<2>;
template class LinearElasticity<3>;

}  // namespace xefg
