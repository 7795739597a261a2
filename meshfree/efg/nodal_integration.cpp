#include "meshfree/efg/nodal_integration.hpp"

#include <algorithm>
#include <cmath>

#include "framework/core/error.hpp"
#include "meshfree/search/cell_list.hpp"

namespace xefg {
namespace {

double polygon_area(const std::vector<Vec<2>>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<2>& u = p[i];
    const Vec<2>& v = p[(i + 1) % p.size()];
    a += u[0] * v[1] - u[1] * v[0];
  }
  return 0.5 * a;
}

// Keeps the part of a convex polygon where (x − m)·d ≤ 0 (Sutherland–Hodgman, one plane).
void clip(std::vector<Vec<2>>& poly, const Vec<2>& m, const Vec<2>& d, std::vector<Vec<2>>& scratch) {
  scratch.clear();
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2>& a = poly[i];
    const Vec<2>& b = poly[(i + 1) % n];
    const double fa = (a - m).dot(d), fb = (b - m).dot(d);
    if (fa <= 0.0) scratch.push_back(a);
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) scratch.push_back(a + (fa / (fa - fb)) * (b - a));
  }
  poly.swap(scratch);
}

}  // namespace

std::vector<Vec<2>> NodalIntegration::convex_domain_of(const Mesh<2>& mesh) {
  // Andrew's monotone chain.
  std::vector<Vec<2>> p = mesh.nodes;
  std::sort(p.begin(), p.end(),
            [](const Vec<2>& a, const Vec<2>& b) { return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]); });
  auto cross = [](const Vec<2>& o, const Vec<2>& a, const Vec<2>& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<Vec<2>> hull(2 * p.size());
  std::size_t k = 0;
  const double eps = 1e-12 * ((p.back() - p.front()).norm() + 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= eps * eps) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= eps * eps) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  // The mesh must fill its hull: nodal integration here needs a convex domain.
  double mesh_area = 0.0;
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    std::vector<Vec<2>> poly;
    const auto nodes = mesh.cell_nodes(c);
    for (int v = 0; v < cell_info(mesh.cell_type).n_vertices; ++v)
      poly.push_back(mesh.nodes[static_cast<std::size_t>(nodes[static_cast<std::size_t>(v)])]);
    mesh_area += polygon_area(poly);
  }
  const double hull_area = polygon_area(hull);
  if (std::abs(hull_area - mesh_area) > 1e-8 * hull_area)
    throw InputError("nodal integration (scni, direct-nodal) currently needs a convex domain; this mesh covers " +
                     std::to_string(mesh_area) + " of its convex hull's " + std::to_string(hull_area) +
                     " (use gauss integration for domains with holes or notches)");
  return hull;
}

NodalIntegration::NodalIntegration(const std::vector<Vec<2>>& nodes, const std::vector<Vec<2>>& domain, bool smoothed,
                                   int edge_gauss_points)
    : nodes_(nodes), domain_(domain), smoothed_(smoothed), edge_rule_(gauss_legendre(edge_gauss_points)) {
  if (domain.size() < 3 || polygon_area(domain) <= 0.0)
    throw InputError("nodal integration: the domain must be a counter-clockwise polygon");
  // Search radius: a multiple of the largest nearest-neighbour distance covers every Voronoi
  // neighbour of a quasi-uniform node set; the area check below catches the rest.
  CellList<2> coarse(nodes_, std::sqrt(polygon_area(domain) / static_cast<double>(nodes_.size())));
  double spacing = 0.0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    double nearest = 1e300;
    coarse.for_each_candidate(nodes_[i], [&](Index j) {
      if (static_cast<std::size_t>(j) != i)
        nearest = std::min(nearest, (nodes_[static_cast<std::size_t>(j)] - nodes_[i]).norm());
    });
    if (nearest < 1e300) spacing = std::max(spacing, nearest);
  }
  if (spacing == 0.0) spacing = std::sqrt(polygon_area(domain));
  const double radius = 3.0 * spacing;
  CellList<2> search(nodes_, radius);
  cells_.resize(nodes_.size());
  areas_.resize(nodes_.size());
  std::vector<Vec<2>> scratch;
  double total = 0.0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    std::vector<Vec<2>>& poly = cells_[i];
    poly = domain;
    search.for_each_candidate(nodes_[i], [&](Index j) {
      if (static_cast<std::size_t>(j) == i) return;
      const Vec<2> d = nodes_[static_cast<std::size_t>(j)] - nodes_[i];
      if (d.norm() > radius || poly.empty()) return;
      clip(poly, 0.5 * (nodes_[i] + nodes_[static_cast<std::size_t>(j)]), d, scratch);
    });
    areas_[i] = polygon_area(poly);
    if (!(areas_[i] > 0.0))
      throw NumericalError("nodal integration: node " + std::to_string(i) +
                           " has an empty Voronoi cell (duplicate node or node outside the domain)");
    total += areas_[i];
  }
  const double domain_area = polygon_area(domain);
  if (std::abs(total - domain_area) > 1e-9 * domain_area)
    throw NumericalError("nodal integration: Voronoi cells cover " + std::to_string(total) + " of the domain's " +
                         std::to_string(domain_area) + " (a node set too irregular for the search radius)");
}

