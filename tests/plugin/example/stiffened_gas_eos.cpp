// An outside equation of state, one source file built against the installed package: the
// stiffened gas (Harlow & Amsden 1971; Le Métayer, Massoni & Saurel 2004, eq. 2),
//   p(ρ, e) = (γ − 1) ρ (e + e_ref) − γ p∞,
// with p∞ = ρ₀ c₀² / γ (so c² = γ (p + p∞)/ρ is c₀² at the reference state) and the reference
// energy e_ref = γ p∞ / ((γ − 1) ρ₀) (so p(ρ₀, 0) = 0, e being the energy gained since).
// Registered as the equation of state "stiffened-gas" with its key gamma; it has no inverse of
// its own, so a hydrostatic block's density comes from the base class's Newton iteration.
#include <memory>

#include "framework/materials/equation_of_state.hpp"
#include "framework/plugin/plugin_loader.hpp"
#include "framework/plugin/registries.hpp"

namespace {

class StiffenedGas final : public xefg::EquationOfState {
 public:
  StiffenedGas(double rho0, double c0, double gamma)
      : EquationOfState(rho0, c0),
        gamma_(gamma),
        p_inf_(rho0 * c0 * c0 / gamma),
        e_ref_(gamma * p_inf_ / ((gamma - 1.0) * rho0)) {}

  [[nodiscard]] double pressure(double rho, double e) const override {
    return (gamma_ - 1.0) * rho * (e + e_ref_) - gamma_ * p_inf_;
  }
  /// The isentropic c² = ∂p/∂ρ|e + (p/ρ²) ∂p/∂e|ρ = γ (p + p∞)/ρ.
  [[nodiscard]] double sound_speed_squared(double rho, double e) const override {
    return gamma_ * (pressure(rho, e) + p_inf_) / rho;
  }

 private:
  double gamma_, p_inf_, e_ref_;
};

}  // namespace

extern "C" int xefg_plugin_abi_version() {
  return xefg::plugin_abi_version;
}

extern "C" void xefg_plugin_register(xefg::Registries* registries) {
  xefg::Schema schema("stiffened gas: p = (gamma - 1) rho (e + e_ref) - gamma p_inf, p_inf = rho0 c0^2 / gamma");
  schema.add_double("gamma", 4.4, "the stiffened gas's gamma (water: 4.4, Saurel & Abgrall 1999)")
      .range_exclusive(1.0, 100.0);
  registries->equations_of_state.add("stiffened-gas", "stiffened gas (plugin example of an equation of state)",
                                     std::move(schema), [](const xefg::Parameters& material) {
                                       return std::make_shared<const StiffenedGas>(material.get_double("rho0"),
                                                                                   material.get_double("c0"),
                                                                                   material.get_double("gamma"));
                                     });
}
