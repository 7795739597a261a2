// Solves of K u = f: the sparse direct ones through SuiteSparse, CHOLMOD (supernodal Cholesky,
// for symmetric positive definite systems), UMFPACK (multifrontal LU) and KLU (for general or
// indefinite systems, e.g. saddle points of Lagrange multipliers); the iterative ones (Krylov
// with algebraic multigrid, PETSc: petsc_solver.hpp) behind the same interface. A solver never
// returns a NaN or unconverged result: a failed factorisation, a tiny reciprocal condition
// estimate, a Krylov solve that stops short or a large residual raises NumericalError naming
// the likely cause (free rigid-body modes, an unused dof, the Krylov method's reason).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/core/types.hpp"

namespace xefg {

/// What an iterative solve did (absent for the direct solvers).
struct IterativeSolveReport {
  std::string ksp, pc;  ///< Krylov method and preconditioner as PETSc names them ("cg", "gamg")
  std::string norm;     ///< the norm the tolerance is measured in ("unpreconditioned": ‖f − K u‖₂)
  double rtol = 0.0;    ///< stop when that norm of the residual is below rtol · the norm of f
  int max_iterations = 0;
  int iterations = 0;
  double final_relative_residual = 0.0;  ///< the Krylov method's residual norm / that of f
  int near_null_space = 0;               ///< near-null-space vectors given to the preconditioner
};

struct SolveReport {
  std::string solver;
  /// Set by the automatic choice (type = "auto"): which solver it took and why.
  std::string selection;
  std::optional<IterativeSolveReport> iterative;
  double factor_seconds = 0.0;  ///< the factorisation (direct) or the matrix copy and KSP set-up (iterative)
  double solve_seconds = 0.0;
  /// What this solve set up anew; a solver kept across solves of one sparsity pattern (Newton)
  /// reuses the rest. pattern_setup: a new pattern (the direct solvers' symbolic analysis, the
  /// PETSc matrix's preallocation). preconditioner_setup: an iterative solve (re)built its
  /// preconditioner (always for a direct solve's numeric factorisation, not reported).
  bool pattern_setup = false;
  bool preconditioner_setup = false;
  /// An iterative solver read K's own arrays instead of a copy (MatrixTraits::single_solve).
  bool matrix_in_place = false;
  double relative_residual = 0.0;
  double rcond_estimate = -1.0;  ///< CHOLMOD/UMFPACK/KLU reciprocal condition estimate (−1: n/a)
  /// κ₁(K) = ‖K‖₁ ‖K⁻¹‖₁ with ‖K⁻¹‖₁ by Hager's estimator (Hager 1984; Higham 1988, ACM TOMS
  /// 14:381), a few solves with the factor; −1 unless requested (LinearSolver::set_estimate_condition).
  double condition_estimate = -1.0;
};

/// What the caller knows of the matrix, used by the automatic choice and the diagnostics.
struct MatrixTraits {
  bool symmetric = true;
  bool positive_definite = true;  ///< false for saddle-point (multiplier) systems
  Index n_rows = 0;               ///< unknowns of the system (0: not known)
  int dim = 0;                    ///< spatial dimension of the problem (0: not known)
  /// Each solve is the last with its K, and K stays alive and unchanged through the call (a
  /// static solve): an iterative solver may read K's arrays in place instead of a copy.
  bool single_solve = false;
};

class FixedSpdSolve;

/// A solver of K u = f. One object may solve many systems: it keeps what depends only on K's
/// sparsity pattern (the direct solvers' symbolic analysis, a PETSc matrix and KSP) while the
/// pattern stays the same, and redoes it when the pattern changes (compared by a fingerprint of
/// the index arrays; a wrong reuse would be caught by check_solution's residual).
class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  /// Solves K u = f; K is a full (both triangles) square matrix.
  virtual Vector solve(const SparseMatrix& K, const Vector& f, SolveReport& report) = 0;
  [[nodiscard]] virtual std::string name() const = 0;
  /// Also estimate κ₁(K) in solve() (for symmetric K; a few extra solves).
  void set_estimate_condition(bool on) { estimate_condition_ = on; }
  /// The near-null space of the next solves' operator: orthonormal columns, one per rigid-body
  /// mode, zero on dofs that are not displacements or are constrained (rigid_body_modes.hpp);
  /// block_size groups the dofs of one node (dim, or 1 when multipliers break the grouping).
  /// Algebraic multigrid builds its coarse spaces from it; a direct solver ignores it.
  virtual void set_rigid_body_modes(const Matrix& /*modes*/, int /*block_size*/) {}
  /// Whether set_rigid_body_modes is read (callers skip building the modes otherwise).
  [[nodiscard]] virtual bool wants_rigid_body_modes() const { return false; }
  /// Whether solve() factorises symmetric indefinite matrices (an LU: UMFPACK, KLU). A saddle
  /// point of multipliers is then bordered and factorised whole; otherwise (Cholesky, Krylov) it
  /// is solved through an SPD matrix (framework/assembly/multiplier_system.hpp).
  [[nodiscard]] virtual bool factorises_indefinite() const { return false; }
  /// The counterpart of this solver for a fixed SPD matrix solved for many right-hand sides (the
  /// constraint system of explicit dynamics): CHOLMOD's factor (SpdFactorisation) for the direct
  /// solvers, a kept Krylov solve for the iterative ones. Throws NumericalError when S is not
  /// positive definite.
  [[nodiscard]] virtual std::unique_ptr<FixedSpdSolve> prepare_fixed_spd(const SparseMatrix& S) const;

