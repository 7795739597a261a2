// Equations of state p(ρ, e) and the sound speed c(ρ, e) for SPH fluids and solids:
//   tait:            p = B ((ρ/ρ₀)^γ − 1), B = ρ₀ c₀² / γ (Monaghan 1994; Batchelor's form)
//   linear:          p = c₀² (ρ − ρ₀)
//   mie_gruneisen:   p = ρ₀ c₀² μ (1 + μ) / (1 − (s − 1) μ)² · (1 − Γ₀ μ / 2) + Γ₀ ρ₀ e for
//                    compression μ = ρ/ρ₀ − 1 > 0 (the shock Hugoniot U_s = c₀ + s u_p as the
//                    reference curve, Γ ρ ≈ Γ₀ ρ₀), and p = ρ₀ c₀² μ + Γ₀ ρ₀ e in tension
//                    (LS-DYNA's *EOS_GRUNEISEN with S2 = S3 = 0, a = 0).
// c² = ∂p/∂ρ at fixed e (plus the Grüneisen term p Γ₀ ρ₀ / ρ² for Mie–Grüneisen), bounded below
// by a fraction of c₀ so the time-step limit never sees c = 0.
#pragma once

#include <string>
#include <vector>

namespace xefg {

enum class EosType { Tait, Linear, MieGruneisen };

struct EquationOfState {
  EosType type = EosType::Tait;
  double rho0 = 1000.0;    ///< reference density, kg/m³
  double c0 = 10.0;        ///< reference sound speed, m/s
  double gamma = 7.0;      ///< Tait exponent
  double s = 1.5;          ///< Mie–Grüneisen Hugoniot slope
  double gruneisen = 2.0;  ///< Mie–Grüneisen Γ₀
  /// Added to every pressure (Pa): keeps a flow without free surfaces in compression, the
  /// usual guard against the tensile instability in internal flows (Morris et al. 1997).
  double background_pressure = 0.0;

  [[nodiscard]] double pressure(double rho, double e) const;        ///< with the background pressure
  [[nodiscard]] double state_pressure(double rho, double e) const;  ///< without it
  [[nodiscard]] double sound_speed(double rho, double e) const;
};

EosType parse_eos(const std::string& name);
std::vector<std::string> equation_of_state_names();
std::string to_string(EosType type);

}  // namespace xefg
