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
#include "framework/mesh/cell_type.hpp"
#include "framework/mesh/mesh.hpp"
#include "framework/plugin/registry.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"
#include "framework/solvers/linear_solver.hpp"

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
  /// grid, later cut-cell rules): set for each dimension the method has (with make_2d/make_3d).
  std::function<std::unique_ptr<QuadratureScheme<2>>(const Mesh<2>& mesh)> make_scheme_2d;
  std::function<std::unique_ptr<QuadratureScheme<3>>(const Mesh<3>& mesh)> make_scheme_3d;
  nlohmann::json options = nlohmann::json::object();  ///< echoed into summary.json
  /// Meshfree: the mesh only supplies nodes and background cells, so any cell type serves
  /// (apps on unstructured domains use triangles); essential BCs must be weak.
  bool mesh_free = false;
};

/// A Lagrange FE method by name (fem-t3, fem-t6, fem-q4, fem-q9, fem-h8); gauss_points 0 =
/// the element's default rule.
MethodInfo fem_method(const std::string& name, int gauss_points = 0);
struct Registries;
/// Builds a method from its [method] section. It receives the registries so that a method can
/// compose others by name (X-FEM over a base method named in its section).
using MethodFactory = std::function<MethodInfo(const Registries& registries, const Parameters& method_section)>;

/// A linear solver for a matrix with these traits (framework/solvers/linear_solver.hpp).
using SolverFactory = std::function<std::unique_ptr<LinearSolver>(const MatrixTraits& traits)>;

/// A closed-form solution a scene names ([exact] type = ...), built from its section's keys and
/// the scene's material and model: compiled, so its error norms cost what a dedicated app's do.
struct ExactSolutionFactory {
  std::function<ExactSolution<2>(const Parameters& section, const IsotropicElastic& material, ElasticModel model)>
      make_2d;
  std::function<ExactSolution<3>(const Parameters& section, const IsotropicElastic& material, ElasticModel model)>
      make_3d;
};

class FiniteStrainMaterial;
/// A finite-strain material (framework/materials/finite_strain_material.hpp) from its scene
/// section ([material] type = "j2", "neo-hookean" or a plugin's, with the entry's keys).
using FiniteStrainMaterialFactory =
    std::function<std::shared_ptr<const FiniteStrainMaterial>(const Parameters& material_section)>;

struct Registries {
  Registry<AppRunner> apps{"app"};
  Registry<MethodFactory> methods{"method"};
  Registry<SolverFactory> solvers{"solver"};
  Registry<BcMethodFactory> bc_methods{"essential-BC method"};
  Registry<ExactSolutionFactory> exact_solutions{"exact solution"};
  Registry<FiniteStrainMaterialFactory> finite_strain_materials{"finite-strain material"};
};

/// Calls f(registry) for every registry, in listing order (one place to add a new kind).
template <class F>
void for_each_registry(const Registries& r, F&& f) {
  f(r.apps);
  f(r.methods);
  f(r.solvers);
  f(r.bc_methods);
  f(r.exact_solutions);
  f(r.finite_strain_materials);
}

/// Registers the framework's own components (methods, solvers, BC methods).
void register_framework(Registries& registries);
/// The built-in finite-strain materials (j2, neo-hookean), called by register_framework.
void register_finite_strain_materials(Registries& registries);

}  // namespace xefg
