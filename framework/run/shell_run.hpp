// A linear Kirchhoff–Love shell solve (framework/assembly/kirchhoff_love_shell.hpp) on a C¹
// approximation of the parameter domain: three displacement components per basis function,
// surface loads per unit area and point loads, and essential conditions on the parameter
// domain's edges by Lagrange multipliers (framework/assembly/edge_multipliers.hpp): fixed
// displacement components (a rigid diaphragm: the two in its plane), and symmetry planes (the
// component normal to the plane and the rotation about the edge, u,n · a₃ = 0). Free edges are
// natural. Reports the displacement at points, the supports' reactions against the load, the
// strain energy and the timings.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/assembly/edge_multipliers.hpp"
#include "framework/assembly/kirchhoff_love_shell.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"
#include "framework/solvers/linear_solver.hpp"

namespace xefg {

struct ShellPointLoad {
  Vec<2> at = Vec<2>::Zero();     ///< parameter point
  Vec<3> force = Vec<3>::Zero();  ///< [N]
};

struct ShellSpec {
  ShellSection section;
  std::function<Vec<3>(const SurfacePoint&)> surface_load;  ///< per unit area [Pa]; empty: none
  std::vector<ShellPointLoad> point_loads;
  std::vector<EdgeConstraint> constraints;  ///< groups index `group_names`
  std::vector<PointConstraint> point_constraints;
  std::vector<std::string> group_names;
  int boundary_degree = 6;
  /// The scene's [solver] (read_solver(...).make): an LU (umfpack, klu) factorises the bordered
  /// system, others go through the SPD augmented K and CG on the multipliers
  /// (framework/assembly/multiplier_system.hpp: solve_with_multipliers).
  SolverMaker solver = named_solver("cholmod");
};

class ShellRun {
 public:
  ShellRun(const Mesh<2>& mesh, const ParametricSurface& surface, const Approximation<2>& approximation,
           const QuadratureScheme<2>& scheme, ShellSpec spec);
  /// u at the parameter point ξ.
  [[nodiscard]] Vec<3> displacement(const Vec<2>& xi) const;
  [[nodiscard]] const Vector& coefficients() const { return u_; }
  [[nodiscard]] double strain_energy() const { return strain_energy_; }
  [[nodiscard]] const Vec<3>& load_resultant() const { return load_resultant_; }
  [[nodiscard]] nlohmann::json summary() const;

 private:
  const Approximation<2>& approximation_;
  ShellSpec spec_;
  Vector u_;
  Index n_multipliers_ = 0;
  double strain_energy_ = 0.0;
  Vec<3> load_resultant_ = Vec<3>::Zero();
  std::vector<Vec<3>> reactions_;  ///< per group
  double assembly_s_ = 0.0, solve_s_ = 0.0;
  std::string solver_name_;
  int constraint_iterations_ = 0;  ///< CG iterations on the multipliers (solve_constrained)
};

}  // namespace xefg
