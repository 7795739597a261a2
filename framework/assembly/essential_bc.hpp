// Essential (Dirichlet) boundary conditions u_k = g_k(x) on the components k of a mask, on a
// named boundary group of a mesh, and the interface of the methods that impose them on a
// linear system. Methods are registry entries (framework/plugin/registries.hpp): the built-in
// ones (bc_methods.hpp) are
//   direct    nodal values fixed by symmetric elimination (interpolating bases only)
//   transformation  (meshfree) unknowns become nodal values, then direct (LinearSystem::transform)
//   penalty   β ∫ v·P(u − g) with β = factor · E / h (boundary_terms.hpp)
//   nitsche   symmetric Nitsche (boundary_terms.hpp)
//   lagrange  multipliers λ on the boundary facets' own Lagrange basis
// and a plugin adds its own. Every boundary integral runs on the domain scheme's boundary rule
// (QuadratureScheme::boundary_rule), so weak terms are consistent with the domain rule.
// Symmetry planes are the special case g = 0 on the normal component.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/assembly/assembler.hpp"
#include "framework/assembly/boundary_terms.hpp"
#include "framework/materials/material_map.hpp"
#include "framework/mesh/mesh.hpp"

namespace xefg {

template <int dim>
struct DirichletCondition {
  std::string boundary;  ///< boundary group of the mesh
  ComponentMask<dim> mask = ComponentMask<dim>::all();
  VectorFunction<dim> value = [](const Vec<dim>&) { return Vec<dim>::Zero(); };
};

template <int dim>
class EssentialBcMethod;
struct BcOptions;

/// Builds a BC method for each dimension from the [bc] options (registry factory).
struct BcMethodFactory {
  std::function<std::unique_ptr<EssentialBcMethod<2>>(const BcOptions&)> make_2d;
  std::function<std::unique_ptr<EssentialBcMethod<3>>(const BcOptions&)> make_3d;
};

struct BcOptions {
  std::string method = "direct";  ///< a registered method's name
  double penalty_factor = 1e7;    ///< β h / E for penalty
  double nitsche_factor = 100.0;  ///< β h / E for Nitsche
  int quadrature_degree = 4;      ///< boundary rule degree for the weak methods (Gauss rules)
  /// The method's factory from the BC-method registry (read_bc), so a plugin's method runs;
  /// empty: the built-in method of that name.
  BcMethodFactory factory;
};

/// What the reactions need from the imposition, filled by the method that imposed: for direct
/// and transformation, the matrix columns and loads of the constrained dofs before elimination
/// (reaction = K_cᵀ x − f_c, owned by the first condition that constrains the dof); for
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

/// What a BC method sees of the problem. `boundary_mesh` supplies the boundary groups (the FE
/// mesh, or an EFG background mesh); `domain` is the domain rule, whose boundary_rule() every
/// boundary integral uses.
template <int dim>
struct BcContext {
  ElasticModel model;
  const MaterialMap& material;
  const Mesh<dim>& boundary_mesh;
  const QuadratureScheme<dim>& domain;
  const Assembler<dim>& assembler;
  int quadrature_degree = 4;
  /// The domain's rule on a boundary group.
  [[nodiscard]] std::unique_ptr<QuadratureScheme<dim>> boundary_rule(const std::string& group) const {
    return domain.boundary_rule(boundary_mesh, group, quadrature_degree);
  }
};

/// A way of imposing essential conditions. Stateless between calls: what the reactions need is
/// stored in the LinearSystem by impose().
template <int dim>
class EssentialBcMethod {
 public:
  virtual ~EssentialBcMethod() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  /// The boundary rules whose terms enter K (so that the sparsity pattern includes them).
  [[nodiscard]] virtual std::vector<std::unique_ptr<QuadratureScheme<dim>>> pattern_schemes(
      const std::vector<DirichletCondition<dim>>& /*conditions*/, const BcContext<dim>& /*context*/) const {
    return {};
  }
  /// Imposes the conditions on `system` (K, f assembled over the field dofs).
  virtual void impose(const std::vector<DirichletCondition<dim>>& conditions, const BcContext<dim>& context,
                      LinearSystem& system) const = 0;
  /// The support reaction of each condition: the force its boundary exerts on the body, so that
  /// Σ reactions + applied loads = 0 to solver precision. `solution` is the solved vector of
  /// `system` (transformed unknowns and multipliers included), `u` the field coefficients.
  [[nodiscard]] virtual std::vector<Vec<dim>> reactions(const std::vector<DirichletCondition<dim>>& conditions,
                                                        const BcContext<dim>& context, const LinearSystem& system,
                                                        const Vector& solution, const Vector& u) const = 0;
};

/// The method the options name: their factory, else the built-in of that name (InputError for
/// an unknown name, listing the built-in ones).
template <int dim>
std::unique_ptr<EssentialBcMethod<dim>> make_bc_method(const BcOptions& options);

/// A built-in BC method: name, description (for `xefg list`) and factory.
struct BuiltinBcMethod {
  std::string name;
  std::string description;
  BcMethodFactory factory;
};
const std::vector<BuiltinBcMethod>& builtin_bc_methods();

extern template std::unique_ptr<EssentialBcMethod<2>> make_bc_method<2>(const BcOptions&);
extern template std::unique_ptr<EssentialBcMethod<3>> make_bc_method<3>(const BcOptions&);

}  // namespace xefg
