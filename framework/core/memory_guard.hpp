// A guard against problems far too large for the machine: before a mesh, a particle set or a
// restart's state is allocated, its size gives a memory estimate (rough on purpose: it only has
// to catch sizes that cannot run, such as 1e5 x 1e5 cells), which is refused when above the
// limit: XEFG_MAX_MEMORY_MB (a positive number, checked at start-up), else 80 % of the RAM.
#pragma once

#include <string>

namespace xefg {

/// The limit in bytes (XEFG_MAX_MEMORY_MB when set, else 0.8 × RAM); InputError when the
/// variable is set but not a positive number of MB.
double memory_limit_bytes();

/// Parses XEFG_MAX_MEMORY_MB once at start-up, so that a bad value is refused by every
/// subcommand, not only by those that build a mesh.
inline void check_memory_environment() {
  static_cast<void>(memory_limit_bytes());
}

/// The estimated bytes of a problem of n_nodes · dim dofs (matrix, factor and fields).
double problem_bytes(double n_nodes, int dim);

/// Empty when `bytes` fit the limit, else "<what> need an estimated X MB, above the memory limit
/// of Y MB (XEFG_MAX_MEMORY_MB, ...)", for a caller that names the scene key.
std::string memory_refusal(double bytes, const std::string& what);

/// Throws InputError "<what>: about N nodes and M dofs need an estimated X MB, above the
/// memory limit of Y MB (...)" when n_nodes · dim dofs need more than the limit.
void check_problem_size(double n_nodes, int dim, const std::string& what);

/// Whether a problem of n_nodes · dim dofs fits the limit (an adaptive loop stops before it).
bool problem_fits(double n_nodes, int dim);

}  // namespace xefg
