// Polygon mesher: validation of the input loops (exact predicates), constrained Delaunay
// triangulation of the loops, Delaunay refinement with a size/shape criterion (CGAL Mesh_2,
// Ruppert/Chew/Shewchuk refinement with Shewchuk's cluster handling), then conversion to a
// Mesh<2> with named boundary groups found by walking the split constraints.
#include "framework/mesh/polygon_mesher.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_2/Face_badness.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "framework/core/error.hpp"
#include "framework/core/memory_guard.hpp"
#include "framework/mesh/reference_element.hpp"

namespace xefg {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;
using Segment = K::Segment_2;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using VH = CDT::Vertex_handle;
using FH = CDT::Face_handle;
using SizeField = std::function<double(const Vec<2>&)>;

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}
std::string fmt(const Point& p) {
  return "(" + fmt(p.x()) + ", " + fmt(p.y()) + ")";
}

// Meshing criteria (a model of CGAL's MeshingCriteria_2). It mirrors
// CGAL::Delaunay_mesh_size_criteria_2 (Delaunay_mesh_size_criteria_2.h, CGAL 5.5): a face is
// imperatively bad when its longest edge exceeds the size bound, and bad when the squared sine
// of its smallest angle, q = (2A)^2 / (l_max^2 l_mid^2), is below b = sin^2(alpha_min). The
// size bound is local: min(h, size_field(centroid)). The quality ordering is CGAL's (larger
// normalised size first, then smaller sine), so the refinement order is unchanged.
class SizeFieldCriteria {
 public:
  using Face_handle = FH;

  struct Quality : public std::pair<double, double> {  // (squared sine, normalised size)
    Quality() = default;
    Quality(double sine, double size) : std::pair<double, double>(sine, size) {}
    [[nodiscard]] double sine() const { return first; }
    [[nodiscard]] double size() const { return second; }
    // q1 < q2 means q1 is refined before q2 (CGAL's convention).
    bool operator<(const Quality& q) const {
      if (size() > 1) return q.size() > 1 ? size() > q.size() : true;
      if (q.size() > 1) return false;
      return sine() < q.sine();
    }
  };

  SizeFieldCriteria(double sine2_bound, double h, const SizeField* field, const CDT* cdt, std::size_t max_vertices)
      : b_(sine2_bound), h_(h), field_(field), cdt_(cdt), max_vertices_(max_vertices) {}

  class Is_bad {
   public:
    explicit Is_bad(const SizeFieldCriteria& c) : c_(&c) {}

