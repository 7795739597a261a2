#include "enrichment/crack/crack_cells.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/core/error.hpp"

namespace xefg {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, CGAL::Default, CGAL::Exact_predicates_tag>;

double polygon_area(std::span<const Vec<2>> p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

// Signed distance of x inside the polygon: min over edges of the inward distance (> 0 inside).
double inside_distance(std::span<const Vec<2>> p, const Vec<2>& x) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<2> e = p[(i + 1) % p.size()] - p[i];
    d = std::min(d, cross(e, x - p[i]) / e.norm());
  }
  return d;
}

// True when the open segments p→q and a→b cross at a single interior point.
bool segments_cross(const Vec<2>& p, const Vec<2>& q, const Vec<2>& a, const Vec<2>& b, double tol) {
  const double d1 = cross(q - p, a - p), d2 = cross(q - p, b - p);
  const double d3 = cross(b - a, p - a), d4 = cross(b - a, q - a);
  const double s1 = tol * (q - p).norm(), s2 = tol * (b - a).norm();
  return ((d1 > s1 && d2 < -s1) || (d1 < -s1 && d2 > s1)) && ((d3 > s2 && d4 < -s2) || (d3 < -s2 && d4 > s2));
}

struct Piece {
  Vec<2> a, b;
};

}  // namespace

std::vector<Vec<2>> cell_polygon(const Mesh<2>& mesh, Index c) {
  const int nv = cell_info(mesh.cell_type).n_vertices;
  std::vector<Vec<2>> p;
  const auto nodes = mesh.cell_nodes(c);
  for (int a = 0; a < nv; ++a) p.push_back(mesh.nodes[static_cast<std::size_t>(nodes[static_cast<std::size_t>(a)])]);
  return p;
}

