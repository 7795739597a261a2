// The Kirsch plate experiment: a quarter of a 2w × 2w plate with a central hole of radius a,
// symmetry conditions on x = 0 and y = 0, the exact Kirsch tractions on x = w and y = w (a
// uniform σ₀ there would not be exact), meshed with refinement towards the hole. Any registered
// 2D method: T3/T6 FE on a CGAL mesh, Q4/Q9 FE on two Coons patches (quarter_plate_mesh.hpp),
// meshfree on the nodes and background cells of the CGAL T3 mesh. Reports σ_xx(0, a) / 3σ₀,
// L2 and energy errors.
#pragma once

#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "framework/assembly/essential_bc.hpp"
#include "framework/assembly/static_elasticity.hpp"
#include "framework/plugin/registries.hpp"

namespace xefg::apps {

struct PlateHoleOptions {
  double radius = 1.0;         ///< a [m]
  double half_width = 5.0;     ///< w [m]
  double remote_stress = 1.0;  ///< σ₀ [Pa]
  IsotropicElastic material{1.0e5, 0.3};
  ElasticModel model = ElasticModel::PlaneStress;
  MethodInfo method;              ///< fem-t3, fem-t6, fem-q4, fem-q9 or a meshfree method
  double mesh_size = 0.5;         ///< max edge length far from the hole [m] (quads: quarter_plate_spec)
  double hole_size_ratio = 0.25;  ///< edge length at the hole / mesh_size
  BcOptions bc;
  SolverOptions solver;  ///< the [solver] section (read_solver: a registered solver's factory)
  int error_degree = 8;
};

nlohmann::json run_plate_hole(const PlateHoleOptions& o, const std::filesystem::path& out_dir = {});

}  // namespace xefg::apps
