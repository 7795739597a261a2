// An out-of-tree finite-strain material: Hencky's elastic law (Hencky 1928; Bonet & Wood 2008,
// §6.6 "hyperelasticity in principal directions", the logarithmic-strain example),
//   τ = λ tr(ln V) I + 2μ ln V,    ln V = ½ ln b, b = F Fᵀ,
// written once for any scalar; FiniteStrainMaterialOf gives the solids its doubles and dual
// numbers, so the consistent tangent is exact. No history. Registered as "hencky" with E and ν.
// In uniaxial stress it gives τ_xx = E ln λ and lateral stretches λ^(−ν) exactly.
#include <memory>

#include "framework/materials/finite_strain_j2.hpp"  // symmetric_log (any scalar)
#include "framework/materials/finite_strain_material.hpp"
#include "framework/plugin/plugin_loader.hpp"
#include "framework/plugin/registries.hpp"

namespace {

struct HenckyLaw {
  static constexpr const char* name = "hencky";
  double lambda = 0.0, mu = 0.0;  ///< Lamé constants

  [[nodiscard]] std::vector<std::string> history_names() const { return {}; }
  template <class Scalar>
  xefg::Mat3Of<Scalar> kirchhoff_stress(const xefg::Mat3Of<Scalar>& F, const double*, double*) const {
    const xefg::Mat3Of<Scalar> b = F * F.transpose();
    const xefg::Mat3Of<Scalar> log_v = xefg::symmetric_log(b) * Scalar(0.5);
    xefg::Mat3Of<Scalar> tau = log_v * Scalar(2.0 * mu);
    const Scalar volumetric = lambda * log_v.trace();
    for (int i = 0; i < 3; ++i) tau(i, i) += volumetric;
    return tau;
  }
};

}  // namespace

extern "C" int xefg_plugin_abi_version() {
  return xefg::plugin_abi_version;
}

extern "C" void xefg_plugin_register(xefg::Registries* registries) {
  xefg::Schema s("Hencky elasticity: tau = lambda tr(ln V) I + 2 mu ln V (plugin example)");
  s.add_double("E", 200e3, "Young's modulus", "MPa").positive();
  s.add_double("nu", 0.3, "Poisson's ratio").range_exclusive_max(0.0, 0.5);
  registries->finite_strain_materials.add(
      "hencky", "Hencky (logarithmic-strain) elasticity, an out-of-tree plugin", std::move(s),
      [](const xefg::Parameters& p) {
        const double E = p.get_double("E"), nu = p.get_double("nu");
        HenckyLaw law{E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), E / (2.0 * (1.0 + nu))};
        return std::make_shared<const xefg::FiniteStrainMaterialOf<HenckyLaw>>(law);
      });
}
