#include "framework/core/memory_guard.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "framework/core/error.hpp"

namespace xefg {

double memory_limit_bytes() {
  if (const char* v = std::getenv("XEFG_MAX_MEMORY_MB"); v && *v) {
    char* end = nullptr;
    const double mb = std::strtod(v, &end);
    if (end != v && *end == '\0' && mb > 0.0) return mb * 1024.0 * 1024.0;
    throw InputError("environment variable XEFG_MAX_MEMORY_MB = '" + std::string(v) +
                     "' is not a positive number of MB");
  }
  const double pages = static_cast<double>(sysconf(_SC_PHYS_PAGES));
  const double page = static_cast<double>(sysconf(_SC_PAGE_SIZE));
  return 0.8 * pages * page;
}

double direct_solve_bytes(double n_dofs, int dim) {
  if (dim == 2) return 2.0e3 * n_dofs;
  constexpr double measured_dofs = 206763.0, measured_bytes = 2.95e9;  // references/scale.md
  return measured_bytes * std::pow(n_dofs / measured_dofs, 4.0 / 3.0);
}

double iterative_solve_bytes(double n_dofs, int dim) {
  return n_dofs * (dim == 2 ? 1.4e3 : 3.3e3);  // measured: memory_guard.hpp
}

bool iterative_solver_built() {
  return XEFG_HAVE_PETSC != 0;
}

double problem_bytes(double n_nodes, int dim) {
  const double n_dofs = n_nodes * dim;
  const double direct = direct_solve_bytes(n_dofs, dim);
  // 2D: the direct factor's fill grows as N log N, within a small factor of the iterative
  // footprint, and the direct solve is the faster one there: the guard keeps its estimate.
  if (dim == 2 || !iterative_solver_built()) return direct;
  return std::min(direct, iterative_solve_bytes(n_dofs, dim));
}

std::string memory_refusal(double bytes, const std::string& what) {
  const double limit = memory_limit_bytes();
  if (bytes <= limit) return {};
  return what + " need an estimated " + megabytes(bytes) + ", above the memory limit of " + megabytes(limit) +
         " (XEFG_MAX_MEMORY_MB, default 80 % of RAM)";
}

void check_problem_size(double n_nodes, int dim, const std::string& what) {
  char counts[96];
  std::snprintf(counts, sizeof counts, ": about %.3g nodes and %.3g dofs", n_nodes, n_nodes * dim);
  if (const std::string why = memory_refusal(problem_bytes(n_nodes, dim), what + counts); !why.empty())
    throw InputError(why + "; use a coarser discretisation");
}

bool problem_fits(double n_nodes, int dim) {
  return problem_bytes(n_nodes, dim) <= memory_limit_bytes();
}

std::string megabytes(double bytes) {
  const double mb = bytes / 1048576.0;
  char text[48];
  std::snprintf(text, sizeof text, mb >= 100.0 ? "%.0f MB" : "%.3g MB", mb);
  return text;
}

}  // namespace xefg
