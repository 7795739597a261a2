// Body force and unstructured (CGAL) meshes:
//  * a plane-stress bar under its own weight along x has the quadratic exact solution
//    u_x = (b/E)(L x − x²/2) − ν b y² / (2E),  u_y = −ν b (L − x) y / E,
//    (σ_xx = b (L − x), σ_yy = σ_xy = 0, ∂σ_xx/∂x + b = 0), so Q9 and T6 reproduce it to
//    round-off and Q4 converges to it;
//  * the linear patch test on a CGAL mesh of a plate with a hole, with exact tractions on
//    the hole, is passed to round-off by T3 and T6.
#include <gtest/gtest.h>

#include "framework/approx/lagrange_fe.hpp"
#include "framework/assembly/static_elasticity.hpp"
#include "framework/field/error_norms.hpp"
#include "framework/mesh/polygon_mesher.hpp"
#include "framework/mesh/structured_mesh.hpp"

namespace xefg {
namespace {

constexpr double E = 1000.0, nu = 0.3, L = 4.0, b = 2.5;

Vec<2> gravity_bar_exact(const Vec<2>& p) {
  const double x = p[0], y = p[1];
  return {b / E * (L * x - 0.5 * x * x) - nu * b * y * y / (2.0 * E), -nu * b * (L - x) * y / E};
}

double gravity_bar_error(CellType type, int nx, double perturbation = 0.15) {
  BoxSpec<2> box;
  box.origin = Vec<2>(0.0, -0.5);
  box.size = Vec<2>(L, 1.0);
  box.divisions = {nx, std::max(1, nx / 4)};
  box.cell_type = type;
  box.perturbation = perturbation;
  const Mesh<2> mesh = structured_mesh(box);
  const LagrangeFE<2> fe(mesh);
  const DofMap dofs(fe.n_basis(), 2);
  ElasticityProblem<2> p;
  p.material = IsotropicElastic{E, nu};
  p.dirichlet.push_back({"xmin", ComponentMask<2>::all(), gravity_bar_exact});
  p.body_force = [](const Vec<2>&) { return Vec<2>(b, 0.0); };
  const auto s = solve_elasticity<2>(fe, mesh, MeshGauss<2>(mesh, 6), dofs, p, BcOptions{}, SolverOptions{});
  double err = 0.0;
  for (Index i = 0; i < mesh.n_nodes(); ++i)
    err = std::max(
        err, (s.u.segment<2>(dofs.dof(i, 0)) - gravity_bar_exact(mesh.nodes[static_cast<std::size_t>(i)])).norm());
  return err / gravity_bar_exact(Vec<2>(L, 0.5)).norm();
}

TEST(BodyForce, QuadraticElementsReproduceTheGravityBar) {
  EXPECT_LT(gravity_bar_error(CellType::Q9, 8), 1e-10);
  EXPECT_LT(gravity_bar_error(CellType::T6, 8), 1e-10);
}

TEST(BodyForce, BilinearElementsConvergeToTheGravityBar) {
  // On a regular mesh (random perturbations differ between resolutions and blur the rate).
  const double coarse = gravity_bar_error(CellType::Q4, 16, 0.0), fine = gravity_bar_error(CellType::Q4, 32, 0.0);

  EXPECT_GT(coarse, 1e-6);  // not exact: the field is quadratic
  // The y² term of u_x is a bending-like mode in which Q4 suffers parasitic shear, so the
  // asymptotic O(h²) nodal rate is approached slowly: measured 1.34, 1.52, 1.63 from 8 to 64
  // cells. We require clear convergence (rate > 1.3) at 16 → 32.
  EXPECT_GT(std::log2(coarse / fine), 1.3);
}

PolygonDomain plate_with_hole() {
  PolygonDomain d;
  d.outer.vertices = {Vec<2>(0, 0), Vec<2>(2, 0), Vec<2>(2, 1), Vec<2>(0, 1)};
  d.outer.name = "outer";
  PolygonLoop hole;
  hole.name = "hole";
  for (int k = 0; k < 24; ++k) {
    const double t = 2.0 * M_PI * k / 24.0;
    hole.vertices.emplace_back(1.0 + 0.25 * std::cos(t), 0.5 + 0.25 * std::sin(t));
  }
  d.holes.push_back(hole);
  return d;
}

TEST(UnstructuredMesh, LinearPatchOnACgalPlateWithAHole) {
  for (const bool quadratic : {false, true}) {
    PolygonMeshOptions o;
    o.max_edge_length = 0.15;
    o.quadratic = quadratic;
    const Mesh<2> mesh = mesh_polygon(plate_with_hole(), o);
    const LagrangeFE<2> fe(mesh);
    const DofMap dofs(fe.n_basis(), 2);
    const Mat<2> grad = (Mat<2>() << 2e-3, -1e-3, 0.5e-3, 3e-3).finished();
    const auto linear = [grad](const Vec<2>& x) {
      return Vec<2>(1e-3 + grad.row(0).dot(x), -2e-3 + grad.row(1).dot(x));
    };
    ElasticityProblem<2> p;
    p.material = IsotropicElastic{E, nu};
    const VoigtMatrix D = p.material.first().stiffness(p.model);
    const Vec<3> s = D * Vec<3>(grad(0, 0), grad(1, 1), grad(0, 1) + grad(1, 0));
    p.dirichlet.push_back({"outer", ComponentMask<2>::all(), linear});
    p.tractions.emplace_back("hole", [s](const Vec<2>&, const Vec<2>& n) {
      return Vec<2>(s[0] * n[0] + s[2] * n[1], s[2] * n[0] + s[1] * n[1]);
    });
    const auto sol = solve_elasticity<2>(fe, mesh, MeshGauss<2>(mesh, 2), dofs, p, BcOptions{}, SolverOptions{});
    double err = 0.0;
    for (Index i = 0; i < mesh.n_nodes(); ++i)
      err = std::max(err, (sol.u.segment<2>(dofs.dof(i, 0)) - linear(mesh.nodes[static_cast<std::size_t>(i)])).norm());
    EXPECT_LT(err / linear(Vec<2>(2, 1)).norm(), 1e-10) << (quadratic ? "T6" : "T3");
  }
}

}  // namespace
}  // namespace xefg