bool clip_segment(std::span<const Vec<2>> polygon, const Vec<2>& a, const Vec<2>& b, double& t0, double& t1) {
  // Cyrus–Beck: inside is cross(e_i, x − p_i) ≥ 0 for every edge of a counter-clockwise polygon.
  t0 = 0.0;
  t1 = 1.0;
  const Vec<2> d = b - a;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec<2>& p = polygon[i];
    const Vec<2> e = polygon[(i + 1) % polygon.size()] - p;
    const double num = cross(e, a - p), den = cross(e, d);
    if (den == 0.0) {
      if (num < 0.0) return false;
      continue;
    }
    const double t = -num / den;
    if (den > 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

CrackCells::CrackCells(const Mesh<2>& mesh, const Crack& crack) : mesh_(mesh), crack_(crack) {
  const auto nc = static_cast<std::size_t>(mesh.n_cells());
  kind_.assign(nc, Kind::uncut);
  tip_of_.assign(nc, -1);
  extension_.assign(nc, 0);
  on_edge_.assign(nc, 0);
  start_.assign(nc + 1, 0);
  Vec<2> lo = crack.points().front(), hi = lo;
  for (const auto& p : crack.points()) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  Vec<2> mesh_lo = mesh.nodes.front(), mesh_hi = mesh_lo;
  for (const auto& p : mesh.nodes) mesh_lo = mesh_lo.cwiseMin(p), mesh_hi = mesh_hi.cwiseMax(p);
  const double reach = 2.0 * (mesh_hi - mesh_lo).norm() + (hi - lo).norm();
  const auto& pts = crack.points();
  const auto& tips = crack.tips();
  std::vector<Piece> pieces;
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const std::vector<Vec<2>> poly = cell_polygon(mesh, c);
    const double area = polygon_area(poly);
    if (area <= 0.0)
      throw InputError("cell " + std::to_string(c) + " has a non-positive area; the crack needs valid cells");
    const double h = std::sqrt(area), tol = 1e-12 * h;
    Vec<2> clo = poly.front(), chi = clo;
    for (const auto& p : poly) clo = clo.cwiseMin(p), chi = chi.cwiseMax(p);
    const auto cs = static_cast<std::size_t>(c);
    start_[cs + 1] = start_[cs];
    const bool near_crack = (clo.array() <= hi.array() + tol).all() && (chi.array() >= lo.array() - tol).all();
    // An uncut cell: does the ray ahead of a tip cross its interior?
    auto mark_extension = [&] {
      for (const auto& t : tips) {
        double t0, t1;
        const Vec<2> far = t.origin + reach * t.e1;
        if (clip_segment(poly, t.origin, far, t0, t1) && (t1 - t0) * reach > tol &&
            inside_distance(poly, t.origin + 0.5 * (t0 + t1) * (far - t.origin)) > tol)
          extension_[cs] = 1;
      }
    };
    if (!near_crack) {
      mark_extension();
      continue;
    }
    int tip = -1;
    for (std::size_t t = 0; t < tips.size(); ++t)
      if (inside_distance(poly, tips[t].origin) >= -tol) tip = static_cast<int>(t);
    pieces.clear();
    for (std::size_t s = 0; s + 1 < pts.size(); ++s) {
      double t0, t1;
      const Vec<2>&a = pts[s], &b = pts[s + 1];
      if (!clip_segment(poly, a, b, t0, t1)) continue;
      // Clipped ends within tol of a crack point or a cell vertex are that point (no near-duplicate
      // vertices, whose sliver triangles would hide the tip from the fan).
      auto snap = [&](Vec<2> x) {
        for (const Vec<2>& v : {a, b})
          if ((x - v).norm() <= tol) return v;
        for (const Vec<2>& v : poly)
          if ((x - v).norm() <= tol) return v;
        return x;
      };
      const Vec<2> p = snap(a + t0 * (b - a)), q = snap(a + t1 * (b - a));
      if ((q - p).norm() <= tol) continue;
      if (inside_distance(poly, 0.5 * (p + q)) <= tol) {
        on_edge_[cs] = 1;  // along an edge: the cell is whole, but the crack bounds it
        continue;
      }
      pieces.push_back({p, q});
    }
    if (tip < 0 && pieces.empty()) {
      mark_extension();
      continue;
    }
    kind_[cs] = tip >= 0 ? Kind::tip : Kind::cut;
    tip_of_[cs] = tip;
    (tip >= 0 ? n_tip_ : n_cut_) += 1;
    Cdt cdt;
    std::vector<Cdt::Vertex_handle> corner;
    for (const auto& p : poly) corner.push_back(cdt.insert(Cdt::Point(p[0], p[1])));
    for (const auto& piece : pieces)
      cdt.insert_constraint(Cdt::Point(piece.a[0], piece.a[1]), Cdt::Point(piece.b[0], piece.b[1]));
    if (tip >= 0) {
      // The fan from the tip, where its edges do not cross the crack.
      const Vec<2>& x = tips[static_cast<std::size_t>(tip)].origin;
      const Cdt::Vertex_handle vt = cdt.insert(Cdt::Point(x[0], x[1]));
      for (std::size_t a = 0; a < poly.size(); ++a) {
        if ((poly[a] - x).norm() <= tol) continue;
        bool crosses = false;
        for (const auto& piece : pieces) crosses = crosses || segments_cross(x, poly[a], piece.a, piece.b, 1e-12);
        if (!crosses) cdt.insert_constraint(vt, corner[a]);
      }
    }
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      Triangle2 t;
      for (int k = 0; k < 3; ++k)
        t[static_cast<std::size_t>(k)] = Vec<2>(f->vertex(k)->point().x(), f->vertex(k)->point().y());
      const double a = 0.5 * cross(t[1] - t[0], t[2] - t[0]);
      if (a <= 1e-14 * area) continue;  // collinear points on an edge (a tip or exit on it)
      if (tip >= 0) {
        // The tip first, for the almost-polar rule.
        const Vec<2>& x = tips[static_cast<std::size_t>(tip)].origin;
        int nearest = 0;
        for (int k = 1; k < 3; ++k)
          if ((t[static_cast<std::size_t>(k)] - x).norm() < (t[static_cast<std::size_t>(nearest)] - x).norm())
            nearest = k;
        std::rotate(t.begin(), t.begin() + nearest, t.end());
      }
      triangles_.push_back(t);
      sides_.push_back(static_cast<signed char>(crack.side((t[0] + t[1] + t[2]) / 3.0)));
      ++start_[cs + 1];
    }
  }
}

std::span<const Triangle2> CrackCells::triangles(Index c) const {
  const auto cs = static_cast<std::size_t>(c);
  return {triangles_.data() + start_[cs], static_cast<std::size_t>(start_[cs + 1] - start_[cs])};
}

std::span<const signed char> CrackCells::sides(Index c) const {
  const auto cs = static_cast<std::size_t>(c);
  return {sides_.data() + start_[cs], static_cast<std::size_t>(start_[cs + 1] - start_[cs])};
}

std::array<double, 2> CrackCells::side_areas(Index c) const {
  std::array<double, 2> a{0.0, 0.0};
  if (kind(c) == Kind::uncut) {
    const std::vector<Vec<2>> poly = cell_polygon(mesh_, c);
    Vec<2> centroid = Vec<2>::Zero();
    for (const auto& p : poly) centroid += p / static_cast<double>(poly.size());
    a[crack_.side(centroid) > 0 ? 0 : 1] = polygon_area(poly);
    return a;
  }
  const auto tri = triangles(c);
  const auto sd = sides(c);
  for (std::size_t i = 0; i < tri.size(); ++i)
    a[sd[i] > 0 ? 0 : 1] += 0.5 * cross(tri[i][1] - tri[i][0], tri[i][2] - tri[i][0]);
  return a;
}

}  // namespace xefg
