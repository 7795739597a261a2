// The multiplier solves of framework/assembly/multiplier_system.hpp on a free-free spring chain
// (K singular: the rigid translation) held at its first node: u_i = i F / k under the end force F,
// the support's force −F. The augmented-Lagrangian Schur solve against the closed form and against the
// bordered LU, with redundant rows (which make the bordered matrix singular) and contradicting ones.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "framework/assembly/multiplier_system.hpp"
#include "framework/core/error.hpp"

namespace xefg {
namespace {

constexpr int n = 12;
constexpr double k = 3.0, force = 2.0;

LinearSystem spring_chain() {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i + 1 < n; ++i) {
    t.emplace_back(i, i, k), t.emplace_back(i + 1, i + 1, k);
    t.emplace_back(i, i + 1, -k), t.emplace_back(i + 1, i, -k);
  }
  LinearSystem sys;
  sys.K.resize(n, n);
  sys.K.setFromTriplets(t.begin(), t.end());
  sys.f = Vector::Zero(n);
  sys.f[n - 1] = force;
  sys.n_field_dofs = n;
  return sys;
}

/// Rows of G (each a list of (dof, coefficient)) and their right-hand sides.
SparseMatrix rows_matrix(const std::vector<std::vector<std::pair<int, double>>>& rows) {
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (const auto& [dof, c] : rows[r]) t.emplace_back(static_cast<int>(r), dof, c);
  SparseMatrix G(static_cast<Index>(rows.size()), n);
  G.setFromTriplets(t.begin(), t.end());
  return G;
}

void expect_chain_solution(const ConstrainedSolution& s, const SparseMatrix& G) {
  for (int i = 0; i < n; ++i) EXPECT_NEAR(s.u[i], i * force / k, 1e-12 * n * force / k) << i;
  // Gᵀλ = f − K u is unique, whatever λ: k (u_1 − u_0) = F at the held node (the support's
  // force on the chain is −Gᵀλ = −F).
  const Vector g_lambda = G.transpose() * s.lambda;
  EXPECT_NEAR(g_lambda[0], force, 1e-12 * force);
  EXPECT_LT(s.residual, 1e-12);
  EXPECT_LT(s.violation, 1e-12);
}

TEST(MultiplierSystem, TheSchurSolveOfTheAugmentedSystemIsTheClosedFormAndTheBorderedSolve) {
  const LinearSystem sys = spring_chain();
  const SparseMatrix G = rows_matrix({{{0, 1.0}}});
  const Vector q = Vector::Zero(1);
  const ConstrainedSolution schur = solve_with_multipliers(sys, G, q, named_solver("cholmod"), 1);
  const ConstrainedSolution bordered = solve_with_multipliers(sys, G, q, named_solver("umfpack"), 1);
  EXPECT_EQ(schur.solver, "cholmod");
  EXPECT_GT(schur.gamma, 0.0);
  EXPECT_GE(schur.iterations, 1);
  expect_chain_solution(schur, G);
  expect_chain_solution(bordered, G);
  EXPECT_NEAR(schur.lambda[0], bordered.lambda[0], 1e-12 * force);
}

TEST(MultiplierSystem, APrescribedValueShiftsTheChainInBothSolves) {
  // u_0 = 0.5 through a row with coefficient 2 (2 u_0 = 1): u_i = 0.5 + i F / k.
  const LinearSystem sys = spring_chain();
  const SparseMatrix G = rows_matrix({{{0, 2.0}}});
  const Vector q = Vector::Constant(1, 1.0);
  for (const char* solver : {"cholmod", "umfpack"}) {
    const ConstrainedSolution s = solve_with_multipliers(sys, G, q, named_solver(solver), 1);
    EXPECT_EQ(s.solver, solver);  // the Schur solve itself, not its fallback to the bordered LU
    for (int i = 0; i < n; ++i) EXPECT_NEAR(s.u[i], 0.5 + i * force / k, 1e-12 * n * force / k) << solver << " " << i;
    EXPECT_NEAR((G.transpose() * s.lambda)[0], force, 1e-12 * force) << solver;
  }
}

TEST(MultiplierSystem, APrescribedValueWithoutLoadIsCheckedAgainstTheInternalForces) {
  // f = 0, u_0 = 0 and u_{n-1} = 1: the chain stretched uniformly, u_i = i / (n − 1); the
  // equilibrium residual is relative to ‖K u‖ (‖f‖ = 0).
  LinearSystem sys = spring_chain();
  sys.f.setZero();
  const SparseMatrix G = rows_matrix({{{0, 1.0}}, {{n - 1, 1.0}}});
  Vector q(2);
  q << 0.0, 1.0;
  for (const char* solver : {"cholmod", "umfpack"}) {
    const ConstrainedSolution s = solve_with_multipliers(sys, G, q, named_solver(solver), 1);
    EXPECT_EQ(s.solver, solver);  // the Schur solve itself, not its fallback to the bordered LU
    for (int i = 0; i < n; ++i) EXPECT_NEAR(s.u[i], i / (n - 1.0), 1e-12) << solver << " " << i;
    EXPECT_LT(s.residual, 1e-12) << solver;
    EXPECT_NEAR(s.lambda[1], -k / (n - 1.0), 1e-12 * k) << solver;  // the end's spring force
  }
}

TEST(MultiplierSystem, RedundantRowsGiveTheUniqueDisplacementWhereTheBorderedMatrixIsSingular) {
  // u_0 = 0 three times over (twice scaled): the rows are dependent, the bordered matrix singular.
  const LinearSystem sys = spring_chain();
  const SparseMatrix G = rows_matrix({{{0, 1.0}}, {{0, 2.0}}, {{0, -0.5}}});
  const Vector q = Vector::Zero(3);
  const ConstrainedSolution schur = solve_with_multipliers(sys, G, q, named_solver("cholmod"), 1);
  EXPECT_EQ(schur.solver, "cholmod");
  expect_chain_solution(schur, G);
  // The minimum-norm multipliers: λ parallel to the rows' coefficients (1, 2, −0.5).
  EXPECT_NEAR(schur.lambda[1] / schur.lambda[0], 2.0, 1e-9);
  EXPECT_NEAR(schur.lambda[2] / schur.lambda[0], -0.5, 1e-9);
  EXPECT_THROW((void)solve_with_multipliers(sys, G, q, named_solver("umfpack"), 1), NumericalError);
}

TEST(MultiplierSystem, ContradictingRowsAreANumericalErrorNamingTheResiduals) {
  const LinearSystem sys = spring_chain();
  const SparseMatrix G = rows_matrix({{{0, 1.0}}, {{0, 1.0}}});
  Vector q(2);
  q << 0.0, 1.0;  // u_0 = 0 and u_0 = 1
  try {
    (void)solve_with_multipliers(sys, G, q, named_solver("cholmod"), 1);
    ADD_FAILURE() << "no error";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("constraint residual"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace xefg
