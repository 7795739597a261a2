// SuiteSparse solvers agree with each other; the four essential-BC methods agree on the
// cantilever; singular systems stop with a diagnostic instead of returning NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Cholesky>

#include "apps/cantilever/cantilever.hpp"
#include "framework/approx/lagrange_fe.hpp"
#include "framework/assembly/static_elasticity.hpp"
#include "framework/core/error.hpp"
#include "framework/mesh/structured_mesh.hpp"

namespace xefg {
namespace {

struct Beam {
  Mesh<2> mesh;
  std::unique_ptr<LagrangeFE<2>> fe;
  std::unique_ptr<DofMap> dofs;
  ElasticityProblem<2> problem;
  Beam(int nx, int ny, bool fixed) {
    BoxSpec<2> box;
    box.size = Vec<2>(10.0, 1.0);
    box.divisions = {nx, ny};
    box.perturbation = 0.2;
    mesh = structured_mesh(box);
    fe = std::make_unique<LagrangeFE<2>>(mesh);
    dofs = std::make_unique<DofMap>(fe->n_basis(), 2);
    problem.material = IsotropicElastic{1000.0, 0.3};
    if (fixed) problem.dirichlet.push_back({"xmin"});
    problem.tractions.emplace_back("xmax", [](const Vec<2>&, const Vec<2>&) { return Vec<2>(0.0, -1.0); });
  }
  ElasticitySolution solve(const std::string& solver, std::string method = "direct") const {
    BcOptions bc;
    bc.method = method;
    SolverOptions so;
    so.solver = solver;
    return solve_elasticity<2>(*fe, mesh, MeshGauss<2>(mesh, 3), *dofs, problem, bc, so);
  }
};

TEST(Solvers, CholmodUmfpackAndKluAgree) {
  const Beam beam(40, 4, true);
  const Vector u_chol = beam.solve("cholmod").u;
  const Vector u_umf = beam.solve("umfpack").u;
  const Vector u_klu = beam.solve("klu").u;
  EXPECT_LT((u_chol - u_umf).norm() / u_chol.norm(), 1e-10);
  EXPECT_LT((u_chol - u_klu).norm() / u_chol.norm(), 1e-10);
}

// CHOLMOD orders a matrix of dense b × b node blocks by AMD on its node graph (b = 2, 3) and any
// other by its own AMD on the dofs: both solve as a dense Cholesky does, for blocked matrices
// (a 2D grid Laplacian ⊗ a b × b SPD block) and for a tridiagonal chain, which has no blocks.
TEST(Solvers, CholmodOnNodeBlocksAndOnScalarsSolvesAsDenseCholesky) {
  const auto grid_laplacian = [](int m) {  // m × m nodes, 5-point stencil, shifted SPD
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) {
        const int a = i * m + j;
        t.emplace_back(a, a, 4.5);
        if (i + 1 < m) t.emplace_back(a, a + m, -1.0), t.emplace_back(a + m, a, -1.0);
        if (j + 1 < m) t.emplace_back(a, a + 1, -1.0), t.emplace_back(a + 1, a, -1.0);
      }
    SparseMatrix L(m * m, m * m);
    L.setFromTriplets(t.begin(), t.end());
    return L;
  };
  std::vector<SparseMatrix> systems;
  for (const int b : {2, 3}) {
    const SparseMatrix L = grid_laplacian(9);
    Matrix block = Matrix::Identity(b, b) * 2.0;
    block(0, b - 1) = block(b - 1, 0) = 0.5;
    std::vector<Eigen::Triplet<double>> t;
    for (Index j = 0; j < L.outerSize(); ++j)
      for (SparseMatrix::InnerIterator it(L, j); it; ++it)
        for (int k = 0; k < b; ++k)
          for (int l = 0; l < b; ++l)
            t.emplace_back(static_cast<Index>(it.row() * b + k), static_cast<Index>(j * b + l),
                           it.value() * block(k, l) + (it.row() == j && k == l ? 1.0 : 0.0));
    SparseMatrix K(L.rows() * b, L.cols() * b);
    K.setFromTriplets(t.begin(), t.end());
    systems.push_back(K);
  }
  {
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < 60; ++i) {
      t.emplace_back(i, i, 3.0);
      if (i + 1 < 60) t.emplace_back(i, i + 1, -1.0), t.emplace_back(i + 1, i, -1.0);
    }
    SparseMatrix K(60, 60);
    K.setFromTriplets(t.begin(), t.end());
    systems.push_back(K);
  }
  for (const SparseMatrix& K : systems) {
    Vector f(K.rows());
    for (Index i = 0; i < K.rows(); ++i) f[i] = std::sin(0.37 * static_cast<double>(i)) + 0.1;
    const Vector dense = Eigen::LLT<Matrix>(Matrix(K)).solve(f);
    SolveReport report;
    const Vector u = make_linear_solver("cholmod", {})->solve(K, f, report);
    EXPECT_LT((u - dense).norm() / dense.norm(), 1e-13) << K.rows() << " unknowns";
    EXPECT_TRUE(report.pattern_setup);
  }
}

TEST(Solvers, SaddlePointSystemsUseLuAndAgree) {
  const Beam beam(40, 4, true);
  const auto umf = beam.solve("umfpack", "lagrange");
  const auto klu = beam.solve("klu", "lagrange");
  const auto automatic = beam.solve("auto", "lagrange");
  EXPECT_EQ(automatic.report.solver, "umfpack");
  EXPECT_LT((umf.u - klu.u).norm() / umf.u.norm(), 1e-10);
  EXPECT_THROW(beam.solve("cholmod", "lagrange"), InputError);
}

TEST(Solvers, FreeRigidModesGiveADiagnosticNotNaN) {
  const Beam beam(10, 2, false);
  for (const std::string s : {"cholmod", "umfpack", "klu"}) {
    try {
      beam.solve(s);
      FAIL() << s << " returned a solution for a singular system";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("rigid-body modes"), std::string::npos) << e.what();
    }
  }
}

TEST(Solvers, UnknownSolverListsTheKnownOnes) {
  try {
    make_linear_solver("pardiso", {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("known: auto, cholmod, klu, umfpack"), std::string::npos);
  }
}

// The four methods impose the same condition differently: direct interpolates g at the
// nodes, Lagrange projects it in L2 on the trace space, Nitsche and penalty weakly. All are
// O(h²)-accurate in displacement, so on the same mesh they differ by less than the
// discretisation error itself. The tolerance is therefore the direct method's own tip error
// (|1 − ratio|), which is 1.7e-2 at 20×8... we use 20×5 Q4 and compare with 0.5 × that error,
// i.e. the methods must agree to better than half the discretisation error.
TEST(EssentialBcs, AllMethodsAgreeOnTheCantilever) {
  apps::CantileverOptions o;
  o.nx = 20;
  o.ny = 8;
  const double direct = apps::run_cantilever(o).tip_deflection_ratio;
  const double discretisation_error = std::abs(1.0 - direct);
  ASSERT_GT(discretisation_error, 1e-3);
  for (const std::string m : {"penalty", "lagrange", "nitsche"}) {
    o.bc.method = m;
    const double ratio = apps::run_cantilever(o).tip_deflection_ratio;
    EXPECT_LT(std::abs(ratio - direct), 0.5 * discretisation_error) << m;
  }
}

}  // namespace
}  // namespace xefg
