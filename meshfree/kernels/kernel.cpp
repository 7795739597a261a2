#include "meshfree/kernels/kernel.hpp"

#include "framework/core/error.hpp"

namespace xefg {

KernelType parse_kernel(const std::string& name) {
  if (name == "cubic_spline") return KernelType::CubicSpline;
  if (name == "quartic_spline") return KernelType::QuarticSpline;
  if (name == "wendland_c2") return KernelType::WendlandC2;
  throw InputError("unknown kernel '" + name + "'; known: cubic_spline, quartic_spline, wendland_c2");
}

std::string to_string(KernelType type) {
  switch (type) {
    case KernelType::CubicSpline:
      return "cubic_spline";
    case KernelType::QuarticSpline:
      return "quartic_spline";
    case KernelType::WendlandC2:
      return "wendland_c2";
  }
  return "?";
}

std::vector<std::string> kernel_names() {
  return {"cubic_spline", "quartic_spline", "wendland_c2"};
}

}  // namespace xefg
