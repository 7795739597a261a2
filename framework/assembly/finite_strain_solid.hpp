// The finite-strain solid in total Lagrangian form: residual ∫_Ω0 P : ∇_X δu dV and its exact
// tangent, for any approximation (FE cells or EFG background cells), with the deformation
// gradient F = I + ∇_X u on the reference configuration (the one of the last re-discretisation:
// an updated reference, so shape functions are evaluated once per discretisation, not per
// iteration). Plane strain (F_zz = 1), axisymmetric (F_θθ = 1 + u_r / R, measure 2πR) and 3D.
// Material: finite-strain J2 (framework/materials/finite_strain_j2.hpp); its dual-number
// update gives ∂P/∂F exactly, so Newton converges quadratically.
// Volumetric locking of isochoric plastic flow: `cell_mean` is the F-bar method with the
// cell's mean dilatation (de Souza Neto, Perić, Dutko & Owen 1996, IJSS 33:3277; Simo, Taylor
// & Pister 1985's mean dilatation): F̄ = (J̄/J)^{1/3} F, J̄ = ∫_cell J dV / ∫_cell dV, in the
// variational form δΠ = ∫ P(F̄) : δF̄ dV (the formulas are in finite_strain_solid.cpp); on an
// EFG background cell it is a pressure projection onto cell-wise constants. `none` uses F.
#pragma once

#include "framework/assembly/integrand.hpp"
#include "framework/field/dof_map.hpp"
#include "framework/materials/elastic_model.hpp"
#include "framework/materials/finite_strain_j2.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

enum class VolumetricTreatment { None, CellMean };
VolumetricTreatment parse_volumetric_treatment(const std::string& name);  ///< "none", "f_bar"

template <int dim>
class FiniteStrainSolid final : public Integrand<dim> {
 public:
  FiniteStrainSolid(ElasticModel model, const FiniteStrainJ2& material, VolumetricTreatment volumetric);
  [[nodiscard]] bool has_matrix() const override { return true; }
  [[nodiscard]] bool has_vector() const override { return true; }
  [[nodiscard]] bool uses_cell_context() const override { return true; }
  [[nodiscard]] int state_size() const override { return finite_strain_j2_state_size; }
  void initial_state(std::span<double> points) const override { finite_strain_j2_initial_state(points); }
  void add_cell(const CellContext<dim>& context, MatrixRef ke, VectorRef fe) const override;
  [[nodiscard]] std::string name() const override { return "finite-strain-j2"; }
  [[nodiscard]] ElasticModel model() const { return model_; }
  [[nodiscard]] const FiniteStrainJ2& material() const { return material_; }

  /// F at point q of a cell (3×3; plane strain F_zz = 1, axisymmetric F_θθ = 1 + u_r / R).
  [[nodiscard]] Mat<3> deformation_gradient(const PointValues<dim>& pv, int q, std::span<const double> u) const;
  /// The Cauchy stress at every point of a cell from its unknowns and committed history (the
  /// F-bar cell mean applied as in the residual); out has n_points entries.
  void cauchy_stress(const CellContext<dim>& context, std::vector<Mat<3>>& out) const;
  /// The history of a cell's points carried to the current configuration, as the state of a
  /// new discretisation of the deformed body (whose reference is the current one): C_p⁻¹ is
  /// replaced by b_e = F̄ C_p⁻¹ F̄ᵀ, ε_p is kept; out gets n_points × state_size() values.
  void current_configuration_state(const CellContext<dim>& context, std::vector<double>& out) const;

 private:
  /// F̄ at every point of a cell (F with the cell-mean dilatation when the remedy is on).
  void modified_gradients(const CellContext<dim>& context, std::vector<Mat<3>>& out) const;
  ElasticModel model_;
  FiniteStrainJ2 material_;
  VolumetricTreatment volumetric_;
};

/// The deformed volume ∫_Ω0 J dV (axisymmetric: of the full 360° body) of a solution.
template <int dim>
double deformed_volume(const FiniteStrainSolid<dim>& solid, const QuadratureScheme<dim>& scheme,
                       const Approximation<dim>& approximation, const DofMap& dofs, const Vector& u);

extern template class FiniteStrainSolid<2>;
extern template class FiniteStrainSolid<3>;
extern template double deformed_volume<2>(const FiniteStrainSolid<2>&, const QuadratureScheme<2>&,
                                          const Approximation<2>&, const DofMap&, const Vector&);
extern template double deformed_volume<3>(const FiniteStrainSolid<3>&, const QuadratureScheme<3>&,
                                          const Approximation<3>&, const DofMap&, const Vector&);

}  // namespace xefg