    CGAL::Mesh_2::Face_badness operator()(const Quality& q) const {
      if (q.size() > 1) return CGAL::Mesh_2::IMPERATIVELY_BAD;
      return q.sine() < c_->b_ ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

    CGAL::Mesh_2::Face_badness operator()(const FH& fh, Quality& q) const {
      if (c_->cdt_->number_of_vertices() > c_->max_vertices_)
        throw InputError("mesh_polygon: refinement exceeded PolygonMeshOptions::max_vertices = " +
                         std::to_string(c_->max_vertices_) + " (max_edge_length = " + fmt(c_->h_) +
                         (c_->field_ ? ", with a size_field" : "") +
                         "); the size is probably too small for the domain. Increase the size "
                         "or raise max_vertices.");
      const Point& pa = fh->vertex(0)->point();
      const Point& pb = fh->vertex(1)->point();
      const Point& pc = fh->vertex(2)->point();
      const double a = CGAL::squared_distance(pb, pc);
      const double b = CGAL::squared_distance(pc, pa);
      const double c = CGAL::squared_distance(pa, pb);
      std::array<double, 3> l2{a, b, c};
      std::sort(l2.begin(), l2.end());
      double h = c_->h_;
      if (c_->field_ != nullptr) {
        const Vec<2> x((pa.x() + pb.x() + pc.x()) / 3.0, (pa.y() + pb.y() + pc.y()) / 3.0);
        const double hf = (*c_->field_)(x);
        if (!(hf > 0.0) || !std::isfinite(hf))
          throw InputError("mesh_polygon: size_field returned " + fmt(hf) + " at (" + fmt(x[0]) + ", " + fmt(x[1]) +
                           "); it must be positive and finite");
        h = std::min(h, hf);
      }
      q.second = l2[2] / (h * h);
      if (q.size() > 1) {
        q.first = 1;  // the sine is irrelevant for an oversized face
        return CGAL::Mesh_2::IMPERATIVELY_BAD;
      }
      const double area2 = 2.0 * CGAL::area(pa, pb, pc);
      q.first = area2 * area2 / (l2[2] * l2[1]);
      return q.sine() < c_->b_ ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

   private:
    const SizeFieldCriteria* c_;
  };

  [[nodiscard]] Is_bad is_bad_object() const { return Is_bad(*this); }

 private:
  double b_;
  double h_;
  const SizeField* field_;
  const CDT* cdt_;
  std::size_t max_vertices_;
};

struct Loop {
  std::string what;  // "outer loop 'name'" / "hole 2 'name'", for messages
  std::vector<Point> pts;
  std::vector<std::string> edge_names;
};

Loop prepare_loop(const PolygonLoop& in, const std::string& default_name, const std::string& kind) {
  Loop loop;
  const std::string name = in.name.empty() ? default_name : in.name;
  loop.what = kind + " '" + name + "'";
  const std::size_t n = in.vertices.size();
  if (n < 3)
    throw InputError("mesh_polygon: " + loop.what + " has " + std::to_string(n) +
                     " vertices; a polygon needs at least 3");
  if (!in.edge_names.empty() && in.edge_names.size() != n)
    throw InputError("mesh_polygon: " + loop.what + " has " + std::to_string(n) + " edges but edge_names has " +
                     std::to_string(in.edge_names.size()) +
                     " entries; give one name per edge (edge i runs from vertex i to i+1) or "
                     "none");
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2>& v = in.vertices[i];
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
      throw InputError("mesh_polygon: vertex " + std::to_string(i) + " of " + loop.what +
                       " has a non-finite coordinate");
    loop.pts.emplace_back(v[0], v[1]);
    const bool named = !in.edge_names.empty() && !in.edge_names[i].empty();
    loop.edge_names.push_back(named ? in.edge_names[i] : name);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (loop.pts[i] == loop.pts[(i + 1) % n])
      throw InputError("mesh_polygon: " + loop.what + " repeats vertex " + std::to_string(i) + " " + fmt(loop.pts[i]) +
                       " as vertex " + std::to_string((i + 1) % n) + "; remove the duplicate");
  return loop;
}

// Rejects loops that intersect themselves or each other (touching counts). Candidate pairs
// come from a sweep over x-sorted bounding boxes; the tests are CGAL's exact predicates.
void check_intersections(const std::vector<Loop>& loops) {
  struct E {
    int loop, edge;
    double xmin, xmax, ymin, ymax;
  };
  std::vector<E> edges;
  for (int l = 0; l < static_cast<int>(loops.size()); ++l) {
    const auto& p = loops[static_cast<std::size_t>(l)].pts;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Point& a = p[i];
      const Point& b = p[(i + 1) % p.size()];
      edges.push_back({l, static_cast<int>(i), std::min(a.x(), b.x()), std::max(a.x(), b.x()), std::min(a.y(), b.y()),
                       std::max(a.y(), b.y())});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const E& a, const E& b) { return a.xmin < b.xmin; });
  auto seg = [&](const E& e, Point& a, Point& b) {
    const auto& p = loops[static_cast<std::size_t>(e.loop)].pts;
    a = p[static_cast<std::size_t>(e.edge)];
    b = p[(static_cast<std::size_t>(e.edge) + 1) % p.size()];
  };
  auto describe = [&](const E& e) {
    Point a, b;
    seg(e, a, b);
    return "edge " + std::to_string(e.edge) + " " + fmt(a) + "-" + fmt(b);
  };
  for (std::size_t i = 0; i < edges.size(); ++i) {
    for (std::size_t j = i + 1; j < edges.size() && edges[j].xmin <= edges[i].xmax; ++j) {
      const E& e1 = edges[i];
      const E& e2 = edges[j];
      if (e1.ymax < e2.ymin || e2.ymax < e1.ymin) continue;
      Point a1, b1, a2, b2;
      seg(e1, a1, b1);
      seg(e2, a2, b2);
      if (e1.loop == e2.loop) {
        const Loop& loop = loops[static_cast<std::size_t>(e1.loop)];
        const int n = static_cast<int>(loop.pts.size());
        const bool e2_follows = e2.edge == (e1.edge + 1) % n;
        const bool e1_follows = e1.edge == (e2.edge + 1) % n;
        if (e2_follows || e1_follows) {
          // Consecutive edges p->q->r share q; they overlap only if the loop folds back.
          const Point& p = e2_follows ? a1 : a2;
          const Point& q = e2_follows ? b1 : b2;
          const Point& r = e2_follows ? b2 : b1;
          if (CGAL::collinear(p, q, r) && !CGAL::collinear_are_ordered_along_line(p, q, r))
            throw InputError("mesh_polygon: " + loop.what + " is self-intersecting: it folds " + "back on itself at " +
                             fmt(q) + " (" + describe(e1) + " overlaps " + describe(e2) + ")");
          continue;
        }
        if (CGAL::do_intersect(Segment(a1, b1), Segment(a2, b2)))
          throw InputError("mesh_polygon: " + loop.what + " is self-intersecting: " + describe(e1) + " meets " +
                           describe(e2));
      } else if (CGAL::do_intersect(Segment(a1, b1), Segment(a2, b2))) {
        throw InputError("mesh_polygon: " + loops[static_cast<std::size_t>(e1.loop)].what + " and " +
                         loops[static_cast<std::size_t>(e2.loop)].what + " intersect or touch: " + describe(e1) +
                         " of the first meets " + describe(e2) + " of the second; loops must be disjoint");
      }
    }
  }
}

bool strictly_inside(const Point& x, const std::vector<Point>& polygon) {
  return CGAL::bounded_side_2(polygon.begin(), polygon.end(), x, K()) == CGAL::ON_BOUNDED_SIDE;
}

// A point strictly inside a simple polygon. A horizontal line y = y0 strictly between two
// consecutive distinct vertex ordinates crosses only edge interiors, transversally; its sorted
// crossings x_0 < x_1 < ... bound the inside intervals [x_0, x_1], [x_2, x_3], ... (even-odd
// rule), so the midpoint of the widest interval is inside. The result is verified exactly.
Point interior_point(const Loop& loop) {
  const auto& p = loop.pts;
  std::vector<double> ys;
  for (const Point& v : p) ys.push_back(v.y());
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  std::vector<std::pair<double, double>> strips;  // (gap, y0), widest first
  for (std::size_t i = 0; i + 1 < ys.size(); ++i) strips.emplace_back(ys[i + 1] - ys[i], 0.5 * (ys[i] + ys[i + 1]));
  std::sort(strips.begin(), strips.end(), std::greater<>());
  for (const auto& [gap, y0] : strips) {
    std::vector<double> xs;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Point& a = p[i];
      const Point& b = p[(i + 1) % p.size()];
      if ((a.y() < y0) != (b.y() < y0)) xs.push_back(a.x() + (y0 - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
    std::sort(xs.begin(), xs.end());
    double best = -1.0, xm = 0.0;
    for (std::size_t i = 0; i + 1 < xs.size(); i += 2)
      if (xs[i + 1] - xs[i] > best) best = xs[i + 1] - xs[i], xm = 0.5 * (xs[i] + xs[i + 1]);
    if (best > 0.0 && strictly_inside(Point(xm, y0), p)) return {xm, y0};
  }
  throw Error("mesh_polygon: could not find a point strictly inside " + loop.what + " (degenerate polygon?)");
}

double polygon_area(const std::vector<Point>& p) {
  return std::abs(CGAL::to_double(CGAL::polygon_area_2(p.begin(), p.end(), K())));
}

}  // namespace

// A triangle whose edges are at most h has area at most sqrt(3)/4 h^2 (the equilateral one), so
// F >= A / (sqrt(3)/4 h^2); Euler's formula for a triangulated region with k holes,
// F = 2V - V_boundary - 2 + 2k, gives V > F/2 - k.
double polygon_mesh_min_vertices(double area, double h, std::size_t n_holes) {
  return area / (std::sqrt(3.0) / 2.0 * h * h) - static_cast<double>(n_holes);
}

Mesh<2> mesh_polygon(const PolygonDomain& domain, const PolygonMeshOptions& options) {
  // ---- options and loops ----
  const double h = options.max_edge_length;
  if (!(h > 0.0) || !std::isfinite(h))
    throw InputError("mesh_polygon: max_edge_length must be positive and finite (got " + fmt(h) + ")");
  const double angle = options.min_angle_deg;
  if (!(angle >= 0.0 && angle <= 34.0))
    throw InputError("mesh_polygon: min_angle_deg must be in [0, 34] degrees (got " + fmt(angle) +
                     "); Delaunay refinement may not terminate for larger bounds");
  std::vector<Loop> loops;
  loops.push_back(prepare_loop(domain.outer, "outer", "outer loop"));
  for (std::size_t k = 0; k < domain.holes.size(); ++k)
    loops.push_back(prepare_loop(domain.holes[k], "hole" + std::to_string(k), "hole " + std::to_string(k)));
  check_intersections(loops);
  const Loop& outer = loops[0];
  std::vector<Point> seeds;
  for (std::size_t k = 1; k < loops.size(); ++k) {
    // Loops are disjoint, so one vertex decides the relative position of two loops.
    if (!strictly_inside(loops[k].pts[0], outer.pts))
      throw InputError("mesh_polygon: " + loops[k].what + " is not inside " + outer.what + " (its vertex 0 " +
                       fmt(loops[k].pts[0]) + " lies outside); holes must lie strictly inside the outer loop");
    for (std::size_t j = 1; j < loops.size(); ++j)
      if (j != k && strictly_inside(loops[k].pts[0], loops[j].pts))
        throw InputError("mesh_polygon: " + loops[k].what + " lies inside " + loops[j].what +
                         "; nested holes are not supported (mesh the inner region separately)");
    seeds.push_back(interior_point(loops[k]));
  }

  // Fail fast on a size that is far too small.
  double area = polygon_area(outer.pts);
  for (std::size_t k = 1; k < loops.size(); ++k) area -= polygon_area(loops[k].pts);
  const double min_vertices = polygon_mesh_min_vertices(area, h, domain.holes.size());
  if (min_vertices > static_cast<double>(options.max_vertices))
    throw InputError("mesh_polygon: max_edge_length = " + fmt(h) + " needs at least " + fmt(min_vertices) +
                     " vertices for a domain of area " + fmt(area) + ", more than PolygonMeshOptions::max_vertices = " +
                     std::to_string(options.max_vertices) + "; increase the size or raise max_vertices");
  // The memory guard on the same lower bound, before anything is allocated (T6: about four
  // nodes per vertex).
  check_problem_size(min_vertices * (options.quadratic ? 4.0 : 1.0), 2,
                     "mesh_polygon: max_edge_length = " + fmt(h) + " on a domain of area " + fmt(area));

  // ---- constrained Delaunay triangulation and refinement ----
  CDT cdt;
  std::vector<std::vector<VH>> loop_vertices(loops.size());
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (const Point& p : loops[l].pts) loop_vertices[l].push_back(cdt.insert(p));
  for (const auto& vs : loop_vertices)
    for (std::size_t i = 0; i < vs.size(); ++i) cdt.insert_constraint(vs[i], vs[(i + 1) % vs.size()]);

  // CGAL's shape bound is b = sin^2(alpha_min) = 1 / (4 B^2), B the circumradius-to-shortest-edge
  // bound (CGAL Mesh_2 manual, Delaunay_mesh_criteria_2).
  const double s = std::sin(angle * std::numbers::pi / 180.0);
  const SizeFieldCriteria criteria(s * s, h, options.size_field ? &options.size_field : nullptr, &cdt,
                                   options.max_vertices);
  CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), criteria, false);