 protected:
  bool estimate_condition_ = false;
};

/// A fixed symmetric positive definite matrix S, set up once, solved for many right-hand sides:
/// x = S⁻¹ b to the implementation's precision (a direct factor: round-off; an iterative solve:
/// ‖b − S x‖₂ ≤ rtol ‖b‖₂). On entry x is an initial guess that an iterative implementation
/// starts from when it has S's size (the caller's previous solution of a slowly changing b),
/// else from zero; a direct one ignores it. A solve that fails throws NumericalError.
class FixedSpdSolve {
 public:
  virtual ~FixedSpdSolve() = default;
  virtual void solve(const Vector& b, Vector& x) = 0;
  [[nodiscard]] virtual std::string name() const = 0;
  /// Krylov iterations of the solves so far (0 for a direct factor).
  [[nodiscard]] virtual long iterations() const { return 0; }
};

/// A symmetric positive definite matrix factorised once by CHOLMOD and solved for many right-hand
/// sides (a constant constraint operator in explicit dynamics). Throws NumericalError when the
/// matrix is not positive definite.
class SpdFactorisation final : public FixedSpdSolve {
 public:
  explicit SpdFactorisation(const SparseMatrix& K);
  ~SpdFactorisation() override;
  SpdFactorisation(SpdFactorisation&&) noexcept;
  SpdFactorisation& operator=(SpdFactorisation&&) noexcept;
  [[nodiscard]] Vector solve(const Vector& b) const;
  void solve(const Vector& b, Vector& x) override { x = solve(b); }
  [[nodiscard]] std::string name() const override { return "cholmod"; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// "cholmod", "umfpack", "klu", or "auto" (CHOLMOD for SPD, UMFPACK otherwise).
std::unique_ptr<LinearSolver> make_linear_solver(const std::string& name, const MatrixTraits& traits);

/// A solver for a matrix with the given traits: a solver registry entry's factory with its
/// [solver] section (read_solver), or a built-in solver by name (named_solver).
using SolverMaker = std::function<std::unique_ptr<LinearSolver>(const MatrixTraits&)>;
/// make_linear_solver(name, ·) as a SolverMaker.
SolverMaker named_solver(std::string name);

/// A fingerprint of K's sparsity pattern (size, and a hash of the compressed index arrays):
/// solvers kept across solves compare it to decide whether their pattern-dependent set-up holds.
std::uint64_t pattern_fingerprint(const SparseMatrix& K);

/// ‖K⁻¹‖₁ of a symmetric K by Hager's estimator, with `solve(b)` = K⁻¹ b (at most 5 iterations
/// and Higham's alternating-sign vector as a safeguard); a lower bound, usually within a factor 3.
double inverse_one_norm_estimate(Index n, const std::function<Vector(const Vector&)>& solve);

/// Checks a solution and throws NumericalError with a diagnostic if it is not usable: NaN, a
/// numerically singular factor, or a relative residual above 1e-6 (an iterative solve: above
/// 100 rtol, which leaves room for the gap between its own norm and the 2-norm).
void check_solution(const SparseMatrix& K, const Vector& f, const Vector& u, SolveReport& report);

}  // namespace xefg
