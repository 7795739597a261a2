#include "enrichment/crack/crack_quadrature.hpp"

#include "framework/approx/lagrange_fe.hpp"
#include "framework/core/error.hpp"
#include "framework/mesh/reference_element.hpp"

namespace xefg {

CrackQuadrature::CrackQuadrature(const CrackCells& cells, const QuadratureScheme<2>& uncut,
                                 CrackQuadratureOptions options, const std::vector<char>& rich)
    : cells_(cells), uncut_(uncut), options_(options) {
  const Mesh<2>& mesh = cells.mesh();
  if (uncut.n_cells() != mesh.n_cells())
    throw InputError("a crack needs the method's integration on the mesh cells (cell c = mesh cell c), but '" +
                     uncut.name() + "' has " + std::to_string(uncut.n_cells()) + " cells for " +
                     std::to_string(mesh.n_cells()) + " mesh cells");
  if (options_.cut_degree < 1 || options_.tip_points < 1)
    throw InputError("crack quadrature: cut_degree and tip_points must be at least 1");
  const ReferenceRule triangle = reference_rule(CellType::T3, options_.cut_degree);
  const ReferenceRule line = gauss_legendre(options_.tip_points);
  const ReferenceRule whole = reference_rule(mesh.cell_type, options_.cut_degree);
  own_.assign(static_cast<std::size_t>(mesh.n_cells()), 0);
  start_.assign(static_cast<std::size_t>(mesh.n_cells()) + 1, 0);
  auto add = [&](Index c, const Vec<2>& x, double w) {
    const auto xi = inverse_cell_map(mesh, c, x, 1e-8);
    if (!xi) throw NumericalError("crack quadrature: a sub-cell point lies outside its cell " + std::to_string(c));
    QuadraturePoint<2> p;
    p.x = x;
    p.JxW = w;
    p.hint = {c, *xi};
    points_.push_back(p);
  };
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const auto cs = static_cast<std::size_t>(c);
    start_[cs] = static_cast<Index>(points_.size());
    if (cells.kind(c) == CrackCells::Kind::uncut) {
      if (cs >= rich.size() || !rich[cs]) continue;
      own_[cs] = 1;
      double N[max_nodes_per_cell], dN[max_nodes_per_cell * 3];
      Mat<2> J;
      for (int q = 0; q < whole.n_points(); ++q) {
        QuadraturePoint<2> p;
        p.hint = {c, Eigen::Map<const Vec<2>>(whole.point(q))};
        cell_map(mesh, c, p.hint.xi, p.x, J, N, dN);
        p.JxW = whole.weights[static_cast<std::size_t>(q)] * J.determinant();
        points_.push_back(p);
      }
      continue;
    }
    own_[cs] = 1;
    const bool tip_cell = cells.kind(c) == CrackCells::Kind::tip;
    const Vec<2> tip = tip_cell ? cells.crack().tips()[static_cast<std::size_t>(cells.tip_of(c))].origin : Vec<2>();
    for (const Triangle2& t : cells.triangles(c)) {
      const double twice_area = cross(t[1] - t[0], t[2] - t[0]);
      if (tip_cell && (t[0] - tip).norm() <= 1e-12 * std::sqrt(twice_area)) {
        // Almost-polar: (u, v) ∈ [0, 1]², x = t0 + u (t1 − t0 + v (t2 − t1)), JxW = u · 2|T| w_u w_v.
        for (int i = 0; i < line.n_points(); ++i)
          for (int j = 0; j < line.n_points(); ++j) {
            const double u = 0.5 * (line.point(i)[0] + 1.0), v = 0.5 * (line.point(j)[0] + 1.0);
            const double w =
                0.25 * line.weights[static_cast<std::size_t>(i)] * line.weights[static_cast<std::size_t>(j)];
            add(c, t[0] + u * (t[1] - t[0] + v * (t[2] - t[1])), w * u * twice_area);
          }
        continue;
      }
      for (int q = 0; q < triangle.n_points(); ++q) {
        const double* l = triangle.point(q);
        add(c, t[0] + l[0] * (t[1] - t[0]) + l[1] * (t[2] - t[0]),
            triangle.weights[static_cast<std::size_t>(q)] * twice_area);
      }
    }
  }
  start_.back() = static_cast<Index>(points_.size());
}

void CrackQuadrature::cell_points(Index c, std::vector<QuadraturePoint<2>>& out) const {
  if (!own_[static_cast<std::size_t>(c)]) {
    uncut_.cell_points(c, out);
    return;
  }
  const auto cs = static_cast<std::size_t>(c);
  out.assign(points_.begin() + start_[cs], points_.begin() + start_[cs + 1]);
}

std::unique_ptr<QuadratureScheme<2>> CrackQuadrature::boundary_rule(const Mesh<2>& mesh, const std::string& group,
                                                                    int degree) const {
  auto rule = std::make_unique<FacetGauss<2>>(mesh, group, degree);
  const auto& facets = rule->facets();
  const auto& pts = cells_.crack().points();
  for (std::size_t f = 0; f < facets.size(); ++f) {
    const auto local = face_nodes(mesh.cell_type, facets[f].face);
    const auto nodes = mesh.cell_nodes(facets[f].cell);
    const Vec<2>& p0 = mesh.nodes[static_cast<std::size_t>(nodes[static_cast<std::size_t>(local[0])])];
    const Vec<2>& p1 = mesh.nodes[static_cast<std::size_t>(nodes[static_cast<std::size_t>(local[1])])];
    std::vector<double> breaks;
    for (std::size_t s = 0; s + 1 < pts.size(); ++s) {
      // p0 + t (p1 − p0) = a + u (b − a), t, u ∈ (0, 1)
      const Vec<2> d = p1 - p0, e = pts[s + 1] - pts[s];
      const double den = cross(d, e);
      if (den == 0.0) continue;
      const double t = cross(pts[s] - p0, e) / den, u = cross(pts[s] - p0, d) / den;
      if (t > 1e-12 && t < 1.0 - 1e-12 && u >= 0.0 && u <= 1.0) breaks.push_back(2.0 * t - 1.0);
    }
    if (!breaks.empty()) rule->split(static_cast<Index>(f), std::move(breaks));
  }
  return rule;
}

}  // namespace xefg
