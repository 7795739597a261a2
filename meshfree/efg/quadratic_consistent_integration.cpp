#include "meshfree/efg/quadratic_consistent_integration.hpp"

#include <cmath>

#include "framework/core/error.hpp"
#include "framework/quadrature/gauss_rules.hpp"

namespace xefg {

namespace {

/// The triangle's vertices, counter-clockwise, and its area.
struct Triangle {
  Vec<2> v[3];
  double area = 0.0;
};

Triangle triangle_of(const Mesh<2>& mesh, Index c) {
  const auto n = mesh.cell_nodes(c);
  Triangle t;
  for (int k = 0; k < 3; ++k) t.v[k] = mesh.nodes[static_cast<std::size_t>(n[static_cast<std::size_t>(k)])];
  t.area = 0.5 * cross(Vec<2>(t.v[1] - t.v[0]), Vec<2>(t.v[2] - t.v[0]));
  if (!(t.area > 0.0))
    throw NumericalError("qc3: cell " + std::to_string(c) + " has non-positive area " + std::to_string(t.area) +
                         " (inverted or degenerate triangle)");
  return t;
}

/// The three interior points of the degree-2 triangle rule in t (weights |T|/3).
void interior_points(const Triangle& t, Index c, std::vector<QuadraturePoint<2>>& out) {
  static const ReferenceRule rule = reference_rule(CellType::T3, 2);
  out.resize(QuadraticConsistentIntegration::n_interior);
  for (int p = 0; p < QuadraticConsistentIntegration::n_interior; ++p) {
    const double xi = rule.point(p)[0], eta = rule.point(p)[1];
    QuadraturePoint<2>& q = out[static_cast<std::size_t>(p)];
    q = QuadraturePoint<2>{};
    q.x = (1.0 - xi - eta) * t.v[0] + xi * t.v[1] + eta * t.v[2];
    q.JxW = 2.0 * t.area * rule.weights[static_cast<std::size_t>(p)];
    q.hint.cell = c;
    q.hint.xi = Vec<2>(xi, eta);
  }
}

}  // namespace

QuadraticConsistentIntegration::QuadraticConsistentIntegration(const Mesh<2>& mesh) : mesh_(mesh) {
  if (mesh.cell_type != CellType::T3)
    throw InputError("integration 'qc3' needs a background mesh of linear triangles (T3); this mesh has " +
                     std::string(cell_info(mesh.cell_type).name) + " cells");
}

void QuadraticConsistentIntegration::cell_points(Index c, std::vector<QuadraturePoint<2>>& out) const {
  interior_points(triangle_of(mesh_, c), c, out);
}

void QuadraticConsistentIntegration::all_points(Index c, std::vector<QuadraturePoint<2>>& out) const {
  static const ReferenceRule line = gauss_legendre(n_edge);
  const Triangle t = triangle_of(mesh_, c);
  interior_points(t, c, out);
  out.resize(n_interior + 3 * n_edge);
  const Vec<2> reference_vertex[3] = {Vec<2>(0.0, 0.0), Vec<2>(1.0, 0.0), Vec<2>(0.0, 1.0)};
  for (int e = 0; e < 3; ++e) {
    const Vec<2>& a = t.v[e];
    const Vec<2>& b = t.v[(e + 1) % 3];
    const Vec<2> d = b - a;
    const double length = d.norm();
    for (int g = 0; g < n_edge; ++g) {
      const double s = 0.5 * (line.point(g)[0] + 1.0);
      QuadraturePoint<2>& q = out[static_cast<std::size_t>(n_interior + e * n_edge + g)];
      q = QuadraturePoint<2>{};
      q.x = a + s * d;
      q.JxW = 0.5 * line.weights[static_cast<std::size_t>(g)] * length;
      q.normal = Vec<2>(d[1], -d[0]) / length;  // outward: the cell is on the left of a → b
      q.hint.cell = c;
      q.hint.xi = reference_vertex[e] + s * (reference_vertex[(e + 1) % 3] - reference_vertex[e]);
    }
  }
}

void QuadraticConsistentIntegration::cell_support(Index c, const Approximation<2>& approximation,
                                                  std::vector<Index>& ids) const {
  thread_local std::vector<QuadraturePoint<2>> points;
  thread_local std::vector<Vec<2>> x;
  thread_local std::vector<PointHint<2>> hints;
  all_points(c, points);
  group_support_of(points, approximation, x, hints, ids);
}

void QuadraticConsistentIntegration::reinit(Index c, const Approximation<2>& approximation, PointValues<2>& pv) const {
  if (pv.hessians_requested())
    throw Error(
        "integration 'qc3' smooths first derivatives only; an integrand needing second derivatives cannot use it");
  thread_local PointValues<2> all;  // Ψ_I at the 3 interior and 6 edge points (values only)
  thread_local std::vector<double> values;
  thread_local std::vector<Vec<2>> grads;
  all.request_values_only(true);
  all_points(c, all.points());
  all.evaluate(approximation);
  // The triangle's centre and scale from the interior points (their mean is the centroid;
  // their weights sum to |T|), so the cell is not rebuilt here.
  constexpr int n_edge_points = 3 * n_edge;
  double area = 0.0;
  Vec<2> centre = Vec<2>::Zero();
  for (int p = 0; p < n_interior; ++p) area += all.JxW(p), centre += all.x(p);
  centre /= static_cast<double>(n_interior);
  const double h = std::sqrt(area);
  const auto q_of = [&](const Vec<2>& x) { return Vec<3>(1.0, (x[0] - centre[0]) / h, (x[1] - centre[1]) / h); };
  // Q: the basis at the interior points; M = Qᵀ W Q, the moment matrix of the interior rule.
  Eigen::Matrix3d Q, M = Eigen::Matrix3d::Zero();
  for (int p = 0; p < n_interior; ++p) {
    Q.row(p) = q_of(all.x(p)).transpose();
    M += all.JxW(p) * Q.row(p).transpose() * Q.row(p);
  }
  // ∇̃Ψ_I at the interior points = Q M⁻¹ r_I, r_I (3 × 2) the right-hand sides of the identity:
  //   r_I = Σ_e Ψ_I(x_e) E_e − (∫ Ψ_I / h) [0 0; 1 0; 0 1],  E_e = w_e q(x_e) n_eᵀ (once per cell).
  const Eigen::Matrix3d T = Q * M.inverse();
  Eigen::Matrix<double, 3, 2> E[n_edge_points];
  for (int e = 0; e < n_edge_points; ++e) {
    const int q = n_interior + e;
    E[e] = all.JxW(q) * q_of(all.x(q)) * all.point(q).normal.transpose();
  }
  double w[n_interior];
  for (int p = 0; p < n_interior; ++p) w[p] = all.JxW(p) / h;
  const int n = all.n_shapes();
  values.resize(static_cast<std::size_t>(n_interior * n));
  grads.resize(static_cast<std::size_t>(n_interior * n));
  for (int i = 0; i < n; ++i) {
    Eigen::Matrix<double, 3, 2> r = all.shape(i, n_interior) * E[0];
    for (int e = 1; e < n_edge_points; ++e) r += all.shape(i, n_interior + e) * E[e];
    double integral = 0.0;  // ∫ Ψ_I / h over the cell (∇q_1 = (1/h, 0), ∇q_2 = (0, 1/h))
    for (int p = 0; p < n_interior; ++p) integral += all.shape(i, p) * w[p];
    r(1, 0) -= integral;
    r(2, 1) -= integral;
    const Eigen::Matrix<double, 3, 2> g = T * r;
    for (int p = 0; p < n_interior; ++p) {
      values[static_cast<std::size_t>(p * n + i)] = all.shape(i, p);
      grads[static_cast<std::size_t>(p * n + i)] = g.row(p).transpose();
    }
  }
  pv.points().assign(all.points().begin(), all.points().begin() + n_interior);
  pv.assign(all.basis_ids(), values, grads);
}

std::unique_ptr<QuadratureScheme<2>> QuadraticConsistentIntegration::boundary_rule(const Mesh<2>& mesh,
                                                                                   const std::string& group,
                                                                                   int /*degree*/) const {
  return std::make_unique<FacetGauss<2>>(mesh, group, 2 * n_edge - 1);
}

}  // namespace xefg
