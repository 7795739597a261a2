// The linear displacement patch test of EFG's essential-BC methods with SCNI (issue 11,
// finding 3): u = a linear field imposed on the whole boundary of a perturbed square. The
// oracle is the linear field itself; the transformation method's oracle is a dense solve of
// the collocation-multiplier system it is equivalent to, written here from the shape-function
// values alone.
//   lagrange, nitsche  exact (the boundary terms use SCNI's own edge points): 1e-10
//   penalty            O(1/β) towards exact: the error falls with the factor, no floor
//   transformation     inconsistent with a non-interpolating basis (its test functions do
//                      not vanish on Γ_u between nodes): not exact, but exactly the
//                      collocation solution
#include <gtest/gtest.h>

#include <cmath>

#include "framework/assembly/assembler.hpp"
#include "framework/assembly/linear_elasticity.hpp"
#include "framework/assembly/static_elasticity.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "meshfree/efg/mls.hpp"
#include "meshfree/efg/nodal_integration.hpp"

namespace xefg {
namespace {

Vec<2> linear_field(const Vec<2>& x) {
  return {1e-3 * x[0] + 2e-3 * x[1], -1e-3 * x[0] + 3e-3 * x[1] + 1e-3};
}

struct Patch {
  Mesh<2> mesh;
  std::unique_ptr<Mls<2>> mls;
  std::unique_ptr<NodalIntegration> scni;
  DofMap dofs;
  ElasticityProblem<2> problem;

  explicit Patch(double perturbation, int n = 8)
      : mesh([&] {
          BoxSpec<2> box;
          box.divisions = {n, n};
          box.perturbation = perturbation;
          box.seed = 3;
          return structured_mesh(box);
        }()),
        mls(Mls<2>::on_mesh_nodes(mesh, MlsOptions{})),
        scni(std::make_unique<NodalIntegration>(mesh, true)),
        dofs(mls->n_basis(), 2) {
    problem.model = ElasticModel::PlaneStrain;
    problem.material = IsotropicElastic{1.0, 0.25};
    for (const char* side : {"xmin", "xmax", "ymin", "ymax"})
      problem.dirichlet.push_back({side, ComponentMask<2>::all(), linear_field});
  }

  ElasticitySolution solve(const std::string& method, double penalty_factor = 1e7) const {
    BcOptions bc;
    bc.method = method;
    bc.penalty_factor = penalty_factor;
    return solve_elasticity<2>(*mls, mesh, *scni, dofs, problem, bc, SolverOptions{});
  }

  /// max |u_h − u| / max |u| over the nodes and the cell centres.
  [[nodiscard]] double max_error(const Vector& u) const {
    std::vector<Vec<2>> points = mesh.nodes;
    for (Index c = 0; c < mesh.n_cells(); ++c) {
      Vec<2> centre = Vec<2>::Zero();
      for (const Index v : mesh.cell_nodes(c)) centre += 0.25 * mesh.nodes[static_cast<std::size_t>(v)];
      points.push_back(centre);
    }
    double error = 0.0, scale = 0.0;
    ShapeSet<2> s;
    for (const Vec<2>& x : points) {
      mls->evaluate(x, {}, s);
      Vec<2> uh = Vec<2>::Zero();
      for (int a = 0; a < s.size(); ++a)
        for (int k = 0; k < 2; ++k)
          uh[k] += s.values[static_cast<std::size_t>(a)] * u[dofs.dof(s.ids[static_cast<std::size_t>(a)], k)];
      error = std::max(error, (uh - linear_field(x)).cwiseAbs().maxCoeff());
      scale = std::max(scale, linear_field(x).cwiseAbs().maxCoeff());
    }
    return error / scale;
  }
};

TEST(EfgBcPatch, LagrangeAndNitscheReproduceTheLinearFieldWithScni) {
  for (const double perturbation : {0.0, 0.3}) {
    const Patch patch(perturbation);
    for (const char* method : {"lagrange", "nitsche"})
      EXPECT_LT(patch.max_error(patch.solve(method).u), 1e-10) << method << " perturbation " << perturbation;
  }
}

TEST(EfgBcPatch, PenaltyConvergesToTheLinearFieldAsTheFactorGrows) {
  // Consistent boundary points: (K + βP) δ = −r with r in the range of P, so δ → 0 as β → ∞
  // (an inconsistent boundary rule leaves a floor near 1e-6 instead).
  const Patch patch(0.3);
  double previous = 1.0;
  for (const double factor : {1e3, 1e5, 1e7, 1e9}) {
    const double e = patch.max_error(patch.solve("penalty", factor).u);
    EXPECT_LT(e, 0.5 * previous) << "factor " << factor;
    previous = e;
  }
  EXPECT_LT(previous, 1e-7);
}

TEST(EfgBcPatch, TransformationIsTheCollocationSolution) {
  const Patch patch(0.3);
  const Vector u = patch.solve("transformation").u;
  // Oracle: [K Λᵀ; Λ 0] [u; μ] = [0; g] with Λ the shape-function values at the boundary nodes
  // (Σ_I φ_I(x_J) u_I = g(x_J)), solved dense.
  Assembler<2> assembler(*patch.mls, patch.dofs, 1);
  assembler.build_pattern({patch.scni.get()});
  SparseMatrix K = assembler.make_matrix();
  assembler.add(*patch.scni, LinearElasticity<2>(patch.problem.model, patch.problem.material.first()), &K, nullptr);
  std::vector<Index> boundary;
  for (const auto& c : patch.problem.dirichlet)
    for (const Index node : patch.mesh.boundary_nodes(c.boundary)) boundary.push_back(node);
  std::sort(boundary.begin(), boundary.end());
  boundary.erase(std::unique(boundary.begin(), boundary.end()), boundary.end());
  const Index n = K.rows(), m = 2 * static_cast<Index>(boundary.size());
  Matrix A = Matrix::Zero(n + m, n + m);
  A.topLeftCorner(n, n) = Matrix(K);
  Vector rhs = Vector::Zero(n + m);
  ShapeSet<2> s;
  for (std::size_t j = 0; j < boundary.size(); ++j) {
    const Vec<2>& x = patch.mesh.nodes[static_cast<std::size_t>(boundary[j])];
    patch.mls->evaluate(x, {}, s);
    for (int k = 0; k < 2; ++k) {
      const Index row = n + 2 * static_cast<Index>(j) + k;
      for (int a = 0; a < s.size(); ++a) {
        const Index col = patch.dofs.dof(s.ids[static_cast<std::size_t>(a)], k);
        A(row, col) = A(col, row) = s.values[static_cast<std::size_t>(a)];
      }
      rhs[row] = linear_field(x)[k];
    }
  }
  const Vector oracle = A.fullPivLu().solve(rhs).head(n);
  EXPECT_LT((u - oracle).norm() / oracle.norm(), 1e-10);
  // Not exact: the known inconsistency (tens of 1e-4 on this patch), and not wild.
  const double e = patch.max_error(u);
  EXPECT_GT(e, 1e-6);
  EXPECT_LT(e, 1e-2);
}

}  // namespace
}  // namespace xefg