  // ---- cells and corner nodes ----
  Mesh<2> mesh;
  mesh.cell_type = options.quadratic ? CellType::T6 : CellType::T3;
  const int npc = mesh.nodes_per_cell();
  std::unordered_map<VH, Index> node_of;
  std::unordered_map<FH, Index> cell_of;
  auto node = [&](VH v) {
    auto [it, inserted] = node_of.try_emplace(v, mesh.n_nodes());
    if (inserted) mesh.nodes.emplace_back(v->point().x(), v->point().y());
    return it->second;
  };
  for (FH f : cdt.finite_face_handles()) {
    if (!f->is_in_domain()) continue;
    cell_of.emplace(f, static_cast<Index>(cell_of.size()));
    for (int i = 0; i < 3; ++i) mesh.connectivity.push_back(node(f->vertex(i)));
    for (int i = 3; i < npc; ++i) mesh.connectivity.push_back(-1);
  }
  if (cell_of.empty()) throw Error("mesh_polygon: the refined triangulation has no cells");

  // ---- T6 midpoints, shared through the sorted corner pair of each edge ----
  if (options.quadratic) {
    std::map<std::pair<Index, Index>, Index> midpoint_of;
    const Index nc = mesh.n_cells();
    for (Index c = 0; c < nc; ++c) {
      Index* cn = mesh.connectivity.data() + static_cast<std::size_t>(c) * 6;
      for (int e = 0; e < 3; ++e) {
        const Index a = cn[e], b = cn[(e + 1) % 3];
        auto [it, inserted] = midpoint_of.try_emplace(std::minmax(a, b), mesh.n_nodes());
        if (inserted) {
          const Vec<2> m = 0.5 * (mesh.nodes[static_cast<std::size_t>(a)] + mesh.nodes[static_cast<std::size_t>(b)]);
          mesh.nodes.push_back(m);
        }
        cn[3 + e] = it->second;
      }
    }
  }

