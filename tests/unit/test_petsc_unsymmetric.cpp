// The PETSc solvers (framework/solvers/petsc_solver.hpp) on an unsymmetric system: upwinded
// convection-diffusion on a square grid (a nonsingular M-matrix, K != Kᵀ), copied into PETSc row
// by row from Eigen's columns (PetscSolverOptions::symmetric = false). The oracle is UMFPACK's
// solution and the bound ‖u − u*‖₂/‖u*‖₂ ≤ κ₂(K) ‖f − K u‖₂/‖f‖₂ (Golub & Van Loan, Matrix
// Computations, 4th ed., Thm 2.6.2) with κ₂ from a dense SVD of the small K; the solution of Kᵀ
// lies far outside that bound, so a transposed copy cannot pass.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "framework/solvers/linear_solver.hpp"
#include "framework/solvers/petsc_solver.hpp"

namespace xefg {
namespace {

/// −Δu + c ∂u/∂x on an n × n grid of interior nodes (unit spacing), the convection upwinded from
/// the west: row (i, j) holds 4 + c on the diagonal, −1 − c west, −1 east, south and north.
SparseMatrix convection_diffusion(int n, double c) {
  std::vector<Eigen::Triplet<double>> t;
  const auto id = [n](int i, int j) { return static_cast<Index>(j * n + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Index row = id(i, j);
      t.emplace_back(row, row, 4.0 + c);
      if (i > 0) t.emplace_back(row, id(i - 1, j), -1.0 - c);
      if (i + 1 < n) t.emplace_back(row, id(i + 1, j), -1.0);
      if (j > 0) t.emplace_back(row, id(i, j - 1), -1.0);
      if (j + 1 < n) t.emplace_back(row, id(i, j + 1), -1.0);
    }
  SparseMatrix K(static_cast<Index>(n) * n, static_cast<Index>(n) * n);
  K.setFromTriplets(t.begin(), t.end());
  K.makeCompressed();
  return K;
}

struct Solved {
  Vector u;
  SolveReport report;
};

Solved solve_with(LinearSolver& solver, const SparseMatrix& K, const Vector& f) {
  Solved s;
  s.u = solver.solve(K, f, s.report);
  return s;
}

void expect_equals_umfpack(const PetscSolverOptions& o) {
  const SparseMatrix K = convection_diffusion(16, 3.0);
  const Index n = K.rows();
  Vector f(n);
  for (Index k = 0; k < n; ++k) f[k] = std::sin(0.37 * static_cast<double>(k)) + 0.5;
  MatrixTraits traits;
  traits.symmetric = false;
  traits.positive_definite = false;
  traits.n_rows = n;
  const Solved direct = solve_with(*make_linear_solver("umfpack", traits), K, f);
  const Solved iterative = solve_with(*make_petsc_solver(o), K, f);
  ASSERT_TRUE(iterative.report.iterative.has_value());
  EXPECT_EQ(iterative.report.iterative->ksp, o.ksp);
  EXPECT_EQ(iterative.report.iterative->pc, o.pc);
  EXPECT_GT(iterative.report.iterative->iterations, 0);
  const double residual = (f - K * iterative.u).norm() / f.norm();
  EXPECT_LE(residual, 10.0 * o.rtol);
  const Eigen::JacobiSVD<Matrix> svd{Matrix(K)};
  const double kappa = svd.singularValues()(0) / svd.singularValues()(n - 1);
  const double bound = kappa * residual + 1e-12;
  EXPECT_LE((iterative.u - direct.u).norm() / direct.u.norm(), bound) << "kappa_2 " << kappa;
  // The test tells K from Kᵀ: the transposed system's solution is far outside the bound.
  const SparseMatrix Kt = K.transpose();
  const Solved transposed = solve_with(*make_linear_solver("umfpack", traits), Kt, f);
  EXPECT_GT((transposed.u - direct.u).norm() / direct.u.norm(), 1e3 * bound);
}

TEST(PetscUnsymmetric, GmresHypreEqualsUmfpackOnConvectionDiffusion) {
  PetscSolverOptions o;
  o.name = "petsc-gmres-hypre";
  o.ksp = "gmres";
  o.pc = "hypre";
  o.right_preconditioning = true;
  o.symmetric = false;
  o.rtol = 1e-10;
  expect_equals_umfpack(o);
}

TEST(PetscUnsymmetric, BicgstabIluEqualsUmfpackOnConvectionDiffusion) {
  PetscSolverOptions o;
  o.name = "petsc";
  o.ksp = "bcgs";
  o.pc = "ilu";
  o.symmetric = false;
  o.rtol = 1e-10;
  expect_equals_umfpack(o);
}

}  // namespace
}  // namespace xefg
