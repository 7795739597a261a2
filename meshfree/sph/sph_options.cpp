#include "meshfree/sph/sph_options.hpp"

#include <array>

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

}  // namespace xefg
