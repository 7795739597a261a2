#include "meshfree/sph/equation_of_state.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "framework/core/enum_names.hpp"
#include "framework/core/error.hpp"

namespace xefg {

namespace {
/// x^γ, by multiplication for the common γ = 7 (the Tait exponent of water) and γ − 1 = 6.
double power(double x, double gamma) {
  if (gamma == 7.0) {
    const double x2 = x * x, x3 = x2 * x;
    return x3 * x3 * x;
  }
  if (gamma == 6.0) {
    const double x3 = x * x * x;
    return x3 * x3;
  }
  return std::pow(x, gamma);
}
}  // namespace

double EquationOfState::pressure(double rho, double e) const {
  return background_pressure + state_pressure(rho, e);
}

double EquationOfState::state_pressure(double rho, double e) const {
  switch (type) {
    case EosType::Tait:
      return rho0 * c0 * c0 / gamma * (power(rho / rho0, gamma) - 1.0);
    case EosType::Linear:
      return c0 * c0 * (rho - rho0);
    case EosType::MieGruneisen: {
      const double mu = rho / rho0 - 1.0;
      const double k = rho0 * c0 * c0;
      if (mu <= 0.0) return k * mu + gruneisen * rho0 * e;
      const double d = 1.0 - (s - 1.0) * mu;
      return k * mu * (1.0 + mu) / (d * d) * (1.0 - 0.5 * gruneisen * mu) + gruneisen * rho0 * e;
    }
  }
  return 0.0;
}

double EquationOfState::sound_speed(double rho, double e) const {
  double c2 = c0 * c0;
  switch (type) {
    case EosType::Tait:
      c2 = c0 * c0 * power(rho / rho0, gamma - 1.0);
      break;
    case EosType::Linear:
      break;
    case EosType::MieGruneisen: {
      // ∂p/∂ρ by a central difference of the closed form (exact enough for a time-step bound)
      const double d = 1e-6 * rho0;
      c2 =
          (pressure(rho + d, e) - pressure(rho - d, e)) / (2.0 * d) + pressure(rho, e) * gruneisen * rho0 / (rho * rho);
      break;
    }
  }
  return std::max(std::sqrt(std::max(c2, 0.0)), 0.1 * c0);
}

namespace {
constexpr std::array<EnumName<EosType>, 3> eos_names{
    {{EosType::Tait, "tait"}, {EosType::Linear, "linear"}, {EosType::MieGruneisen, "mie_gruneisen"}}};
}  // namespace

EosType parse_eos(const std::string& name) {
  return parse_enum(eos_names, name, "equation of state");
}

std::string to_string(EosType type) {
  return enum_name(eos_names, type);
}

std::vector<std::string> equation_of_state_names() {
  return enum_names(eos_names);
}

}  // namespace xefg
