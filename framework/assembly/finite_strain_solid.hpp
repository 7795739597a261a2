// The finite-strain solid in total Lagrangian form: residual ∫_Ω0 P : ∇_X δu dV and its exact
// tangent, for any approximation (FE cells or EFG background cells), with the deformation
// gradient F = I + ∇_X u on the reference configuration (the one of the last re-discretisation:
// an updated reference, so shape functions are evaluated once per discretisation, not per
// iteration). Plane strain (F_zz = 1), axisymmetric (F_θθ = 1 + u_r / R, measure 2πR) and 3D.
// Material: any FiniteStrainMaterial (framework/materials/finite_strain_material.hpp: J2,
// neo-Hookean, a plugin's), one virtual call per point; its dual-number evaluation gives ∂P/∂F
// exactly, so Newton converges quadratically. The point state is the material's history.
// Volumetric locking of isochoric plastic flow: `cell_mean` is the F-bar method with the
// cell's mean dilatation (de Souza Neto, Perić, Dutko & Owen 1996, IJSS 33:3277; Simo, Taylor
// & Pister 1985's mean dilatation): F̄ = (J̄/J)^{1/3} F, J̄ = ∫_cell J dV / ∫_cell dV, in the
// variational form δΠ = ∫ P(F̄) : δF̄ dV (the formulas are in finite_strain_solid.cpp); on an
// EFG background cell it is a pressure projection onto cell-wise constants. `none` uses F.
#pragma once

#include <memory>

#include "framework/assembly/integrand.hpp"
#include "framework/field/dof_map.hpp"
#include "framework/materials/elastic_model.hpp"
#include "framework/materials/finite_strain_material.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

enum class VolumetricTreatment { None, CellMean };
VolumetricTreatment parse_volumetric_treatment(const std::string& name);  ///< "none", "f_bar"

template <int dim>
class FiniteStrainSolid final : public Integrand<dim> {
 public:
  /// material: not null (InputError otherwise).
  FiniteStrainSolid(ElasticModel model, std::shared_ptr<const FiniteStrainMaterial> material,
                    VolumetricTreatment volumetric);
  [[nodiscard]] bool has_matrix() const override { return true; }
  [[nodiscard]] bool has_vector() const override { return true; }
  [[nodiscard]] bool uses_cell_context() const override { return true; }
  [[nodiscard]] int state_size() const override { return material_->history_size(); }
  void initial_state(std::span<double> points) const override { material_->initial_history(points); }
  void add_cell(const CellContext<dim>& context, MatrixRef ke, VectorRef fe) const override;
  [[nodiscard]] std::string name() const override { return "finite-strain-" + material_->name(); }
  [[nodiscard]] ElasticModel model() const { return model_; }
  [[nodiscard]] const FiniteStrainMaterial& material() const { return *material_; }

  /// F at point q of a cell (3×3; plane strain F_zz = 1, axisymmetric F_θθ = 1 + u_r / R).
  [[nodiscard]] Mat<3> deformation_gradient(const PointValues<dim>& pv, int q, std::span<const double> u) const;
  /// The Cauchy stress at every point of a cell from its unknowns and committed history (the
  /// F-bar cell mean applied as in the residual); out has n_points entries.
  void cauchy_stress(const CellContext<dim>& context, std::vector<Mat<3>>& out) const;
  /// The history of a cell's points carried to the current configuration, as the state of a
  /// new discretisation of the deformed body (whose reference is the current one), by the
  /// material's current_configuration_history at F̄; out gets n_points × state_size() values.
  void current_configuration_state(const CellContext<dim>& context, std::vector<double>& out) const;

 private:
  /// F̄ at every point of a cell (F with the cell-mean dilatation when the remedy is on).
  void modified_gradients(const CellContext<dim>& context, std::vector<Mat<3>>& out) const;
  ElasticModel model_;
  std::shared_ptr<const FiniteStrainMaterial> material_;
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
