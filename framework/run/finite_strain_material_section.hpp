// The [material] section of a scene with a finite-strain body: a selector over the
// finite-strain material registry (type = "j2" by default, so a scene without type keeps its
// meaning), each entry's schema validating the other keys, and its reader.
#pragma once

#include <memory>

#include "framework/materials/finite_strain_material.hpp"
#include "framework/plugin/registries.hpp"

namespace xefg {

void add_finite_strain_material_section(Schema& scene, const Registries& r);
/// The material the section selects, built by its registry entry.
std::shared_ptr<const FiniteStrainMaterial> read_finite_strain_material(const Registries& r,
                                                                        const Parameters& material_section);

}  // namespace xefg
