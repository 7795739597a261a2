#include "framework/materials/elastic_model.hpp"

#include "framework/core/enum_names.hpp"

#include <numbers>

#include "framework/core/error.hpp"

namespace xefg {

namespace {
constexpr std::array<EnumName<ElasticModel>, 4> model_table{{{ElasticModel::PlaneStress, "plane_stress"},
                                                             {ElasticModel::PlaneStrain, "plane_strain"},
                                                             {ElasticModel::Axisymmetric, "axisymmetric"},
                                                             {ElasticModel::Solid3D, "3d"}}};
}  // namespace

ElasticModel parse_elastic_model(const std::string& name) {
  return parse_enum(model_table, name, "elastic model");
}

std::string to_string(ElasticModel model) {
  return enum_name(model_table, model);
}

std::vector<std::string> elastic_model_names() {
  return enum_names(model_table);
}

VoigtMatrix IsotropicElastic::stiffness(ElasticModel model) const {
  const double E = youngs_modulus, nu = poisson_ratio;
  const int n = n_strains(model);
  VoigtMatrix D = VoigtMatrix::Zero(n, n);
  if (model == ElasticModel::PlaneStress) {
    const double c = E / (1.0 - nu * nu);
    D << c, c * nu, 0, c * nu, c, 0, 0, 0, c * (1.0 - nu) / 2.0;
    return D;
  }
  const double lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  const double mu = shear_modulus();
  const int n_normal = model == ElasticModel::PlaneStrain ? 2 : 3;  // axisymmetric and 3D: three normal strains
  for (int i = 0; i < n_normal; ++i) {
    for (int j = 0; j < n_normal; ++j) D(i, j) = lambda;
    D(i, i) += 2.0 * mu;
  }
  if (model == ElasticModel::PlaneStrain) {
    // (ε_xx, ε_yy, γ_xy): normals occupy 0, 1; shear at 2.
    D(2, 2) = mu;
  } else if (model == ElasticModel::Axisymmetric) {
    // (ε_rr, ε_zz, ε_θθ, γ_rz): normals 0..2, shear at 3.
    D(3, 3) = mu;
  } else {
    for (int i = 3; i < 6; ++i) D(i, i) = mu;
  }
  return D;
}

template <int dim>
Mat<dim> stress_tensor(ElasticModel model, const VoigtVector& s) {
  Mat<dim> m;
  if constexpr (dim == 2) {
    const double shear = model == ElasticModel::Axisymmetric ? s[3] : s[2];
    m << s[0], shear, shear, s[1];
  } else {
    m << s[0], s[5], s[4], s[5], s[1], s[3], s[4], s[3], s[2];
  }
  return m;
}

template Mat<2> stress_tensor<2>(ElasticModel, const VoigtVector&);
template Mat<3> stress_tensor<3>(ElasticModel, const VoigtVector&);

double measure_factor(ElasticModel model, double r) {
  return model == ElasticModel::Axisymmetric ? 2.0 * std::numbers::pi * r : 1.0;
}

}  // namespace xefg
