// The built-in essential-BC methods (essential_bc.hpp), one factory each; register_framework
// lists them by name through builtin_bc_methods(). Their formulas are documented in the file
// that implements each: nodal_bcs.cpp (direct, transformation), lagrange_bc.cpp, weak_bcs.cpp
// (penalty, Nitsche; the terms themselves in boundary_terms.hpp).
#pragma once

#include "framework/assembly/essential_bc.hpp"

namespace xefg {

template <int dim>
std::unique_ptr<EssentialBcMethod<dim>> make_direct_bc(const BcOptions& options);
template <int dim>
std::unique_ptr<EssentialBcMethod<dim>> make_transformation_bc(const BcOptions& options);
template <int dim>
std::unique_ptr<EssentialBcMethod<dim>> make_lagrange_bc(const BcOptions& options);
template <int dim>
std::unique_ptr<EssentialBcMethod<dim>> make_penalty_bc(const BcOptions& options);
template <int dim>
std::unique_ptr<EssentialBcMethod<dim>> make_nitsche_bc(const BcOptions& options);

}  // namespace xefg
