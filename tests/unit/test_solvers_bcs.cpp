// SuiteSparse solvers agree with each other; the four essential-BC methods agree on the
// cantilever; singular systems stop with a diagnostic instead of returning NaN.
#include <gtest/gtest.h>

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
