// Linear isotropic elasticity in the four models xefg supports. Voigt order:
//   plane stress/strain (x, y):  (ε_xx, ε_yy, γ_xy)
//   axisymmetric (r, z):         (ε_rr, ε_zz, ε_θθ, γ_rz), ε_θθ = u_r / r, measure 2πr
//   3D:                          (ε_xx, ε_yy, ε_zz, γ_yz, γ_xz, γ_xy)
// Engineering shear strains (γ = 2ε). D follows e.g. Zienkiewicz & Taylor, Vol. 1, ch. 4–6.
#pragma once

#include <string>
#include <vector>

#include "framework/core/types.hpp"

namespace xefg {

enum class ElasticModel { PlaneStress, PlaneStrain, Axisymmetric, Solid3D };

ElasticModel parse_elastic_model(const std::string& name);
std::string to_string(ElasticModel model);
/// plane_stress, plane_strain, axisymmetric, 3d (the scene choices).
std::vector<std::string> elastic_model_names();
/// Spatial dimension a model lives in.
constexpr int model_dim(ElasticModel m) {
  return m == ElasticModel::Solid3D ? 3 : 2;
}
/// Number of Voigt strain components of a model (3, 4 or 6).
constexpr int n_strains(ElasticModel m) {
  return m == ElasticModel::Solid3D ? 6 : (m == ElasticModel::Axisymmetric ? 4 : 3);
}
inline constexpr int max_strains = 6;
using VoigtMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, max_strains, max_strains>;
using VoigtVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, max_strains, 1>;

struct IsotropicElastic {
  double youngs_modulus = 1.0;  ///< E [Pa]
  double poisson_ratio = 0.3;   ///< ν [-]
  /// Constitutive matrix D (σ = D ε) of the model.
  [[nodiscard]] VoigtMatrix stiffness(ElasticModel model) const;
  [[nodiscard]] double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

/// The stress tensor of a Voigt stress vector (σ = D ε in the order above): in plane models
/// [[σ_xx, σ_xy], [σ_xy, σ_yy]], axisymmetric [[σ_rr, σ_rz], [σ_rz, σ_zz]] (σ_θθ has no normal
/// in the plane), 3D the full tensor. So a traction is stress_tensor(model, σ) n.
template <int dim>
Mat<dim> stress_tensor(ElasticModel model, const VoigtVector& stress);

/// Integration-measure factor of the model at x: 2π r for axisymmetry, 1 otherwise.
double measure_factor(ElasticModel model, double r);

}  // namespace xefg
