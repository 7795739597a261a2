#include "framework/assembly/essential_bc.hpp"

#include "framework/assembly/bc_methods.hpp"
#include "framework/core/error.hpp"
#include "framework/core/suggest.hpp"

namespace xefg {

namespace {

template <int dim>
using BcMaker = std::unique_ptr<EssentialBcMethod<dim>> (*)(const BcOptions&);

BcMethodFactory both(BcMaker<2> make_2d, BcMaker<3> make_3d) {
  return {make_2d, make_3d};
}

}  // namespace

const std::vector<BuiltinBcMethod>& builtin_bc_methods() {
  static const std::vector<BuiltinBcMethod> methods{
      {"direct", "nodal values fixed by elimination (interpolating bases only)",
       both(make_direct_bc<2>, make_direct_bc<3>)},
      {"penalty", "penalty term beta * int v.(u-g), beta = penalty_factor * E / h",
       both(make_penalty_bc<2>, make_penalty_bc<3>)},
      {"nitsche", "symmetric Nitsche, beta = nitsche_factor * E / h", both(make_nitsche_bc<2>, make_nitsche_bc<3>)},
      {"transformation",
       "meshfree: every unknown transformed to a nodal value, then direct (LS-DYNA's full transformation, IEBT=1)",
       both(make_transformation_bc<2>, make_transformation_bc<3>)},
      {"lagrange", "Lagrange multipliers on the boundary facets' trace basis (indefinite)",
       both(make_lagrange_bc<2>, make_lagrange_bc<3>)}};
  return methods;
}

template <int dim>
std::unique_ptr<EssentialBcMethod<dim>> make_bc_method(const BcOptions& options) {
  const BcMethodFactory* factory = &options.factory;
  if (!(dim == 2 ? static_cast<bool>(factory->make_2d) : static_cast<bool>(factory->make_3d))) {
    factory = nullptr;
    std::vector<std::string> names;
    for (const auto& b : builtin_bc_methods()) {
      names.push_back(b.name);
      if (b.name == options.method) factory = &b.factory;
    }
    if (!factory) throw InputError(unknown_name_message("essential-BC method", options.method, names));
  }
  if constexpr (dim == 2) {
    if (!factory->make_2d) throw InputError("essential-BC method '" + options.method + "' has no 2D form");
    return factory->make_2d(options);
  } else {
    if (!factory->make_3d) throw InputError("essential-BC method '" + options.method + "' has no 3D form");
    return factory->make_3d(options);
  }
}

template std::unique_ptr<EssentialBcMethod<2>> make_bc_method<2>(const BcOptions&);
template std::unique_ptr<EssentialBcMethod<3>> make_bc_method<3>(const BcOptions&);

}  // namespace xefg