  // ---- boundary groups: walk each input edge along its chain of constrained sub-edges ----
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& vs = loop_vertices[l];
    for (std::size_t k = 0; k < vs.size(); ++k) {
      const VH va = vs[k], vb = vs[(k + 1) % vs.size()];
      const std::string& name = loops[l].edge_names[k];
      auto& facets = mesh.boundaries[name];
      auto& nset = mesh.node_sets[name];
      const double dx = vb->point().x() - va->point().x();
      const double dy = vb->point().y() - va->point().y();
      const double len = std::hypot(dx, dy);
      VH v = va;
      std::size_t steps = 0;
      while (v != vb) {
        // The next vertex along the edge: the constrained neighbour best aligned with a->b.
        // Sub-edge directions match a->b to round-off; other constraints at v differ by the
        // polygon's corner angle or point backwards.
        VH next;
        double best = -2.0;
        auto ec = cdt.incident_edges(v);
        const auto done = ec;
        do {
          if (!cdt.is_constrained(*ec)) continue;
          const FH f = ec->first;
          const int i = ec->second;
          const VH w = f->vertex(CDT::cw(i)) == v ? f->vertex(CDT::ccw(i)) : f->vertex(CDT::cw(i));
          const double wx = w->point().x() - v->point().x();
          const double wy = w->point().y() - v->point().y();
          const double cosine = (wx * dx + wy * dy) / (std::hypot(wx, wy) * len);
          if (cosine > best) best = cosine, next = w;
        } while (++ec != done);
        if (best < 1.0 - 1e-8 || ++steps > cdt.number_of_vertices())
          throw Error("mesh_polygon: lost the constrained edge chain of edge " + std::to_string(k) + " of " +
                      loops[l].what + " at " + fmt(v->point()));
        FH f;
        int i = 0;
        if (!cdt.is_edge(v, next, f, i))
          throw Error("mesh_polygon: constrained sub-edge missing from the triangulation");
        if (cdt.is_infinite(f) || !f->is_in_domain()) {
          const FH g = f->neighbor(i);
          i = cdt.mirror_index(f, i);
          f = g;
        }
        const FH other = f->neighbor(i);
        if (cdt.is_infinite(f) || !f->is_in_domain() || (!cdt.is_infinite(other) && other->is_in_domain()))
          throw Error("mesh_polygon: boundary sub-edge at " + fmt(v->point()) +
                      " does not separate the domain from the outside");
        const Index cell = cell_of.at(f);
        const int face = (i + 1) % 3;  // CGAL edge i = (vertex i+1, vertex i+2) = our face i+1
        facets.push_back({cell, face});
        for (int a : face_nodes(mesh.cell_type, face))
          nset.push_back(mesh.connectivity[static_cast<std::size_t>(cell * npc + a)]);
        v = next;
      }
    }
  }
  // Each polygon corner as a one-node set "<edge ending there>_<edge starting there>" (as the
  // structured meshes' xmin_ymin), for point constraints; unnamed or equal neighbours give none.
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& vs = loop_vertices[l];
    const auto& names = loops[l].edge_names;
    for (std::size_t k = 0; k < vs.size(); ++k) {
      const std::string& before = names[(k + vs.size() - 1) % vs.size()];
      const std::string& after = names[k];
      const auto node = node_of.find(vs[k]);
      if (before.empty() || after.empty() || before == after || node == node_of.end()) continue;
      mesh.node_sets[before + "_" + after] = {node->second};
    }
  }
  for (auto& [name, nset] : mesh.node_sets) {
    std::sort(nset.begin(), nset.end());
    nset.erase(std::unique(nset.begin(), nset.end()), nset.end());
  }
  return mesh;
}

}  // namespace xefg
