// Registration of the meshfree methods (EFG) and the SPH model choices with the registries:
// explicit, called from apps' register_builtin.
#pragma once

#include "framework/plugin/registries.hpp"
#include "meshfree/efg/mls.hpp"

namespace xefg {

void register_meshfree(Registries& registries);
/// The SPH momentum forms, density updates, delta forms and solid formulations (called by
/// register_meshfree).
void register_sph_choices(Registries& registries);

/// EFG as an app uses it: MLS on the nodes of a structured Q4 node mesh whose cells are the
/// background integration cells (LS-DYNA's choice), gauss_points per direction per cell.
/// integration: "gauss" (gauss_points per direction per node cell), "background" (grid of
/// background_size, triangle rule of degree 2·gauss_points − 1 on the clipped pieces), "scni"
/// or "nodal" (direct).
MethodInfo efg_method(const MlsOptions& options, int gauss_points = 4, const std::string& integration = "gauss",
                      double background_size = 0.0);

}  // namespace xefg
