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

/// The built-in EFG domain integrations (gauss, background, scni, nodal, qc3; called by
/// register_meshfree, and by efg_method below on a registry of its own).
void register_domain_integrations(Registry<DomainIntegrationFactory>& registry);

/// EFG: MLS on the nodes of the mesh, integrated by the named rule's schemes (a null maker:
/// no method in that dimension).
MethodInfo efg_method(const MlsOptions& options, const std::string& integration, const DomainSchemeMakers& schemes,
                      const DomainIntegrationInput& input);
/// EFG with a built-in integration, as tests and apps without a scene use it: "gauss"
/// (gauss_points per direction per node cell), "background" (grid of background_size,
/// triangle rule of degree 2·gauss_points − 1 on the clipped pieces), "scni", "nodal" (direct)
/// or "qc3".
MethodInfo efg_method(const MlsOptions& options, int gauss_points = 4, const std::string& integration = "gauss",
                      double background_size = 0.0);

}  // namespace xefg
