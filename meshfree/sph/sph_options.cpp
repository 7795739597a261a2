#include "meshfree/sph/sph_options.hpp"

#include <array>

#include "framework/core/enum_names.hpp"

namespace xefg {

namespace {
constexpr std::array<EnumName<MomentumForm>, 4> form_names{{{MomentumForm::Standard, "standard"},
                                                            {MomentumForm::Symmetric, "symmetric"},
                                                            {MomentumForm::Normalised, "normalised"},
                                                            {MomentumForm::Fluid, "fluid"}}};
}  // namespace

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
