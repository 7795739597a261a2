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

/// The estimated peak bytes of a static solve of n_dofs unknowns by a sparse direct factor
/// (CHOLMOD): 2 kB per dof in 2D (Q4 at 132k dofs peaked at 0.3 GB, at 206k dofs 0.39 GB); in
/// 3D the fill of a nested-dissection factor grows as N^(4/3) (George 1973), scaled from the H8
/// cube of references/scale.md: 2.95 GB at 206,763 dofs (0.94 GB at 81k and 6.7 GB at 375k
/// through PETSc's CHOLMOD, and xefg's 1.04 GB at 89k, fit the same law within 10 %).
double direct_solve_bytes(double n_dofs, int dim);

/// The estimated peak bytes of the same solve by CG + GAMG (PETSc): linear in N, from whole
/// xefg runs (tests/bench/petsc_cube.sh, 2026-12-24): the H8 cube at 206,763 dofs peaked at
/// 0.69 GB, 3.3 kB per dof (PETSc's own 1.74 GB at 1.03e6 Q1 dofs in references/scale.md plus
/// xefg's copy of the matrix, 12 bytes per nonzero, give 2.6 kB); the Q4 cantilever at 206,402 dofs at
/// 0.28 GB, 1.4 kB per dof (CHOLMOD: 0.39 GB there, so 2D keeps the direct estimate).
double iterative_solve_bytes(double n_dofs, int dim);

/// Whether this build has the iterative (PETSc) solvers (XEFG_PETSC).
bool iterative_solver_built();

/// The estimated bytes of a problem of n_nodes · dim dofs (matrix, factor and fields): the
/// direct solve's, and in 3D with the iterative solvers built the smaller of the two (a mesh
/// the direct factor cannot hold still runs with type = "auto" or "petsc-cg-gamg").
double problem_bytes(double n_nodes, int dim);

/// Empty when `bytes` fit the limit, else "<what> need an estimated X MB, above the memory limit
/// of Y MB (XEFG_MAX_MEMORY_MB, ...)", for a caller that names the scene key.
std::string memory_refusal(double bytes, const std::string& what);

/// Whole megabytes (MiB), or three significant digits below 100 MB (a limit of 0.001 MB is no "0 MB").
std::string megabytes(double bytes);

/// Throws InputError "<what>: about N nodes and M dofs need an estimated X MB, above the
/// memory limit of Y MB (...)" when n_nodes · dim dofs need more than the limit.
void check_problem_size(double n_nodes, int dim, const std::string& what);

/// Whether a problem of n_nodes · dim dofs fits the limit (an adaptive loop stops before it).
bool problem_fits(double n_nodes, int dim);

}  // namespace xefg
