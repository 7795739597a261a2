#include "framework/core/memory_guard.hpp"

#include <unistd.h>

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

void check_problem_size(double n_nodes, int dim, const std::string& what) {
  // Sparse matrix and its Cholesky/LU factor dominate: ~2 kB per dof in 2D, ~20 kB in 3D
  // (measured orders: Q4 132k dofs peak 0.3 GB; H8 fill is far larger).
  const double n_dofs = n_nodes * dim;
  const double bytes = n_dofs * (dim == 2 ? 2.0e3 : 2.0e4);
  const double limit = memory_limit_bytes();
  if (bytes <= limit) return;
  char text[320];
  std::snprintf(text, sizeof text,
                "%s: about %.3g nodes and %.3g dofs need an estimated %.0f MB, above the memory limit of %.0f MB "
                "(XEFG_MAX_MEMORY_MB, default 80 %% of RAM); use a coarser discretisation",
                what.c_str(), n_nodes, n_dofs, bytes / 1048576.0, limit / 1048576.0);
  throw InputError(text);
}

}  // namespace xefg
