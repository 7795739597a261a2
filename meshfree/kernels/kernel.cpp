#include "meshfree/kernels/kernel.hpp"

#include "framework/core/error.hpp"
#include "framework/core/suggest.hpp"

namespace xefg {

KernelType parse_kernel(const std::string& name) {
  KernelType found{};
  bool known = false;
  for_each_kernel(Kernels{}, [&](auto k) {
    if (decltype(k)::name == name) found = decltype(k)::type, known = true;
  });
  if (!known) throw InputError(unknown_name_message("kernel", name, kernel_names()));
  return found;
}

std::string to_string(KernelType type) {
  std::string name;
  for_each_kernel(Kernels{}, [&](auto k) {
    if (decltype(k)::type == type) name = decltype(k)::name;
  });
  return name;
}

std::vector<std::string> kernel_names() {
  std::vector<std::string> names;
  for_each_kernel(Kernels{}, [&](auto k) { names.emplace_back(decltype(k)::name); });
  return names;
}

std::vector<KernelType> kernel_types() {
  std::vector<KernelType> types;
  for_each_kernel(Kernels{}, [&](auto k) { types.push_back(decltype(k)::type); });
  return types;
}

}  // namespace xefg
