// The typed registries, one per interface, that scenes select components from by name and
// that `xefg list` / `xefg describe` print. Built-in modules fill them through explicit
// register_* functions (no static-initialiser self-registration); plugins receive the same
// object through their xefg_plugin_register entry point. Invariant: names are unique per kind.
#pragma once

#include <filesystem>
#include <functional>

#include <nlohmann/json.hpp>

#include "framework/io/parameters.hpp"
#include "framework/mesh/cell_type.hpp"
#include "framework/plugin/registry.hpp"

namespace xefg {

/// Where a run writes and how loudly it reports.
struct RunContext {
  std::filesystem::path out_dir;     ///< created by the caller; results go here
  std::filesystem::path scene_file;  ///< for relative paths inside scenes
  bool show_progress = false;        ///< a terminal is attached
};

/// An experiment app: runs a validated scene and returns its summary (summary.json).
using AppRunner = std::function<nlohmann::json(const Parameters& scene, const RunContext& context)>;

/// A discretisation method of the Lagrange family: the mesh cell it needs and its default
/// per-direction Gauss order. (Meshfree methods extend this entry in their own modules.)
struct MethodInfo {
  CellType cell_type;
  int default_gauss_points;
};
using MethodFactory = std::function<MethodInfo(const Parameters& method_section)>;

/// A marker factory for components that are selected by name and read their own keys.
using NamedOption = std::function<std::string()>;

struct Registries {
  Registry<AppRunner> apps{"app"};
  Registry<MethodFactory> methods{"method"};
  Registry<NamedOption> solvers{"solver"};
  Registry<NamedOption> bc_methods{"essential-BC method"};
};

/// Registers the framework's own components (methods, solvers, BC methods).
void register_framework(Registries& registries);

}  // namespace xefg
