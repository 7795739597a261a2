#include "framework/quadrature/singular_vertex_gauss.hpp"

#include <algorithm>
#include <cmath>

#include "framework/approx/lagrange_fe.hpp"
#include "framework/core/error.hpp"
#include "framework/mesh/reference_element.hpp"

namespace xefg {

namespace {
/// The graded Duffy rule on the reference triangle (0,0), (1,0), (0,1) towards corner k.
ReferenceRule graded_duffy(int k, int n, double q) {
  static const double corner[3][2] = {{0, 0}, {1, 0}, {0, 1}};
  const double* p = corner[k];
  const double* b = corner[(k + 1) % 3];
  const double* c = corner[(k + 2) % 3];
  const ReferenceRule line = gauss_legendre(n);
  ReferenceRule rule;
  rule.ref_dim = 2;
  for (int i = 0; i < n; ++i) {
    const double s = 0.5 * (line.points[static_cast<std::size_t>(i)] + 1.0);
    const double rho = std::pow(s, q);
    for (int j = 0; j < n; ++j) {
      const double t = 0.5 * (line.points[static_cast<std::size_t>(j)] + 1.0);
      for (int d = 0; d < 2; ++d) rule.points.push_back(p[d] + rho * ((1 - t) * (b[d] - p[d]) + t * (c[d] - p[d])));
      // |det(b − p, c − p)| = 1 on the reference triangle; ¼ from [−1, 1]² → [0, 1]².
      rule.weights.push_back(0.25 * line.weights[static_cast<std::size_t>(i)] *
                             line.weights[static_cast<std::size_t>(j)] * q * std::pow(s, 2 * q - 1));
    }
  }
  return rule;
}
}  // namespace

template <int dim>
SingularVertexGauss<dim>::SingularVertexGauss(const Mesh<dim>& mesh, int degree,
                                              const std::vector<Vec<dim>>& singular_points, int n, double q)
    : mesh_(mesh), regular_(mesh, degree) {
  singular_corner_.assign(static_cast<std::size_t>(mesh.n_cells()), -1);
  if constexpr (dim == 2) {
    if (mesh.cell_type != CellType::T3 && mesh.cell_type != CellType::T6) return;
    for (int k = 0; k < 3; ++k) graded_[k] = graded_duffy(k, n, q);
    for (Index c = 0; c < mesh.n_cells(); ++c) {
      const auto nodes = mesh.cell_nodes(c);
      const Vec<2> a = mesh.nodes[static_cast<std::size_t>(nodes[0])];
      const double size = (mesh.nodes[static_cast<std::size_t>(nodes[1])] - a).norm();
      for (int k = 0; k < 3; ++k)
        for (const Vec<dim>& p : singular_points)
          if ((mesh.nodes[static_cast<std::size_t>(nodes[static_cast<std::size_t>(k)])] - p).norm() <= 1e-10 * size)
            singular_corner_[static_cast<std::size_t>(c)] = k;
    }
  }
}

template <int dim>
void SingularVertexGauss<dim>::cell_points(Index c, std::vector<QuadraturePoint<dim>>& out) const {
  const int k = singular_corner_[static_cast<std::size_t>(c)];
  if (k < 0) {
    regular_.cell_points(c, out);
    return;
  }
  const ReferenceRule& rule = graded_[k];
  out.resize(static_cast<std::size_t>(rule.n_points()));
  double N[max_nodes_per_cell], dN[max_nodes_per_cell * 3];
  Mat<dim> J;
  for (int i = 0; i < rule.n_points(); ++i) {
    QuadraturePoint<dim>& p = out[static_cast<std::size_t>(i)];
    p.hint.cell = c;
    p.hint.xi = Eigen::Map<const Vec<dim>>(rule.point(i));
    cell_map(mesh_, c, p.hint.xi, p.x, J, N, dN);
    p.JxW = rule.weights[static_cast<std::size_t>(i)] * J.determinant();
  }
}

template <int dim>
Index SingularVertexGauss<dim>::n_singular_cells() const {
  return static_cast<Index>(
      std::count_if(singular_corner_.begin(), singular_corner_.end(), [](int k) { return k >= 0; }));
}

template class SingularVertexGauss<2>;
template class SingularVertexGauss<3>;

}  // namespace xefg
