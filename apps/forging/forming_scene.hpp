// Scene sections shared by the forging apps (upsetting, ring compression): the finite-strain
// J2 material, load stepping and Newton, R-adaptivity, and the BC / solver / output sections,
// each documented once with units and defaults, and their readers into a FormingSpec.
#pragma once

#include "apps/forging/forming_run.hpp"
#include "framework/io/schema.hpp"

namespace xefg::apps {

Schema finite_strain_material_schema(double E, double nu, double yield_stress, double hardening);
Schema load_stepping_schema(double max_step);
Schema remap_schema(double spacing);
void add_forming_run_sections(Schema& s, const Registries& r);
void read_finite_strain_material(const Parameters& m, FormingSpec& spec);
void read_load_stepping(const Parameters& p, FormingSpec& spec);
void read_remap(const Parameters& p, FormingSpec& spec);

}  // namespace xefg::apps
