// A homogeneous deformation path of one material point: the axial stretch F_xx goes from 1 to
// a final value in equal steps, the lateral stretches F_yy, F_zz either stay 1 (uniaxial
// strain) or follow from P_yy = P_zz = 0 by Newton on the material's own dual tangent (uniaxial
// stress); the history is committed after each step. At each converged step the dual tangent
// ∂P/∂F (all nine components) is compared with central differences of the stress at the same
// committed history: the check of any registered FiniteStrainMaterial, a plugin's included.
#pragma once

#include <string>
#include <vector>

#include "framework/materials/finite_strain_material.hpp"

namespace xefg::apps {

enum class MaterialPointLoading { UniaxialStrain, UniaxialStress };

struct MaterialPointOptions {
  MaterialPointLoading loading = MaterialPointLoading::UniaxialStrain;
  double final_stretch = 0.5;  ///< F_xx at the end
  int steps = 10;
  double fd_step = 1e-6;     ///< the central-difference step on each component of F
  double tolerance = 1e-12;  ///< |P_yy|, |P_zz| ≤ tolerance · max|P| (uniaxial stress)
  int max_iterations = 50;   ///< Newton iterations per step (uniaxial stress)
};

struct MaterialPointState {
  double stretch = 1.0;                         ///< F_xx
  Vec<3> principal_stretches = Vec<3>::Ones();  ///< F_xx, F_yy, F_zz
  Mat<3> cauchy = Mat<3>::Zero();
  std::vector<double> history;  ///< the committed history after the step
  /// max_kl |∂P/∂F (dual) − central differences| / max_kl |∂P/∂F (dual)|
  double tangent_deviation = 0.0;
  int iterations = 0;  ///< Newton iterations of the lateral stretches (0 for uniaxial strain)
};

struct MaterialPointPath {
  std::vector<MaterialPointState> states;  ///< one per converged step
  std::string failure;                     ///< empty when every step converged
};

MaterialPointPath run_material_point(const FiniteStrainMaterial& material, const MaterialPointOptions& options);

/// ∂P_ij/∂F_kl (row 3i + j, column 3k + l) by dual numbers at F from history `in`.
Eigen::Matrix<double, 9, 9> dual_tangent(const FiniteStrainMaterial& material, const Mat<3>& F, const double* in);
/// The same by central differences of P with step h.
Eigen::Matrix<double, 9, 9> finite_difference_tangent(const FiniteStrainMaterial& material, const Mat<3>& F,
                                                      const double* in, double h);

}  // namespace xefg::apps
