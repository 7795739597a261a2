#include "framework/geometry/curved_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>

#include "framework/core/error.hpp"
#include "framework/core/suggest.hpp"

namespace xefg {
namespace {

std::string point_text(const Vec<2>& p) {
  std::string s = "(";
  s += std::to_string(p[0]);
  s += ", ";
  s += std::to_string(p[1]);
  s += ')';
  return s;
}

// The loop as a polygon; `size_at` bounds the chord length of arcs.
PolygonLoop discretise_loop(const CurveLoop& loop, const std::function<double(const Vec<2>&)>& size_at) {
  PolygonLoop out;
  out.name = loop.name;
  if (loop.edges.empty()) throw InputError("polygon loop '" + loop.name + "' has no edges");
  Vec<2> from = loop.start;
  for (std::size_t e = 0; e < loop.edges.size(); ++e) {
    const CurveEdge& edge = loop.edges[e];
    const std::string& name = edge.name.empty() ? loop.name : edge.name;
    if (!edge.center) {
      if ((edge.to - from).norm() <= 1e-14 * (1.0 + from.norm()))
        throw InputError("polygon loop '" + loop.name + "', edge " + std::to_string(e) + " ('" + name +
                         "'): zero length (from " + point_text(from) + " to itself)");
      out.vertices.push_back(from);
      out.edge_names.push_back(name);
      from = edge.to;
      continue;
    }
    const Vec<2> c = *edge.center;
    const double r = (from - c).norm(), r_to = (edge.to - c).norm();
    if (!(r > 0.0) || std::abs(r - r_to) > 1e-6 * r)
      throw InputError("polygon loop '" + loop.name + "', arc " + std::to_string(e) + " ('" + name +
                       "'): its ends are not equidistant from the centre " + point_text(c) + " (radii " +
                       std::to_string(r) + " and " + std::to_string(r_to) + ")");
    const double a0 = std::atan2(from[1] - c[1], from[0] - c[0]);
    double a1 = std::atan2(edge.to[1] - c[1], edge.to[0] - c[0]);
    const double two_pi = 2.0 * std::numbers::pi;
    double sweep = edge.clockwise ? a0 - a1 : a1 - a0;
    while (sweep <= 1e-12) sweep += two_pi;  // equal ends: a full circle
    const double h = std::min(size_at(from), size_at(edge.to));
    int n = std::max({edge.segments, static_cast<int>(std::ceil(sweep * r / h)),
                      static_cast<int>(std::ceil(sweep / (0.5 * std::numbers::pi))) * 2});
    n = std::max(n, 3);
    for (int k = 0; k < n; ++k) {
      const double t = a0 + (edge.clockwise ? -1.0 : 1.0) * sweep * static_cast<double>(k) / n;
      out.vertices.push_back(k == 0 ? from : Vec<2>(c[0] + r * std::cos(t), c[1] + r * std::sin(t)));
      out.edge_names.push_back(name);
    }
    from = edge.to;
  }
  if ((from - loop.start).norm() > 1e-9 * (1.0 + loop.start.norm()))
    throw InputError("polygon loop '" + loop.name + "' is not closed: its last edge ends at " + point_text(from) +
                     ", not at its start " + point_text(loop.start));
  return out;
}

double distance_to_segment(const Vec<2>& x, const Vec<2>& a, const Vec<2>& b) {
  const Vec<2> d = b - a;
  const double t = std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (x - a - t * d).norm();
}

}  // namespace

std::function<double(const Vec<2>&)> refinement_size_field(const PolygonDomain& domain,
                                                           const std::vector<SizeRefinement>& refinements) {
  if (refinements.empty()) return {};
  struct Target {
    std::vector<std::pair<Vec<2>, Vec<2>>> segments;
    double size, growth;
  };
  std::vector<Target> targets;
  std::set<std::string> known;
  auto for_each_edge = [&](auto&& f) {
    for (const PolygonLoop* loop : [&] {
           std::vector<const PolygonLoop*> loops{&domain.outer};
           for (const auto& h : domain.holes) loops.push_back(&h);
           return loops;
         }()) {
      const std::size_t n = loop->vertices.size();
      for (std::size_t i = 0; i < n; ++i) f(loop->edge_names[i], loop->vertices[i], loop->vertices[(i + 1) % n]);
    }
  };
  for_each_edge([&](const std::string& name, const Vec<2>&, const Vec<2>&) { known.insert(name); });
  for (const SizeRefinement& r : refinements) {
    Target t{{}, r.size, r.growth};
    if (r.point) {
      t.segments.emplace_back(*r.point, *r.point);
    } else {
      for_each_edge([&](const std::string& name, const Vec<2>& a, const Vec<2>& b) {
        if (name == r.boundary) t.segments.emplace_back(a, b);
      });
      if (t.segments.empty())
        throw InputError(unknown_name_message("boundary", r.boundary, {known.begin(), known.end()}));
    }
    targets.push_back(std::move(t));
  }
  return [targets = std::move(targets)](const Vec<2>& x) {
    double h = std::numeric_limits<double>::infinity();
    for (const Target& t : targets) {
      double d = std::numeric_limits<double>::infinity();
      for (const auto& [a, b] : t.segments) d = std::min(d, a == b ? (x - a).norm() : distance_to_segment(x, a, b));
      h = std::min(h, t.size + t.growth * d);
    }
    return h;
  };
}

PolygonDomain discretise(const CurvedPolygon& domain, double max_size, const std::vector<SizeRefinement>& refinements) {
  // Arcs are split at the local size, so first a straight-chord version (arc ends only) for the
  // refinement targets: distances to an arc's chord bound those to the arc well enough here.
  PolygonDomain coarse;
  auto corners = [](const CurveLoop& loop) {
    PolygonLoop out;
    out.name = loop.name;
    Vec<2> from = loop.start;
    for (const CurveEdge& e : loop.edges) {
      out.vertices.push_back(from);
      out.edge_names.push_back(e.name.empty() ? loop.name : e.name);
      if (e.center && (e.to - from).norm() <= 1e-12 * (1.0 + from.norm())) {  // full circle: add the opposite point
        out.vertices.push_back(2.0 * *e.center - from);
        out.edge_names.push_back(e.name.empty() ? loop.name : e.name);
      }
      from = e.to;
    }
    return out;
  };
  coarse.outer = corners(domain.outer);
  for (const auto& h : domain.holes) coarse.holes.push_back(corners(h));
  const auto field = refinement_size_field(coarse, refinements);
  const auto size_at = [&](const Vec<2>& x) { return field ? std::min(max_size, field(x)) : max_size; };
  PolygonDomain out;
  out.outer = discretise_loop(domain.outer, size_at);
  for (const auto& h : domain.holes) out.holes.push_back(discretise_loop(h, size_at));
  return out;
}

ArcProjection arc_projection(const CurvedPolygon& domain) {
  struct Circle {
    Vec<2> center = Vec<2>::Zero();
    double radius = 0.0;
    bool straight = false;  ///< the boundary also has a straight edge, or a second circle
  };
  std::map<std::string, Circle> circles;
  // Unnamed loops take the mesher's names ("outer", "hole<k>").
  const auto add_loop = [&](const CurveLoop& loop, const std::string& fallback) {
    const std::string& loop_name = loop.name.empty() ? fallback : loop.name;
    Vec<2> from = loop.start;
    for (const CurveEdge& e : loop.edges) {
      const std::string& name = e.name.empty() ? loop_name : e.name;
      if (!e.center) {
        circles[name].straight = true;
      } else {
        const auto [it, fresh] = circles.try_emplace(name, Circle{*e.center, (from - *e.center).norm()});
        if (!fresh && (it->second.center - *e.center).norm() > 1e-12 * it->second.radius) it->second.straight = true;
      }
      from = e.to;
    }
  };
  add_loop(domain.outer, "outer");
  for (std::size_t k = 0; k < domain.holes.size(); ++k) add_loop(domain.holes[k], "hole" + std::to_string(k));
  std::erase_if(circles, [](const auto& entry) { return entry.second.straight; });
  return [circles](const std::string& boundary, const Vec<2>& x) -> Vec<2> {
    const auto it = circles.find(boundary);
    if (it == circles.end()) return x;
    const Vec<2> d = x - it->second.center;
    return it->second.center + it->second.radius * d / d.norm();
  };
}

void snap_to_arcs(Mesh<2>& mesh, const ArcProjection& project) {
  for (const auto& entry : mesh.boundaries) {
    const std::string& name = entry.first;
    for (const Index node : mesh.boundary_nodes(name)) {
      auto& x = mesh.nodes[static_cast<std::size_t>(node)];
      x = project(name, x);
    }
  }
}

}  // namespace xefg
