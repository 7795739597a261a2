#include "meshfree/kernels/kernel.hpp"

#include "framework/core/enum_names.hpp"
#include "framework/core/error.hpp"

namespace xefg {

namespace {
constexpr std::array<EnumName<KernelType>, 3> kernel_table{{{KernelType::CubicSpline, "cubic_spline"},
                                                            {KernelType::QuarticSpline, "quartic_spline"},
                                                            {KernelType::WendlandC2, "wendland_c2"}}};
}  // namespace

KernelType parse_kernel(const std::string& name) {
  return parse_enum(kernel_table, name, "kernel");
}

std::string to_string(KernelType type) {
  return enum_name(kernel_table, type);
}

std::vector<std::string> kernel_names() {
  return enum_names(kernel_table);
}

}  // namespace xefg
