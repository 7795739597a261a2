// Small-strain kinematics per elastic model, as fixed-size operators for inner loops:
//   B_a   (n_strains × dim): ε = Σ_a B_a u_a, from φ_a, ∇φ_a and the radius (axisymmetry);
//   T(n)  (dim × n_strains): traction t = T(n) σ on a surface with unit normal n.
// Voigt orders as in framework/materials/elastic_model.hpp.
#pragma once

#include "framework/materials/elastic_model.hpp"

namespace xefg {

template <ElasticModel model>
struct Kinematics {
  static constexpr ElasticModel elastic_model = model;
  static constexpr int dim = model_dim(model);
  static constexpr int ns = n_strains(model);
  using B = Eigen::Matrix<double, ns, dim>;
  using TractionMap = Eigen::Matrix<double, dim, ns>;

  static B strain_operator(double phi, const Vec<dim>& g, const Vec<dim>& x) {
    B b = B::Zero();
    if constexpr (model == ElasticModel::Solid3D) {
      b(0, 0) = g[0], b(1, 1) = g[1], b(2, 2) = g[2];
      b(3, 1) = g[2], b(3, 2) = g[1];
      b(4, 0) = g[2], b(4, 2) = g[0];
      b(5, 0) = g[1], b(5, 1) = g[0];
    } else {
      b(0, 0) = g[0], b(1, 1) = g[1];
      if constexpr (model == ElasticModel::Axisymmetric) {
        b(2, 0) = phi / x[0];
        b(3, 0) = g[1], b(3, 1) = g[0];
      } else {
        b(2, 0) = g[1], b(2, 1) = g[0];
      }
    }
    (void)phi;
    (void)x;
    return b;
  }

  static TractionMap traction_map(const Vec<dim>& n) {
    TractionMap t = TractionMap::Zero();
    if constexpr (model == ElasticModel::Solid3D) {
      t(0, 0) = n[0], t(0, 4) = n[2], t(0, 5) = n[1];
      t(1, 1) = n[1], t(1, 3) = n[2], t(1, 5) = n[0];
      t(2, 2) = n[2], t(2, 3) = n[1], t(2, 4) = n[0];
    } else if constexpr (model == ElasticModel::Axisymmetric) {
      t(0, 0) = n[0], t(0, 3) = n[1];
      t(1, 1) = n[1], t(1, 3) = n[0];
    } else {
      t(0, 0) = n[0], t(0, 2) = n[1];
      t(1, 1) = n[1], t(1, 2) = n[0];
    }
    return t;
  }
};

/// Calls f(Kinematics<model>{}) for the runtime model (dim must match the model).
template <int dim, class F>
decltype(auto) with_kinematics(ElasticModel model, F&& f) {
  if constexpr (dim == 3) {
    return f(Kinematics<ElasticModel::Solid3D>{});
  } else {
    switch (model) {
      case ElasticModel::PlaneStress:
        return f(Kinematics<ElasticModel::PlaneStress>{});
      case ElasticModel::PlaneStrain:
        return f(Kinematics<ElasticModel::PlaneStrain>{});
      default:
        return f(Kinematics<ElasticModel::Axisymmetric>{});
    }
  }
}

}  // namespace xefg
