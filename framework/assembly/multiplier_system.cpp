#include "framework/assembly/multiplier_system.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/core/error.hpp"
#include "framework/solvers/linear_solver.hpp"

namespace xefg {

void append_multiplier_rows(LinearSystem& sys, const SparseMatrix& G, const Vector& q) {
  const Index n_field = sys.K.rows();
  const Index n_mult = G.rows();
  if (G.cols() != n_field || q.size() != n_mult) throw Error("append_multiplier_rows: G or q does not fit K");
  // [K Gᵀ; G 0] built column by column (CSC, rows sorted): column j < n holds K's column j,
  // then G's column j shifted below K; column n + r holds row r of G. The rows stay sorted
  // because K's are (make_matrix and Eigen's sparse products sort them).
  const SparseMatrix Gt = G.transpose();
  sys.K.makeCompressed();
  const Index n_all = n_field + n_mult;
  SparseMatrix A(n_all, n_all);
  A.resizeNonZeros(sys.K.nonZeros() + 2 * G.nonZeros());
  Index* outer = A.outerIndexPtr();
  Index* inner = A.innerIndexPtr();
  double* value = A.valuePtr();
  Index pos = 0;
  auto append = [&](const SparseMatrix& M, Index col, Index row_shift) {
    for (SparseMatrix::InnerIterator it(M, col); it; ++it, ++pos) {
      inner[pos] = it.row() + row_shift;
      value[pos] = it.value();
    }
  };
  for (Index j = 0; j < n_field; ++j) {
    outer[j] = pos;
    append(sys.K, j, 0);
    append(G, j, n_field);
  }
  for (Index r = 0; r < n_mult; ++r) {
    outer[n_field + r] = pos;
    append(Gt, r, 0);
  }
  outer[n_all] = pos;
  sys.K = std::move(A);
  Vector f(n_all);
  f.head(n_field) = sys.f;
  f.tail(n_mult) = q;
  sys.f = std::move(f);
  sys.positive_definite = false;
}

Vector solve_symmetric_system(const LinearSystem& sys, const SolverMaker& make, int dim, std::string& solver_name) {
  MatrixTraits traits;
  traits.symmetric = true;
  traits.positive_definite = sys.positive_definite;
  traits.n_rows = sys.K.rows();
  traits.dim = dim;
  const auto linear = make(traits);
  SolveReport report;
  Vector solution = linear->solve(sys.K, sys.f, report);
  check_solution(sys.K, sys.f, solution, report);
  solver_name = report.solver.empty() ? linear->name() : report.solver;
  return solution;
}

namespace {

/// The residuals of a solution: equilibrium ‖K u + Gᵀλ − f‖ over the largest of ‖f‖, ‖K u‖ and
/// ‖Gᵀλ‖ (a prescribed value without load has f = 0), and the constraints ‖G u − q‖ / (‖G‖ ‖u‖).
void measure_residuals(const SparseMatrix& K, const Vector& f, const SparseMatrix& G, const Vector& q,
                       ConstrainedSolution& out) {
  const Vector ku = K * out.u, g_lambda = G.transpose() * out.lambda;
  const double scale = std::max({f.norm(), ku.norm(), g_lambda.norm()});
  out.residual = scale > 0.0 ? (ku + g_lambda - f).norm() / scale : 0.0;
  const double u_norm = out.u.norm(), g_norm = G.norm();
  out.violation = u_norm > 0.0 && g_norm > 0.0 ? (G * out.u - q).norm() / (g_norm * u_norm) : (G * out.u - q).norm();
}

/// One augmented-Lagrangian Schur solve of K u + Gᵀλ = f, G u = q at the augmentation γ, with one
/// step of iterative refinement (the same solve on the residuals); out.residual and
/// out.violation measure the result.
ConstrainedSolution schur_solve(const SparseMatrix& K, const Vector& f, const SparseMatrix& G, const SparseMatrix& Gt,
                                const SparseMatrix& GtG, const Vector& q, double gamma, const SolverMaker& make,
                                int dim) {
  ConstrainedSolution out;
  out.gamma = gamma;
  const SparseMatrix A = K + gamma * GtG;
  MatrixTraits traits;
  traits.symmetric = true;
  traits.positive_definite = true;
  traits.n_rows = A.rows();
  traits.dim = dim;
  const auto factor = make(traits)->prepare_fixed_spd(A);
  out.solver = factor->name();
  const Index m = G.rows();
  Vector w(A.rows()), Sp(m);
  // (u, λ) for the right-hand sides (fv, qv): u0 = A⁻¹(fv + γ Gᵀ qv), CG on S λ = G u0 − qv
  // (S p = G A⁻¹ Gᵀ p), then u = A⁻¹(fv + γ Gᵀ qv − Gᵀ λ).
  const auto solve_once = [&](const Vector& fv, const Vector& qv, Vector& u, Vector& lambda) {
    const Vector rhs = fv + gamma * (Gt * qv);
    u.resize(A.rows());
    factor->solve(rhs, u);
    lambda = Vector::Zero(m);
    Vector r = G * u - qv, p = r;
    double rr = r.squaredNorm();
    const double tolerance = 1e-13 * std::max(std::max(std::sqrt(rr), qv.norm()), 1e-300);
    const int max_iterations = static_cast<int>(2 * m) + 10;  // CG ends in m steps in exact arithmetic
    for (int it = 0; std::sqrt(rr) > tolerance && it < max_iterations; ++it) {
      factor->solve(Gt * p, w);
      Sp = G * w;
      const double pSp = p.dot(Sp);
      if (!(pSp > 0.0)) break;  // the rest of r lies in S's null space (round-off of redundant rows)
      const double alpha = rr / pSp;
      lambda += alpha * p;
      r -= alpha * Sp;
      const double rr_next = r.squaredNorm();
      p = r + (rr_next / rr) * p;
      rr = rr_next;
      ++out.iterations;
    }
    factor->solve(rhs - Gt * lambda, u);
  };
  solve_once(f, q, out.u, out.lambda);
  Vector du, dlambda;
  solve_once(f - K * out.u - Gt * out.lambda, q - G * out.u, du, dlambda);
  out.u += du;
  out.lambda += dlambda;
  measure_residuals(K, f, G, q, out);
  return out;
}

}  // namespace

ConstrainedSolution solve_constrained(const SparseMatrix& K, const Vector& f, const SparseMatrix& G, const Vector& q,
                                      const SolverMaker& make, int dim) {
  if (G.cols() != K.cols() || q.size() != G.rows() || f.size() != K.rows())
    throw Error("solve_constrained: G, q or f does not fit K");
  const SparseMatrix Gt = G.transpose();
  const SparseMatrix GtG = Gt * G;
  const double diag_k = K.diagonal().cwiseAbs().mean(), diag_g = GtG.diagonal().cwiseAbs().sum();
  const Index touched = (GtG.diagonal().array() != 0.0).count();
  const double unit = touched > 0 && diag_g > 0.0 ? diag_k / (diag_g / static_cast<double>(touched)) : 0.0;
  // γ = c mean diag K / mean diag GᵀG: large enough to cluster S's spectrum (fewer iterations),
  // small enough that A keeps K's digits. c = 100 first (the shells: the bordered solve's u to
  // 1e-10 in 5 … 15 iterations); nearly redundant rows (the plate's slope multipliers) leave S a
  // spread of tiny eigenvalues that CG does not resolve there, and a larger γ clusters them.
  // When no γ converges, or A is not positive definite (K indefinite: a Nitsche term below its
  // stability bound), the bordered LU is the last resort; its solver name says so in the summary.
  std::ostringstream tried;
  for (const double c : {1e2, 1e4, 1e6}) {
    tried << (tried.tellp() > 0 ? "; " : "") << "gamma " << c << " x mean diag K / mean diag G^T G: ";
    try {
      ConstrainedSolution out = schur_solve(K, f, G, Gt, GtG, q, c * unit, make, dim);
      if (out.residual < 1e-9 && out.violation < 1e-9) return out;
      tried << "equilibrium residual " << out.residual << ", constraint residual " << out.violation << " after "
            << out.iterations << " conjugate-gradient iterations";
    } catch (const NumericalError& e) {
      tried << e.what();
    }
  }
  LinearSystem bordered;
  bordered.K = K;
  bordered.f = f;
  bordered.n_field_dofs = K.rows();
  try {
    ConstrainedSolution out = solve_with_multipliers(bordered, G, q, named_solver("umfpack"), dim);
    if (out.residual < 1e-9 && out.violation < 1e-9) return out;
    tried << "; the bordered LU: equilibrium residual " << out.residual << ", constraint residual " << out.violation;
  } catch (const NumericalError& e) {
    tried << "; the bordered LU: " << e.what();
  } catch (const InputError& e) {  // the memory guard refuses the factor of an oversized system
    tried << "; the bordered LU: " << e.what();
  }
  throw NumericalError("the constrained solve did not converge on the multipliers' Schur complement (" +
                       std::to_string(G.rows()) + " rows; " + tried.str() +
                       "); likely cause: inconsistent or nearly redundant constraints (two conditions contradicting "
                       "each other on one edge, or more multiplier rows than the approximation's trace carries)");
}

ConstrainedSolution solve_with_multipliers(const LinearSystem& sys, const SparseMatrix& G, const Vector& q,
                                           const SolverMaker& make, int dim) {
  MatrixTraits spd;
  spd.n_rows = sys.K.rows();
  spd.dim = dim;
  if (!make(spd)->factorises_indefinite()) return solve_constrained(sys.K, sys.f, G, q, make, dim);
  LinearSystem bordered = sys;
  append_multiplier_rows(bordered, G, q);
  ConstrainedSolution out;
  const Vector solution = solve_symmetric_system(bordered, make, dim, out.solver);
  const Index n = sys.K.rows();
  out.u = solution.head(n);
  out.lambda = solution.tail(G.rows());
  measure_residuals(sys.K, sys.f, G, q, out);
  return out;
}

}  // namespace xefg
