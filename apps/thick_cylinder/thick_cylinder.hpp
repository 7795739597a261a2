// Lamé's thick-walled cylinder under internal pressure, modelled as what it is: an
// axisymmetric (r, z) section a ≤ r ≤ b, 0 ≤ z ≤ H with u_z = 0 on both ends (plane strain
// along the axis). Exact radial displacement (Timoshenko & Goodier 1970, §33, ε_z = 0):
//   u_r(r) = (1 + ν) p a² / (E (b² − a²)) · ((1 − 2ν) r + b² / r)
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "framework/assembly/essential_bc.hpp"
#include "framework/assembly/static_elasticity.hpp"
#include "framework/plugin/registries.hpp"

namespace xefg::apps {

struct ThickCylinderOptions {
  double inner_radius = 1.0;  ///< a [m]
  double outer_radius = 2.0;  ///< b [m]
  double height = 0.5;        ///< H [m]
  double pressure = 100.0;    ///< p [Pa]
  IsotropicElastic material{1000.0, 0.3};
  std::string method = "fem-q4";          ///< an FE method (used when method_info is empty)
  std::optional<MethodInfo> method_info;  ///< any registered 2D method (EFG, plugins)
  int nr = 16, nz = 4;
  BcOptions bc;
  SolverOptions solver;  ///< the [solver] section (read_solver: a registered solver's factory)
};

double lame_radial_displacement(const ThickCylinderOptions& o, double r);

/// Runs the cylinder; summary has errors.max_ur_rel (max over nodes of |u_r − u_r,exact| /
/// max u_r,exact), errors.l2_rel, errors.energy_rel. Writes thick_cylinder.vtu if out_dir given.
nlohmann::json run_thick_cylinder(const ThickCylinderOptions& o, const std::filesystem::path& out_dir = {});

}  // namespace xefg::apps
