// A guard against problems far too large for the machine: before a mesh is allocated, its
// dof count gives a memory estimate (matrix, factor and fields, per dof by dimension; rough on
// purpose: it only has to catch sizes that cannot run, such as 1e5 x 1e5 cells), which is
// refused when above the limit: XEFG_MAX_MEMORY_MB, else 80 % of the physical memory.
#pragma once

#include <string>

namespace xefg {

/// The limit in bytes (XEFG_MAX_MEMORY_MB when set to a positive number, else 0.8 × RAM).
double memory_limit_bytes();

/// Throws InputError "<what>: about N nodes, M dofs, an estimated X MB, above the memory limit
/// of Y MB (...)" when n_nodes · dim dofs need more than the limit.
void check_problem_size(double n_nodes, int dim, const std::string& what);

}  // namespace xefg
