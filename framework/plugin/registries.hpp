// The typed registries, one per interface, that scenes select components from by name and
// that `xefg list` / `xefg describe` print. Built-in modules fill them through explicit
// register_* functions (no static-initialiser self-registration); plugins receive the same
// object through their xefg_plugin_register entry point. Invariant: names are unique per kind.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>

#include <nlohmann/json.hpp>

#include "framework/approx/approximation.hpp"
#include "framework/assembly/essential_bc.hpp"
#include "framework/field/error_norms.hpp"
#include "framework/io/parameters.hpp"
#include "framework/materials/equation_of_state.hpp"
#include "framework/materials/j2_plasticity.hpp"
#include "framework/materials/strength_model.hpp"
#include "framework/mesh/cell_partitioner.hpp"
#include "framework/mesh/cell_type.hpp"
#include "framework/mesh/mesh.hpp"
#include "framework/plugin/registry.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"
#include "framework/solvers/linear_solver.hpp"
#include "framework/time/explicit_integrator.hpp"

namespace xefg {

/// Where a run writes and how loudly it reports.
struct RunContext {
  std::filesystem::path out_dir;     ///< created by the caller; results go here
  std::filesystem::path scene_file;  ///< for relative paths inside scenes
  bool show_progress = false;        ///< a terminal is attached
  /// Continue the run in out_dir from its last checkpoint (apps that checkpoint: `sph`); the
  /// folder is kept, not cleared.
  bool restart = false;
};

/// An experiment app: runs a validated scene and returns its summary (summary.json).
using AppRunner = std::function<nlohmann::json(const Parameters& scene, const RunContext& context)>;

template <int dim>
using ApproximationMaker = std::function<std::unique_ptr<Approximation<dim>>(const Mesh<dim>& mesh)>;

/// A discretisation method as an app needs it: the cell type of the structured mesh that
/// carries the nodes and integrates (FE mesh, or EFG's node/background mesh, LS-DYNA's
/// choice), Gauss points per direction on its cells, and how to build the approximation on
/// that mesh. FEM methods come from register_framework, EFG from meshfree's register_meshfree.
struct MethodInfo {
  std::string name;
  CellType cell_type = CellType::Q4;
  int gauss_points = 2;
  /// The complete polynomial degree the approximation reproduces (T3/Q4/H8 and EFG linear: 1;
  /// T6/Q9 and EFG quadratic: 2): sets, e.g., the degree of a recovered stress.
  int order = 1;
  ApproximationMaker<2> make_2d;
  ApproximationMaker<3> make_3d;
  /// The method's own domain integration on its mesh (Gauss on the cells, SCNI, a background
  /// grid; a crack's cut-cell rules replace it through ElasticRunSpec::decorate): set for each dimension the method has
  /// (with make_2d/make_3d).
  std::function<std::unique_ptr<QuadratureScheme<2>>(const Mesh<2>& mesh)> make_scheme_2d;
  std::function<std::unique_ptr<QuadratureScheme<3>>(const Mesh<3>& mesh)> make_scheme_3d;
  nlohmann::json options = nlohmann::json::object();  ///< echoed into summary.json
  /// Meshfree: the mesh only supplies nodes and background cells, so any cell type serves
  /// (apps on unstructured domains use triangles); essential BCs must be weak.
  bool mesh_free = false;
};

/// A meshfree method's domain integration rule on its node mesh, as [method] integration =
/// <name> selects it (registries.domain_integrations: the built-in gauss, background, scni,
/// nodal and qc3, and any a plugin adds). Its factory gets the method's integration keys and
/// returns the scheme makers; a null make_3d means 2D only.
struct DomainIntegrationInput {
  int gauss_points = 4;          ///< [method] gauss_points: points per direction per cell
  double background_size = 0.0;  ///< [method] background_size [m]: a background grid's cell size (0: mean cell size)
};
struct DomainSchemeMakers {
  std::function<std::unique_ptr<QuadratureScheme<2>>(const Mesh<2>& mesh)> make_2d;
  std::function<std::unique_ptr<QuadratureScheme<3>>(const Mesh<3>& mesh)> make_3d;
};
using DomainIntegrationFactory = std::function<DomainSchemeMakers(const DomainIntegrationInput& input)>;

/// A Lagrange FE method by name (fem-t3, fem-t6, fem-q4, fem-q9, fem-h8); gauss_points 0 =
/// the element's default rule.
MethodInfo fem_method(const std::string& name, int gauss_points = 0);
struct Registries;
/// Builds a method from its [method] section. It receives the registries so that a method can
/// compose others by name (X-FEM over a base method named in its section).
using MethodFactory = std::function<MethodInfo(const Registries& registries, const Parameters& method_section)>;

/// A linear solver for a matrix with these traits (framework/solvers/linear_solver.hpp), with
/// the options of its [solver] section (the keys of the entry's Schema; InputError through
/// solver_section.fail).
using SolverFactory =
    std::function<std::unique_ptr<LinearSolver>(const MatrixTraits& traits, const Parameters& solver_section)>;

/// A closed-form solution a scene names ([exact] type = ...), built from its section's keys and
/// the scene's material and model: compiled, so its error norms cost what a dedicated app's do.
struct ExactSolutionFactory {
  std::function<ExactSolution<2>(const Parameters& section, const IsotropicElastic& material, ElasticModel model)>
      make_2d;
  std::function<ExactSolution<3>(const Parameters& section, const IsotropicElastic& material, ElasticModel model)>
      make_3d;
};

/// An equation of state from its [[material]] table: the table holds the reference state rho0
/// and c0 for every EOS (read them from it) plus the entry's own keys (its Schema).
using EquationOfStateFactory = std::function<std::shared_ptr<const EquationOfState>(const Parameters& material)>;

/// The strength part of a material from its table (framework/materials/strength_model.hpp): the
/// J2 record (shear modulus 0 is no strength, a fluid) and the model the rate-form solids call
/// after each step (null: none). The entry's Schema holds the keys it reads; InputError when the
/// table's keys contradict it.
using StrengthModelFactory = std::function<StrengthPart(const Parameters& material)>;

// The SPH choices that pick template instantiations of the pair loop (meshfree/sph/
// sph_options.hpp, declared opaque here): each registry is a thin name -> enum table that the
// SPH module fills (register_sph_choices); the loop dispatches on the enum at compile time.
enum class MomentumForm : int;
enum class DensityUpdate : int;
enum class DeltaForm : int;
enum class SolidFormulation : int;
// The optional SPH pair terms (meshfree/sph/pair_terms/pair_term_id.hpp): a thin name ->
// compile-time-term table, because the pair loop inlines its terms (pair_term_list.hpp). Each
// entry's schema lists the scene keys the term reads; a plugin cannot add a term.
enum class SphPairTerm : int;
// Adaptivity (adaptivity/estimate, adaptivity/mark, adaptivity/loop): declared here, defined
// there, so that framework/ includes nothing of the wing. Each factory reads the scene's
// [adaptivity] section (its entry's schema keys); a strategy also takes the scene's method
// order and boundary projection (AdaptContext).
class ErrorEstimator;
class Marker;
class AdaptiveStrategy;
struct AdaptContext;
using ErrorEstimatorFactory = std::function<std::unique_ptr<ErrorEstimator>(const Parameters& adaptivity_section)>;
using MarkerFactory = std::function<std::unique_ptr<Marker>(const Parameters& adaptivity_section)>;
using AdaptiveStrategyFactory =
    std::function<std::unique_ptr<AdaptiveStrategy>(const Parameters& adaptivity_section, const AdaptContext& context)>;
// An enrichment family (enrichment/enrichment_kind.hpp; framework/ does not include enrichment/):
// built from the section that selected it by name ([[crack]] enrichments, the inclusion app's
// enrichment), whose keys its schema lists.
class EnrichmentKind;
using EnrichmentFactory = std::function<std::shared_ptr<const EnrichmentKind>(const Parameters& section)>;
class FiniteStrainMaterial;
/// A finite-strain material (framework/materials/finite_strain_material.hpp) from its scene
/// section ([material] type = "j2", "neo-hookean" or a plugin's, with the entry's keys).
using FiniteStrainMaterialFactory =
    std::function<std::shared_ptr<const FiniteStrainMaterial>(const Parameters& material_section)>;

class ParametricSurface;
/// A shell's mid-surface (framework/surface/parametric_surface.hpp) from the scene's [surface]
/// section (type = "cylinder", "sphere", "plane", "expression" or a plugin's, with the entry's
/// keys): X(xi) and its first and second derivatives over the parameter domain.
using SurfaceFactory = std::function<std::shared_ptr<const ParametricSurface>(const Parameters& surface_section)>;
/// How a plate's clamped edges hold the normal slope dw/dn (framework/run/plate_run.hpp): a thin
/// name -> enum table; the entry's schema lists the [bc] keys the method reads.
enum class SlopeCondition : int;

/// A distributed run's partitioner of the cells (framework/mesh/cell_partitioner.hpp) from the
/// scene's [partition] section (the entry's Schema).
using CellPartitionerFactory = std::function<std::shared_ptr<const CellPartitioner>(const Parameters& section)>;

struct Registries {
  Registry<AppRunner> apps{"app"};
  Registry<MethodFactory> methods{"method"};
  Registry<SolverFactory> solvers{"solver"};
  Registry<BcMethodFactory> bc_methods{"essential-BC method"};
  Registry<DomainIntegrationFactory> domain_integrations{"domain integration"};
  Registry<ExactSolutionFactory> exact_solutions{"exact solution"};
  // SPH and its material library: filled by register_framework and register_sph_choices.
  Registry<EquationOfStateFactory> equations_of_state{"equation of state"};
  Registry<StrengthModelFactory> strength_models{"strength model"};
  Registry<MomentumForm> sph_momentum_forms{"SPH momentum form"};
  Registry<DensityUpdate> sph_density_updates{"SPH density update"};
  Registry<DeltaForm> sph_delta_forms{"SPH delta form"};
  Registry<SolidFormulation> sph_solid_formulations{"SPH solid formulation"};
  Registry<SphPairTerm> sph_pair_terms{"SPH pair term"};
  // Adaptivity: filled by register_adaptivity (adaptivity/register_adaptivity.hpp).
  Registry<ErrorEstimatorFactory> error_estimators{"error estimator"};
  Registry<MarkerFactory> markers{"marker"};
  Registry<AdaptiveStrategyFactory> adaptive_strategies{"adaptive strategy"};
  // Enrichment families: filled by register_enrichment (enrichment/register_enrichment.hpp).
  Registry<EnrichmentFactory> enrichments{"enrichment family"};
  /// An explicit method is its own factory (a table id, or the stepper; framework/time).
  Registry<ExplicitMethod> explicit_integrators{"explicit integrator"};
  // Finite-strain materials: filled by register_finite_strain_materials (framework/plugin).
  Registry<FiniteStrainMaterialFactory> finite_strain_materials{"finite-strain material"};
  // Distributed runs: filled by register_framework (bisection) and register_petsc_solvers (ptscotch).
  Registry<CellPartitionerFactory> partitioners{"cell partitioner"};
  // Plates and shells: filled by register_framework (register_surfaces).
  Registry<SurfaceFactory> surfaces{"surface"};
  Registry<SlopeCondition> slope_conditions{"slope condition"};
};

/// Calls f(registry) for every registry, in listing order (one place to add a new kind).
template <class F>
void for_each_registry(const Registries& r, F&& f) {
  f(r.apps);
  f(r.methods);
  f(r.solvers);
  f(r.bc_methods);
  f(r.domain_integrations);
  f(r.exact_solutions);
  f(r.equations_of_state);
  f(r.strength_models);
  f(r.sph_momentum_forms);
  f(r.sph_density_updates);
  f(r.sph_delta_forms);
  f(r.sph_solid_formulations);
  f(r.sph_pair_terms);
  f(r.error_estimators);
  f(r.markers);
  f(r.adaptive_strategies);
  f(r.enrichments);
  f(r.explicit_integrators);
  f(r.finite_strain_materials);
  f(r.partitioners);
  f(r.surfaces);
  f(r.slope_conditions);
}

/// Registers the framework's own components (methods, solvers, BC methods, explicit integrators).
void register_framework(Registries& registries);
/// The PETSc solvers (petsc-cg-gamg, petsc-gmres-hypre, petsc) and the ptscotch partitioner,
/// called by register_framework in a build with XEFG_PETSC (framework/plugin/register_petsc_solvers.cpp).
void register_petsc_solvers(Registries& registries);
/// The built-in finite-strain materials (j2, neo-hookean), called by register_framework.
void register_finite_strain_materials(Registries& registries);
/// The built-in shell surfaces (cylinder, sphere, plane, expression) and the plate's slope
/// conditions (nitsche, lagrange), called by register_framework.
void register_surfaces(Registries& registries);

}  // namespace xefg