namespace {

/// Gauss points on a list of straight boundary segments (outward normal: right of a → b).
class SegmentGauss final : public QuadratureScheme<2> {
 public:
  SegmentGauss(std::vector<std::pair<Vec<2>, Vec<2>>> segments, ReferenceRule rule)
      : segments_(std::move(segments)), rule_(std::move(rule)) {}
  [[nodiscard]] Index n_cells() const override { return static_cast<Index>(segments_.size()); }
  void cell_points(Index c, std::vector<QuadraturePoint<2>>& out) const override {
    const auto& [a, b] = segments_[static_cast<std::size_t>(c)];
    const Vec<2> t = b - a;
    const double length = t.norm();
    out.resize(static_cast<std::size_t>(rule_.n_points()));
    for (int q = 0; q < rule_.n_points(); ++q) {
      QuadraturePoint<2>& p = out[static_cast<std::size_t>(q)];
      p = QuadraturePoint<2>{};
      p.x = a + 0.5 * (1.0 + rule_.points[static_cast<std::size_t>(q)]) * t;
      p.JxW = 0.5 * rule_.weights[static_cast<std::size_t>(q)] * length;
      p.normal = Vec<2>(t[1], -t[0]) / length;
      p.facet = c;
    }
  }
  [[nodiscard]] std::string name() const override { return "voronoi-boundary-gauss"; }

