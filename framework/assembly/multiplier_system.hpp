// A linear system bordered by constraint rows: K u = f with G u = q enforced by multipliers λ
// becomes the saddle point [K Gᵀ; G 0] [u; λ] = [f; q] (symmetric, indefinite). The Lagrange
// essential-BC method of elasticity (lagrange_bc.cpp) borders K and its solver factorises the
// whole; the plates and shells solve the same saddle point by solve_with_multipliers, which takes
// the path the scene's solver fits: an LU borders, a Cholesky or Krylov solver goes through an SPD
// matrix and the Schur complement (solve_constrained). Invariant: K's rows stay sorted.
#pragma once

#include <string>

#include "framework/assembly/essential_bc.hpp"
#include "framework/solvers/linear_solver.hpp"

namespace xefg {

/// Appends G's rows (G: n_mult × K.cols()) and q to sys: sys.K becomes [K Gᵀ; G 0], sys.f
/// becomes [f; q] and sys.positive_definite false. One O(nnz) copy, column by column.
void append_multiplier_rows(LinearSystem& sys, const SparseMatrix& G, const Vector& q);

/// Solves the symmetric system (indefinite once bordered) with the solver `make` gives for its
/// traits, checks the residual (NumericalError with the diagnostic) and returns the solution;
/// `solver_name` receives the solver that ran.
Vector solve_symmetric_system(const LinearSystem& sys, const SolverMaker& make, int dim, std::string& solver_name);

/// The solution of K u + Gᵀλ = f, G u = q.
struct ConstrainedSolution {
  Vector u;
  Vector lambda;
  std::string solver;      ///< the factorisation of A (below): "cholmod", or a plugin's
  int iterations = 0;      ///< conjugate-gradient iterations on the Schur complement
  double gamma = 0.0;      ///< the augmentation γ
  double residual = 0.0;   ///< ‖K u + Gᵀλ − f‖ / max(‖f‖, ‖K u‖, ‖Gᵀλ‖)
  double violation = 0.0;  ///< ‖G u − q‖ / (‖G‖_F ‖u‖), the constraints' relative residual
};

/// The same saddle point without factorising the indefinite bordered matrix: the augmented
/// Lagrangian A = K + γ GᵀG (Fortin & Glowinski 1983; γ = c mean diag K / mean diag GᵀG, c = 100,
/// then 1e4 and 1e6 when the residuals stay above 1e-9; one step of iterative refinement), SPD
/// when the rows hold K's rigid motions, set up once by the prepare_fixed_spd of the solver `make`
/// gives for an SPD matrix (CHOLMOD's factor for the direct solvers, a kept Krylov solve for
/// PETSc's), then conjugate gradients for λ on the Schur complement
/// S = G A⁻¹ Gᵀ (Benzi, Golub & Liesen 2005, §5; its eigenvalues σ/(1 + γσ) cluster near 1/γ, so
/// few iterations). Redundant rows (more multipliers than the approximation's trace carries:
/// graded supports at a corner, slope rows beside value rows) leave S singular but the system
/// consistent; CG from λ = 0 stays in S's range, so u is the unique solution and λ the minimum-norm
/// one (reactions Gᵀλ = f − K u are unique in total; their split between rows that share nodes is
/// not). When no γ reaches residuals of 1e-9, or A is not positive definite (K indefinite), the
/// bordered LU is tried last; NumericalError naming every attempt's residuals when that fails too.
ConstrainedSolution solve_constrained(const SparseMatrix& K, const Vector& f, const SparseMatrix& G, const Vector& q,
                                      const SolverMaker& make, int dim);

/// K u + Gᵀλ = f, G u = q for sys = (K, f) by the solver `make` gives for an SPD matrix of K's
/// size: when it factorises indefinite matrices (LinearSolver::factorises_indefinite: UMFPACK,
/// KLU) the bordered matrix (append_multiplier_rows; the reference path, which refuses redundant
/// rows as singular); otherwise (CHOLMOD, "auto", PETSc's Krylov solvers) solve_constrained.
ConstrainedSolution solve_with_multipliers(const LinearSystem& sys, const SparseMatrix& G, const Vector& q,
                                           const SolverMaker& make, int dim);

}  // namespace xefg
