#include "meshfree/sph/sph_options.hpp"

#include <array>
#include <sstream>

#include "framework/core/enum_names.hpp"

namespace xefg {

namespace {
constexpr std::array<EnumName<MomentumForm>, 4> form_names{{{MomentumForm::Standard, "standard"},
                                                            {MomentumForm::Symmetric, "symmetric"},
                                                            {MomentumForm::Normalised, "normalised"},
                                                            {MomentumForm::Fluid, "fluid"}}};
constexpr std::array<EnumName<SolidFormulation>, 2> formulation_names{
    {{SolidFormulation::UpdatedLagrangian, "updated_lagrangian"},
     {SolidFormulation::TotalLagrangian, "total_lagrangian"}}};
constexpr std::array<EnumName<DeltaForm>, 2> delta_names{
    {{DeltaForm::Molteni, "molteni"}, {DeltaForm::Fourtakas, "fourtakas"}}};
}  // namespace

DeltaForm parse_delta_form(const std::string& name) {
  return parse_enum(delta_names, name, "delta-SPH form");
}

std::string to_string(DeltaForm form) {
  return enum_name(delta_names, form);
}

std::vector<std::string> delta_form_names() {
  return enum_names(delta_names);
}

SolidFormulation parse_solid_formulation(const std::string& name) {
  return parse_enum(formulation_names, name, "solid formulation");
}

std::string to_string(SolidFormulation formulation) {
  return enum_name(formulation_names, formulation);
}

std::vector<std::string> solid_formulation_names() {
  return enum_names(formulation_names);
}

MomentumForm parse_momentum_form(const std::string& name) {
  return parse_enum(form_names, name, "momentum form");
}

std::string to_string(MomentumForm form) {
  return enum_name(form_names, form);
}

std::vector<std::string> momentum_form_names() {
  return enum_names(form_names);
}

std::optional<SphInputProblem> periodic_box_problem(const SphOptions& options, int dim) {
  const double h = options.h0() * (options.variable_h ? options.h_max : 1.0);
  const double reach = (1.0 + options.skin) * support_per_h(options.kernel) * h;
  for (int k = 0; k < dim; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    if (!options.periodic[uk]) continue;
    const double length = options.periodic_hi[k] - options.periodic_lo[k];
    std::ostringstream why;
    why.precision(12);
    if (!(length > 0.0)) {
      why << "the periodic box has no extent along axis " << k << " (periodic_lo " << options.periodic_lo[k]
          << " m, periodic_hi " << options.periodic_hi[k] << " m); periodic_hi must exceed periodic_lo";
      return SphInputProblem{uk, why.str()};
    }
    if (!(length > 2.0 * reach)) {
      why << "the periodic box is " << length << " m along axis " << k
          << ", not more than twice the pair search radius " << reach
          << " m: a particle would meet its own image; make the box longer than " << 2.0 * reach << " m";
      return SphInputProblem{uk, why.str()};
    }
  }
  return std::nullopt;
}

}  // namespace xefg