 private:
  std::vector<std::pair<Vec<2>, Vec<2>>> segments_;
  ReferenceRule rule_;
};

double distance_to_polygon(const std::vector<Vec<2>>& poly, const Vec<2>& x) {
  double d = 1e300;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec<2>& a = poly[i];
    const Vec<2>& b = poly[(i + 1) % poly.size()];
    const double t = std::clamp((x - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    d = std::min(d, (a + t * (b - a) - x).norm());
  }
  return d;
}

}  // namespace

std::unique_ptr<QuadratureScheme<2>> NodalIntegration::boundary_scheme() const {
  std::vector<std::pair<Vec<2>, Vec<2>>> segments;
  const double tol = 1e-10 * std::sqrt(std::abs(polygon_area(domain_)));
  for (const auto& poly : cells_)
    for (std::size_t e = 0; e < poly.size(); ++e) {
      const Vec<2>& a = poly[e];
      const Vec<2>& b = poly[(e + 1) % poly.size()];
      if (distance_to_polygon(domain_, 0.5 * (a + b)) < tol && distance_to_polygon(domain_, a) < tol &&
          distance_to_polygon(domain_, b) < tol)
        segments.emplace_back(a, b);
    }
  return std::make_unique<SegmentGauss>(std::move(segments), edge_rule_);
}

void NodalIntegration::cell_points(Index c, std::vector<QuadraturePoint<2>>& out) const {
  out.resize(1);
  out[0] = QuadraturePoint<2>{};
  out[0].x = nodes_[static_cast<std::size_t>(c)];
  out[0].JxW = areas_[static_cast<std::size_t>(c)];
}

void NodalIntegration::cell_support(Index c, const Approximation<2>& approximation, std::vector<Index>& ids) const {
  thread_local std::vector<Index> at;
  approximation.support(nodes_[static_cast<std::size_t>(c)], {}, ids);
  if (!smoothed_) return;
  const auto& poly = cells_[static_cast<std::size_t>(c)];
  for (std::size_t e = 0; e < poly.size(); ++e) {
    const Vec<2>& a = poly[e];
    const Vec<2>& b = poly[(e + 1) % poly.size()];
    for (int q = 0; q < edge_rule_.n_points(); ++q) {
      approximation.support(a + 0.5 * (1.0 + edge_rule_.points[static_cast<std::size_t>(q)]) * (b - a), {}, at);
      ids.insert(ids.end(), at.begin(), at.end());
    }
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
}

void NodalIntegration::reinit(Index c, const Approximation<2>& approximation, PointValues<2>& pv) const {
  cell_points(c, pv.points());
  if (!smoothed_) {
    pv.evaluate(approximation);
    return;
  }
  // Shape data at the node (values) and at the edge Gauss points (smoothed gradients), each
  // point evaluated once; the cell's functions are the union of their supports.
  struct Scratch {
    std::vector<ShapeSet<2>> sets;  // [0]: the node, then edge points
    std::vector<double> weights;    // edge points: w / A_L
    std::vector<Vec<2>> normals;    // edge points: n × edge length
    std::vector<Index> ids;
    std::vector<double> values;
    std::vector<Vec<2>> grads;
  };
  thread_local Scratch tls;
  Scratch& sc = tls;
  const auto& poly = cells_[static_cast<std::size_t>(c)];
  const std::size_t n_sets = 1 + poly.size() * static_cast<std::size_t>(edge_rule_.n_points());
  if (sc.sets.size() < n_sets) sc.sets.resize(n_sets);
  sc.weights.clear();
  sc.normals.clear();
  approximation.evaluate(nodes_[static_cast<std::size_t>(c)], {}, sc.sets[0]);
  const double inv_area = 1.0 / areas_[static_cast<std::size_t>(c)];
  std::size_t k = 1;
  for (std::size_t e = 0; e < poly.size(); ++e) {
    const Vec<2>& a = poly[e];
    const Vec<2> t = poly[(e + 1) % poly.size()] - a;
    for (int q = 0; q < edge_rule_.n_points(); ++q, ++k) {
      approximation.evaluate(a + 0.5 * (1.0 + edge_rule_.points[static_cast<std::size_t>(q)]) * t, {}, sc.sets[k]);
      sc.weights.push_back(0.5 * edge_rule_.weights[static_cast<std::size_t>(q)] * inv_area);
      sc.normals.emplace_back(t[1], -t[0]);  // outward for a counter-clockwise polygon
    }
  }
  sc.ids.clear();
  for (std::size_t i = 0; i < n_sets; ++i) sc.ids.insert(sc.ids.end(), sc.sets[i].ids.begin(), sc.sets[i].ids.end());
  std::sort(sc.ids.begin(), sc.ids.end());
  sc.ids.erase(std::unique(sc.ids.begin(), sc.ids.end()), sc.ids.end());
  sc.values.assign(sc.ids.size(), 0.0);
  sc.grads.assign(sc.ids.size(), Vec<2>::Zero());
  auto local = [&](Index id) {
    return static_cast<std::size_t>(std::lower_bound(sc.ids.begin(), sc.ids.end(), id) - sc.ids.begin());
  };
  for (std::size_t j = 0; j < sc.sets[0].ids.size(); ++j) sc.values[local(sc.sets[0].ids[j])] = sc.sets[0].values[j];
  for (std::size_t i = 1; i < n_sets; ++i) {
    const ShapeSet<2>& s = sc.sets[i];
    for (std::size_t j = 0; j < s.ids.size(); ++j)
      sc.grads[local(s.ids[j])] += (sc.weights[i - 1] * s.values[j]) * sc.normals[i - 1];
  }
  pv.assign_single_point(sc.ids, sc.values, sc.grads);
}

}  // namespace xefg
