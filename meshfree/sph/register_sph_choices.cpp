// The SPH model choices as registry entries: each a thin name → enum table (the enum picks a
// template instantiation or a compile-time branch of the pair loop in sph_system.cpp), so that
// scenes, did-you-mean, `xefg list` and `xefg describe` follow from the registration. A plugin
// can read these names but not add a form: a new form is a new instantiation of the loop.
#include "framework/plugin/registries.hpp"
#include "meshfree/register_meshfree.hpp"
#include "meshfree/sph/sph_options.hpp"

namespace xefg {

void register_sph_choices(Registries& r) {
  auto& forms = r.sph_momentum_forms;
  forms.add("standard", "(7b) sum m_j (sigma_i/rho_i^2 gradW(h_i) + sigma_j/rho_j^2 gradW(h_j)), gather-scatter",
            Schema{}, MomentumForm::Standard);
  forms.add("symmetric", "(9a) sum m_j (sigma_i/rho_i^2 + sigma_j/rho_j^2) gradW(h_ij)", Schema{},
            MomentumForm::Symmetric);
  forms.add("normalised", "(9b) the symmetric sum divided by the Shepard sum (not energy-conserving)", Schema{},
            MomentumForm::Normalised);
  forms.add("fluid", "(9c) sum m_j (sigma_i + sigma_j)/(rho_i rho_j) gradW(h_ij)", Schema{}, MomentumForm::Fluid);
  auto& density = r.sph_density_updates;
  density.add("continuity", "(7a) drho_i/dt = rho_i sum (m_j/rho_j) (v_i - v_j).gradW_ij", Schema{},
              DensityUpdate::Continuity);
  density.add("summation", "rho_i = sum_j m_j W_ij (i included)", Schema{}, DensityUpdate::Summation);
  auto& delta = r.sph_delta_forms;
  delta.add("molteni", "delta-SPH diffusion of rho_j - rho_i (Molteni & Colagrossi 2009)", Schema{},
            DeltaForm::Molteni);
  delta.add("fourtakas", "delta-SPH with the hydrostatic difference removed (Fourtakas et al. 2019)", Schema{},
            DeltaForm::Fourtakas);
  auto& solids = r.sph_solid_formulations;
  solids.add("updated_lagrangian", "hypo-elastic Jaumann-rate stress on current neighbours, J2 plasticity", Schema{},
             SolidFormulation::UpdatedLagrangian);
  solids.add("total_lagrangian", "Saint Venant-Kirchhoff on reference bonds (Vignjevic et al. 2000), elastic", Schema{},
             SolidFormulation::TotalLagrangian);
}

}  // namespace xefg
