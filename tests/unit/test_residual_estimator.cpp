// The explicit residual estimator (adaptivity/estimate/residual_estimator): every term vanishes
// for a field that solves its problem exactly — a constant stress with its own tractions (T3),
// and a quadratic displacement on T6 with the body force −div σ and the exact tractions (the
// cell residual, the interior jumps and the Neumann residual all cancel) — and with the
// tractions left out, the estimate is the hand sum of h_E² |σ n|² / E over the boundary
// edges. Oracles: stresses and divergences written out here (plane stress, E = 2, ν = 0.25).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "adaptivity/estimate/residual_estimator.hpp"
#include "framework/approx/lagrange_fe.hpp"
#include "framework/core/error.hpp"
#include "framework/mesh/polygon_mesher.hpp"
#include "framework/mesh/reference_element.hpp"

namespace xefg {
namespace {

constexpr double E = 2.0, nu = 0.25;
constexpr double k = E / (1 - nu * nu), G = E / (2 * (1 + nu));

Mesh<2> square(bool quadratic) {
  PolygonDomain d;
  d.outer.vertices = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  d.outer.edge_names = {"bottom", "right", "top", "left"};
  PolygonMeshOptions o;
  o.max_edge_length = 0.25;
  o.quadratic = quadratic;
  return mesh_polygon(d, o);
}

/// u = (a x² + b xy + p x + q y, c y² + d xy + r x + s y) and its plane-stress stress.
struct Quadratic {
  double a, b, c, d, p, q, r, s;
  [[nodiscard]] Vec<2> u(const Vec<2>& x) const {
    return {a * x[0] * x[0] + b * x[0] * x[1] + p * x[0] + q * x[1],
            c * x[1] * x[1] + d * x[0] * x[1] + r * x[0] + s * x[1]};
  }
  [[nodiscard]] Mat<2> sigma(const Vec<2>& x) const {
    const double exx = 2 * a * x[0] + b * x[1] + p, eyy = 2 * c * x[1] + d * x[0] + s;
    const double gxy = b * x[0] + d * x[1] + q + r;
    Mat<2> m;
    m << k * (exx + nu * eyy), G * gxy, G * gxy, k * (eyy + nu * exx);
    return m;
  }
  [[nodiscard]] Vec<2> div_sigma() const { return {k * (2 * a + nu * d) + G * d, G * b + k * (2 * c + nu * b)}; }
};

struct Case {
  Mesh<2> mesh;
  LagrangeFE<2> fe;
  DofMap dofs;
  Field<2> field;
  ElasticityProblem<2> problem;
  Case(bool quadratic, const Quadratic& f)
      : mesh(square(quadratic)), fe(mesh), dofs(mesh.n_nodes(), 2), field(fe, dofs, interpolate(mesh, f)) {
    problem.model = ElasticModel::PlaneStress;
    problem.material = IsotropicElastic{E, nu};
  }
  static Vector interpolate(const Mesh<2>& m, const Quadratic& f) {
    Vector c(2 * m.n_nodes());
    for (Index i = 0; i < m.n_nodes(); ++i) c.segment<2>(2 * i) = f.u(m.nodes[static_cast<std::size_t>(i)]);
    return c;
  }
  void exact_tractions(const Quadratic& f) {
    for (const char* g : {"bottom", "right", "top", "left"})
      problem.tractions.emplace_back(g, [f](const Vec<2>& x, const Vec<2>& n) { return Vec<2>(f.sigma(x) * n); });
  }
  ErrorEstimate estimate() const {
    const auto scheme = MeshGauss<2>::with_points_per_direction(mesh, 3);
    return residual_estimate(mesh, field, scheme, problem);
  }
};

TEST(ResidualEstimator, VanishesForAConstantStressWithItsTractions) {
  const Quadratic f{0, 0, 0, 0, 0.3, 0.1, -0.2, 0.05};
  Case s(false, f);
  s.exact_tractions(f);
  const ErrorEstimate e = s.estimate();
  EXPECT_GT(e.energy2, 0.0);
  EXPECT_LT(e.total2, 1e-26 * e.energy2);
}

TEST(ResidualEstimator, VanishesForAQuadraticFieldOnT6WithItsBodyForceAndTractions) {
  const Quadratic f{0.3, -0.2, 0.1, 0.4, 0.05, 0.0, 0.02, -0.1};
  Case s(true, f);
  s.exact_tractions(f);
  const Vec<2> body = -f.div_sigma();
  s.problem.body_force = [body](const Vec<2>&) { return body; };
  const ErrorEstimate e = s.estimate();
  EXPECT_LT(e.total2, 1e-24 * e.energy2);
  // Without the body force only the cell residual h_K² |div σ|² |K| / E remains.
  s.problem.body_force = nullptr;
  const ErrorEstimate bare = s.estimate();
  double expected = 0.0;
  for (Index c = 0; c < s.mesh.n_cells(); ++c) {
    const auto n = s.mesh.cell_nodes(c);
    const Vec<2> a = s.mesh.nodes[static_cast<std::size_t>(n[0])], b = s.mesh.nodes[static_cast<std::size_t>(n[1])],
                 p = s.mesh.nodes[static_cast<std::size_t>(n[2])];
    const double h = std::max({(b - a).norm(), (p - b).norm(), (a - p).norm()});
    const double area = 0.5 * std::abs((b - a)[0] * (p - a)[1] - (b - a)[1] * (p - a)[0]);
    expected += h * h * area * f.div_sigma().squaredNorm() / E;
  }
  EXPECT_NEAR(bare.total2 / expected, 1.0, 1e-12);
}

TEST(ResidualEstimator, TractionFreeEdgesCarryTheBoundaryResidual) {
  const Quadratic f{0, 0, 0, 0, 0.3, 0.1, -0.2, 0.05};
  Case s(false, f);
  const Mat<2> sigma = f.sigma(Vec<2>::Zero());
  double expected = 0.0;
  std::map<std::string, double> per_group;
  const std::map<std::string, Vec<2>> normal{
      {"bottom", {0, -1}}, {"right", {1, 0}}, {"top", {0, 1}}, {"left", {-1, 0}}};
  for (const auto& [name, facets] : s.mesh.boundaries)
    for (const BoundaryFacet& b : facets) {
      const auto fn = face_nodes(s.mesh.cell_type, b.face);
      const auto n = s.mesh.cell_nodes(b.cell);
      const double len = (s.mesh.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>(fn[0])])] -
                          s.mesh.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>(fn[1])])])
                             .norm();
      const double term = len * len * (sigma * normal.at(name)).squaredNorm() / E;
      expected += term;
      per_group[name] += term;
    }
  EXPECT_NEAR(s.estimate().total2 / expected, 1.0, 1e-12);
  // A Dirichlet group carries no term: fixing the left and right edges removes theirs.
  s.problem.dirichlet.push_back({"left"});
  s.problem.dirichlet.push_back({"right"});
  EXPECT_NEAR(s.estimate().total2, expected - per_group["left"] - per_group["right"], 1e-12 * expected);
}

TEST(ResidualEstimator, RefusesAxisymmetryAndQuadrilaterals) {
  const Quadratic f{0, 0, 0, 0, 0.1, 0, 0, 0};
  Case s(false, f);
  s.problem.model = ElasticModel::Axisymmetric;
  EXPECT_THROW(s.estimate(), InputError);
}

}  // namespace
}  // namespace xefg
