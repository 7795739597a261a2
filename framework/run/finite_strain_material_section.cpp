#include "framework/run/finite_strain_material_section.hpp"

namespace xefg {

void add_finite_strain_material_section(Schema& scene, const Registries& r) {
  scene
      .add_selector_section("material", "type", r.finite_strain_materials.alternatives(),
                            "finite-strain material by name (j2, neo-hookean or a plugin's; its keys follow type)")
      .default_selection("j2");
}

std::shared_ptr<const FiniteStrainMaterial> read_finite_strain_material(const Registries& r,
                                                                        const Parameters& material_section) {
  return r.finite_strain_materials.get(material_section.selected()).factory(material_section);
}

}  // namespace xefg
