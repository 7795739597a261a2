// Field with a run-time component count: a scalar and a three-component (Voigt stress-like)
// field interpolate polynomials their element reproduces, exactly in value and gradient; the
// generic path agrees with the fixed-size vector path; the vector accessors refuse a scalar.
// Oracles: the polynomials and their hand-written derivatives.
#include <gtest/gtest.h>

#include "framework/approx/lagrange_fe.hpp"
#include "framework/core/error.hpp"
#include "framework/field/field.hpp"
#include "framework/mesh/structured_mesh.hpp"

namespace xefg {
namespace {

double quadratic(const Vec<2>& x) {
  return 1.0 + 2.0 * x[0] - x[1] + 0.5 * x[0] * x[0] + x[0] * x[1] - 0.3 * x[1] * x[1];
}
Vec<2> quadratic_gradient(const Vec<2>& x) {
  return {2.0 + x[0] + x[1], -1.0 + x[0] - 0.6 * x[1]};
}

Mesh<2> box_mesh(CellType type) {
  BoxSpec<2> box;
  box.size = Vec<2>(2.0, 1.0);
  box.divisions = {4, 3};
  box.cell_type = type;
  return structured_mesh(box);
}

const std::vector<Vec<2>> samples{{0.13, 0.71}, {1.91, 0.05}, {1.0, 0.5}, {0.66, 0.33}};

TEST(Field, ScalarFieldReproducesAQuadraticOnQ9) {
  const Mesh<2> mesh = box_mesh(CellType::Q9);
  const LagrangeFE<2> fe(mesh);
  const DofMap dofs(fe.n_basis(), 1);
  Vector c(dofs.n_field_dofs());
  for (Index i = 0; i < mesh.n_nodes(); ++i) c[i] = quadratic(mesh.nodes[static_cast<std::size_t>(i)]);
  const Field<2> field(fe, dofs, c);
  EXPECT_EQ(field.n_components(), 1);
  ShapeSet<2> s;
  Vector v;
  Matrix g;
  for (const Vec<2>& x : samples) {
    fe.evaluate(x, {}, s);
    field.evaluate_components(s, v, g);
    ASSERT_EQ(v.size(), 1);
    ASSERT_EQ(g.rows(), 1);
    ASSERT_EQ(g.cols(), 2);
    EXPECT_NEAR(v[0], quadratic(x), 1e-13);
    EXPECT_NEAR(g(0, 0), quadratic_gradient(x)[0], 1e-12);
    EXPECT_NEAR(g(0, 1), quadratic_gradient(x)[1], 1e-12);
    EXPECT_NEAR(field.components(x)[0], quadratic(x), 1e-13);
  }
  EXPECT_THROW((void)field.value(samples[0]), Error);
}

TEST(Field, ThreeComponentsOnT3AgreeWithTheirLinearFunctions) {
  const Mesh<2> mesh = box_mesh(CellType::T3);
  const LagrangeFE<2> fe(mesh);
  const DofMap dofs(fe.n_basis(), 3);
  auto sigma = [](const Vec<2>& x) { return Eigen::Vector3d(1.0 + x[0], 2.0 - 3.0 * x[1], 0.5 * x[0] + 0.25 * x[1]); };
  Eigen::Matrix<double, 3, 2> dsigma;
  dsigma << 1.0, 0.0, 0.0, -3.0, 0.5, 0.25;
  Vector c(dofs.n_field_dofs());
  for (Index i = 0; i < mesh.n_nodes(); ++i)
    c.segment<3>(dofs.dof(i, 0)) = sigma(mesh.nodes[static_cast<std::size_t>(i)]);
  const Field<2> field(fe, dofs, c);
  ShapeSet<2> s;
  Vector v;
  Matrix g;
  for (const Vec<2>& x : samples) {
    fe.evaluate(x, {}, s);
    field.evaluate_components(s, v, g);
    EXPECT_LT((v - sigma(x)).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((g - dsigma).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(Field, GenericAndVectorPathsAgreeForADisplacement) {
  const Mesh<2> mesh = box_mesh(CellType::Q4);
  const LagrangeFE<2> fe(mesh);
  const DofMap dofs(fe.n_basis(), 2);
  Vector c(dofs.n_field_dofs());
  for (Index d = 0; d < c.size(); ++d) c[d] = std::sin(0.7 * static_cast<double>(d));
  const Field<2> field(fe, dofs, c);
  ShapeSet<2> s;
  Vector v;
  Matrix g;
  for (const Vec<2>& x : samples) {
    fe.evaluate(x, {}, s);
    field.evaluate_components(s, v, g);
    Vec<2> u;
    Mat<2> G;
    field.evaluate(s, u, G);
    EXPECT_LT((v - u).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((g - G).cwiseAbs().maxCoeff(), 1e-14);
  }
}

}  // namespace
}  // namespace xefg
