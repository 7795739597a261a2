// Essential (Dirichlet) boundary conditions u_k = g_k(x) on the components k of a mask, on a
// named boundary group of a mesh, and the four ways of imposing them on a linear system:
//   direct    nodal values fixed by symmetric elimination (interpolating bases only); the
//             constrained rows stay as K_dd = s, f_d = s g (s = mean |diag|), keeping SPD
//   penalty   β ∫ v·P(u − g) with β = factor · E / h (boundary_terms.hpp)
//   nitsche   symmetric Nitsche (boundary_terms.hpp)
//   lagrange  multipliers λ on the boundary facets' own Lagrange basis (the trace space of
//             the facet mesh): [K Gᵀ; G 0] [u; λ] = [f; q], G_kb = ∫ ψ_k φ_b, q_k = ∫ ψ_k g
//   transformation  (meshfree) the constrained nodes' unknowns become nodal values, then
//             direct; LinearSystem::transform maps the solved unknowns back (u = T v)
// Symmetry planes are the special case g = 0 on the normal component.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "framework/assembly/assembler.hpp"
#include "framework/assembly/boundary_terms.hpp"
#include "framework/materials/material_map.hpp"
#include "framework/mesh/mesh.hpp"

namespace xefg {

enum class BcMethod { Direct, Penalty, Nitsche, Lagrange, Transformation };
BcMethod parse_bc_method(const std::string& name);
std::string to_string(BcMethod method);

template <int dim>
struct DirichletCondition {
  std::string boundary;  ///< boundary group of the mesh
  ComponentMask<dim> mask = ComponentMask<dim>::all();
  VectorFunction<dim> value = [](const Vec<dim>&) { return Vec<dim>::Zero(); };
};

struct BcOptions {
  BcMethod method = BcMethod::Direct;
  double penalty_factor = 1e7;    ///< β h / E for penalty
  double nitsche_factor = 100.0;  ///< β h / E for Nitsche
  int quadrature_degree = 4;      ///< boundary rule degree for the weak methods
};

/// What the reactions need from the imposition (essential_bc_reactions): for direct and
/// transformation, the matrix columns and loads of the constrained dofs before elimination
/// (reaction = K_c ᵀ x − f_c there, owned by the first condition that constrains the dof); for
/// Lagrange, ∫_Γc ψ_m of each multiplier m per condition c and component k (reaction
/// = −Σ_m ∫ψ_m λ_m). Weak methods need nothing stored: their terms are re-integrated.
struct ReactionData {
  SparseMatrix constrained_columns;  ///< n × n_constrained
  Vector constrained_loads;
  std::vector<int> owner;                                                 ///< condition of each constrained dof
  std::vector<int> component;                                             ///< its component
  std::vector<std::vector<std::pair<Index, double>>> multiplier_weights;  ///< [c · dim + k]
};

/// The assembled linear system, possibly augmented by multipliers.
struct LinearSystem {
  SparseMatrix K;
  Vector f;
  bool positive_definite = true;  ///< false once multipliers are appended
  SparseMatrix transform;         ///< non-empty: field unknowns u = transform · v (solved v)
  Index n_field_dofs = 0;
  ReactionData reactions;
};

/// Imposes the conditions on `system` (K, f assembled over the field dofs by `assembler`).
/// `boundary_mesh` supplies the boundary groups (the FE mesh, or an EFG background mesh).
template <int dim>
void impose_essential_bcs(const std::vector<DirichletCondition<dim>>& conditions, const BcOptions& options,
                          ElasticModel model, const MaterialMap& material, const Mesh<dim>& boundary_mesh,
                          const Assembler<dim>& assembler, LinearSystem& system);

/// The support reaction of each condition: the force its boundary exerts on the body, so that
/// Σ reactions + applied loads = 0 to solver precision for every method. `solution` is the
/// solved vector of `system` (transformed unknowns and multipliers included), `u` the field
/// coefficients. The variational reaction: for direct/transformation the residual of the
/// unconstrained equations at the constrained dofs; for penalty and Nitsche −Σ_I (K_c u − f_c)_I
/// of the condition's own term (by the partition of unity, its boundary integral); for Lagrange
/// −∫_Γ λ. A dof on two conditions (a corner) counts for the first.
template <int dim>
std::vector<Vec<dim>> essential_bc_reactions(const std::vector<DirichletCondition<dim>>& conditions,
                                             const BcOptions& options, ElasticModel model, const MaterialMap& material,
                                             const Mesh<dim>& boundary_mesh, const Assembler<dim>& assembler,
                                             const LinearSystem& system, const Vector& solution, const Vector& u);

/// The boundary schemes the weak methods will integrate over (so the pattern includes them).
template <int dim>
std::vector<FacetGauss<dim>> essential_bc_schemes(const std::vector<DirichletCondition<dim>>& conditions,
                                                  const BcOptions& options, const Mesh<dim>& boundary_mesh);

}  // namespace xefg
