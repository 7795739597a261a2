// A Kirchhoff plate solve on a C¹ approximation (framework/assembly/kirchhoff_plate.hpp):
// bending stiffness and transverse loads (pressure, patch and point loads) on the method's domain
// rule; clamped (w and ∂w/∂n given) and simply supported (w given) edges. w by Lagrange
// multipliers on the edge facets' linear basis ψ, G_kI = ∫_Γ ψ_k φ_I: Nitsche's term for w would
// need the effective shear V_n = Q_n + ∂M_ns/∂s, third derivatives of the MLS. The slope ∂w/∂n by
// Nitsche (PlateSlopeNitsche: second derivatives only, and no rows: slope rows beside the w rows
// outnumber the trace of the MLS space near the edge on coarse or small-support node sets: the
// bordered LU is singular there; the Schur solve of multiplier_system.hpp takes them, at 170 …
// 380 CG iterations against 15 … 30 for the w rows alone), or optionally by multipliers
// ∫_Γ ψ_k ∂φ_I/∂n. Free edges
// are natural. Multipliers are per
// (edge, facet node, kind): the normal slope may jump where edges meet; a node two supported
// edges share carries their w rows only (its slopes follow from them). Invariant: the w
// multipliers carry the edges' shear: Σ_k λ_k ∫ψ_k (K's null space holds the constant w) is the
// load the supports take, equal to the applied load (reported).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/assembly/kirchhoff_plate.hpp"
#include "framework/mesh/mesh.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"
#include "framework/solvers/linear_solver.hpp"

namespace xefg {

using PlateFunction = std::function<double(const Vec<2>&)>;

/// An edge with essential conditions: simply supported (w = deflection) or clamped (also
/// ∂w/∂n = slope); empty functions mean 0.
struct PlateEdge {
  std::string boundary;
  bool clamped = false;
  PlateFunction deflection;
  PlateFunction slope;
};

struct PlatePointLoad {
  Vec<2> at = Vec<2>::Zero();
  double force = 0.0;  ///< along w [N]
};

struct PlateSpec {
  PlateSection section;
  PlateFunction pressure;  ///< q per unit area along w [Pa]; empty: none
  std::vector<PlateEdge> edges;
  std::vector<PlatePointLoad> point_loads;
  int boundary_degree = 6;  ///< Gauss degree of the multiplier integrals on the edge facets
  SlopeCondition slope = SlopeCondition::Nitsche;
  double nitsche_factor = 100.0;  ///< β of PlateSlopeNitsche
  /// The scene's [solver] (read_solver(...).make): an LU (umfpack, klu) factorises the bordered
  /// system, others go through the SPD augmented K and CG on the multipliers
  /// (framework/assembly/multiplier_system.hpp: solve_with_multipliers).
  SolverMaker solver = named_solver("cholmod");
};

/// The exact w and its Hessian, for the error norms.
struct PlateExact {
  PlateFunction w;
  std::function<Mat<2>(const Vec<2>&)> hessian;
};

struct PlateErrors {
  double l2 = 0.0, l2_relative = 0.0;          ///< ‖w − w_h‖ and over ‖w‖
  double energy = 0.0, energy_relative = 0.0;  ///< (∫ κ(e)ᵀ D_b κ(e))^½ and over that of w
};

class PlateRun {
 public:
  /// Assembles and solves; throws InputError for an unknown edge or an approximation without
  /// second derivatives, NumericalError when the solve fails.
  PlateRun(const Mesh<2>& mesh, const Approximation<2>& approximation, const QuadratureScheme<2>& scheme,
           PlateSpec spec);
  [[nodiscard]] double deflection(const Vec<2>& x) const;
  /// (M_x, M_y, M_xy) = −D_b κ(w_h) at x.
  [[nodiscard]] Eigen::Vector3d moments(const Vec<2>& x) const;
  [[nodiscard]] PlateErrors errors(const PlateExact& exact) const;
  [[nodiscard]] const Vector& coefficients() const { return w_; }
  [[nodiscard]] double strain_energy() const { return strain_energy_; }
  /// The applied load's resultant (∫ q + Σ P), and the force an edge takes (Σ λ_k ∫ψ_k, along w).
  [[nodiscard]] double load_resultant() const { return load_resultant_; }
  [[nodiscard]] double reaction(const std::string& boundary) const;
  [[nodiscard]] Index n_dofs() const { return static_cast<Index>(w_.size()); }
  [[nodiscard]] Index n_multipliers() const { return n_multipliers_; }
  /// dofs, multipliers, energy, reactions, load, timings.
  [[nodiscard]] nlohmann::json summary() const;

 private:
  const Mesh<2>& mesh_;
  const Approximation<2>& approximation_;
  const QuadratureScheme<2>& scheme_;
  PlateSpec spec_;
  Vector w_;
  Index n_multipliers_ = 0;
  double strain_energy_ = 0.0, load_resultant_ = 0.0;
  std::vector<double> reactions_;  ///< per edge
  double assembly_s_ = 0.0, solve_s_ = 0.0;
  std::string solver_name_;
  int constraint_iterations_ = 0;  ///< CG iterations on the multipliers (solve_constrained)
};

}  // namespace xefg
