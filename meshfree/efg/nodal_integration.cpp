#include "meshfree/efg/nodal_integration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

#include "framework/core/error.hpp"
#include "framework/mesh/delaunay_neighbours.hpp"
#include "framework/mesh/reference_element.hpp"

namespace xefg {
namespace {

/// The half-plane (x − m)·d ≤ 0. For the bisector of nodes L and J, m = (x_L + x_J)/2 and
/// d = x_J − x_L: swapping L and J negates d exactly, so the crossing parameter fa/(fa − fb)
/// of a segment with the bisector is bitwise the same seen from either cell.
struct HalfPlane {
  Vec<2> m, d;
  [[nodiscard]] double operator()(const Vec<2>& x) const { return (x - m).dot(d); }
};

HalfPlane bisector(const Vec<2>& xl, const Vec<2>& xj) {
  return {0.5 * (xl + xj), xj - xl};
}

/// A convex polygon; edge i runs from v[i] to v[i+1] and lies on the half-plane tag[i]: a node
/// index (its bisector with the cell's node) or −1 − k for side k of the bounding box.
struct TaggedPolygon {
  std::vector<Vec<2>> v;
  std::vector<Index> tag;
  void push(const Vec<2>& x, Index t) {
    v.push_back(x);
    tag.push_back(t);
  }
};

// Keeps the part of `in` where h ≤ 0 (Sutherland–Hodgman, one plane); the new edge gets `tag`.
void clip(const TaggedPolygon& in, const HalfPlane& h, Index tag, TaggedPolygon& out) {
  out.v.clear();
  out.tag.clear();
  const std::size_t n = in.v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2>& a = in.v[i];
    const Vec<2>& b = in.v[(i + 1) % n];
    const double fa = h(a), fb = h(b);
    if (fa <= 0.0) {
      if (fb > 0.0) {
        if (fa < 0.0) {
          out.push(a, in.tag[i]);
          out.push(a + (fa / (fa - fb)) * (b - a), tag);
        } else {
          out.push(a, tag);
        }
      } else {
        out.push(a, in.tag[i]);
      }
    } else if (fb < 0.0) {
      out.push(a + (fa / (fa - fb)) * (b - a), in.tag[i]);
    }
  }
}

/// Uniform bins over the boundary segments (CSR), to find the segments near a box in O(1).
class SegmentBins {
 public:
  SegmentBins(const std::vector<OrientedSegment>& segments, const Vec<2>& lo, const Vec<2>& hi, double size,
              std::size_t max_bins)
      : lo_(lo), stamp_(segments.size(), -1) {
    const Vec<2> extent = hi - lo;
    size = std::max(size, std::sqrt(extent[0] * extent[1] / static_cast<double>(std::max<std::size_t>(max_bins, 1))));
    inv_ = 1.0 / size;
    for (int k = 0; k < 2; ++k) n_[k] = std::max(1, static_cast<int>(std::ceil(extent[k] * inv_)));
    offsets_.assign(static_cast<std::size_t>(n_[0]) * static_cast<std::size_t>(n_[1]) + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
      for (std::size_t s = 0; s < segments.size(); ++s)
        for_each_bin(segments[s].a.cwiseMin(segments[s].b), segments[s].a.cwiseMax(segments[s].b),
                     [&](std::size_t bin) {
                       if (pass == 0)
                         ++offsets_[bin + 1];
                       else
                         ids_[static_cast<std::size_t>(fill_[bin]++)] = static_cast<Index>(s);
                     });
      if (pass == 0) {
        for (std::size_t b = 1; b < offsets_.size(); ++b) offsets_[b] += offsets_[b - 1];
        ids_.resize(static_cast<std::size_t>(offsets_.back()));
        fill_.assign(offsets_.begin(), offsets_.end() - 1);
      }
    }
  }
  /// Replaces `out` with the segments whose bins overlap the box [lo, hi], each once.
  void near(const Vec<2>& lo, const Vec<2>& hi, std::vector<Index>& out) {
    out.clear();
    ++query_;
    for_each_bin(lo, hi, [&](std::size_t bin) {
      for (Index k = offsets_[bin]; k < offsets_[bin + 1]; ++k) {
        const Index s = ids_[static_cast<std::size_t>(k)];
        if (stamp_[static_cast<std::size_t>(s)] != query_) {
          stamp_[static_cast<std::size_t>(s)] = query_;
          out.push_back(s);
        }
      }
    });
  }

 private:
  template <class F>
  void for_each_bin(const Vec<2>& lo, const Vec<2>& hi, F&& f) const {
    int i0[2], i1[2];
    for (int k = 0; k < 2; ++k) {
      i0[k] = std::clamp(static_cast<int>(std::floor((lo[k] - lo_[k]) * inv_)), 0, n_[k] - 1);
      i1[k] = std::clamp(static_cast<int>(std::floor((hi[k] - lo_[k]) * inv_)), 0, n_[k] - 1);
    }
    for (int j = i0[1]; j <= i1[1]; ++j)
      for (int i = i0[0]; i <= i1[0]; ++i)
        f(static_cast<std::size_t>(j) * static_cast<std::size_t>(n_[0]) + static_cast<std::size_t>(i));
  }
  Vec<2> lo_;
  double inv_ = 1.0;
  int n_[2] = {1, 1};
  std::vector<Index> offsets_, ids_, fill_;
  std::vector<Index> stamp_;
  Index query_ = -1;
};

/// A Voronoi edge shared by cells owner < other, computed once from the owner's polygon.
struct SharedEdge {
  Index owner = -1, other = -1;
  Index first_piece = 0, n_pieces = 0;            ///< its parts inside Ω, in segments_ (owner's orientation)
  bool start_inside = false, end_inside = false;  ///< Ω-status at its ends (owner's orientation)
};

/// Where ∂Ω crosses a Voronoi edge: parameter u along it, the point (the one the crossing
/// segment's clipped piece ends at), and whether the edge continues inside Ω after it.
struct Crossing {
  double u;
  Vec<2> x;
  bool after_inside;
};

}  // namespace

namespace {

/// The faces of a 2D mesh that belong to one cell only, oriented with the cell on their left,
/// sorted by their vertex pair: f(from, to, facet) for each.
template <class F>
void for_each_boundary_face(const Mesh<2>& mesh, F&& f) {
  struct Face {
    Index lo, hi, from, to;
    BoundaryFacet facet;
  };
  std::vector<Face> faces;
  const CellTypeInfo info = cell_info(mesh.cell_type);
  faces.reserve(static_cast<std::size_t>(mesh.n_cells() * info.n_faces));
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const auto cell = mesh.cell_nodes(c);
    for (int k = 0; k < info.n_faces; ++k) {
      const auto local = face_nodes(mesh.cell_type, k);
      const Index from = cell[static_cast<std::size_t>(local[0])], to = cell[static_cast<std::size_t>(local[1])];
      faces.push_back({std::min(from, to), std::max(from, to), from, to, {c, k}});
    }
  }
  std::sort(faces.begin(), faces.end(),
            [](const Face& x, const Face& y) { return x.lo < y.lo || (x.lo == y.lo && x.hi < y.hi); });
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].lo == faces[i].lo && faces[j].hi == faces[i].hi) ++j;
    if (j == i + 1) f(faces[i].from, faces[i].to, faces[i].facet);
    i = j;
  }
}

}  // namespace

std::vector<OrientedSegment> NodalIntegration::boundary_of(const Mesh<2>& mesh) {
  std::vector<OrientedSegment> out;
  for_each_boundary_face(mesh, [&](Index from, Index to, const BoundaryFacet&) {
    out.push_back({mesh.nodes[static_cast<std::size_t>(from)], mesh.nodes[static_cast<std::size_t>(to)]});
  });
  return out;
}

std::vector<BoundaryFacet> NodalIntegration::boundary_facets_of(const Mesh<2>& mesh) {
  std::vector<BoundaryFacet> out;
  for_each_boundary_face(mesh, [&](Index, Index, const BoundaryFacet& facet) { out.push_back(facet); });
  return out;
}

NodalIntegration::NodalIntegration(const Mesh<2>& mesh, bool smoothed, int edge_gauss_points)
    : NodalIntegration(mesh.nodes, boundary_of(mesh), smoothed, edge_gauss_points) {
  source_mesh_ = &mesh;
  segment_facets_ = boundary_facets_of(mesh);
}

NodalIntegration::NodalIntegration(const std::vector<Vec<2>>& nodes, const std::vector<OrientedSegment>& boundary,
                                   bool smoothed, int edge_gauss_points)
    : nodes_(nodes), smoothed_(smoothed), edge_rule_(gauss_legendre(edge_gauss_points)) {
  const std::size_t n = nodes_.size();
  if (n == 0 || boundary.size() < 3) throw InputError("nodal integration: needs nodes and a closed domain boundary");
  Vec<2> lo = boundary[0].a, hi = boundary[0].a;
  double mean_length = 0.0;
  for (const auto& s : boundary) {
    lo = lo.cwiseMin(s.a).cwiseMin(s.b);
    hi = hi.cwiseMax(s.a).cwiseMax(s.b);
    mean_length += (s.b - s.a).norm() / static_cast<double>(boundary.size());
  }
  for (const auto& x : nodes_) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const Vec<2> centre = 0.5 * (lo + hi);
  for (const auto& s : boundary) domain_area_ += 0.5 * cross(s.a - centre, s.b - centre);
  if (!(domain_area_ > 0.0))
    throw InputError("nodal integration: the domain boundary must enclose a positive area with the domain on its left");
  const double diag = (hi - lo).norm();
  const double tol = 1e-12 * diag;  // shorter pieces are round-off
  // The box: Ω strictly inside, so its sides are outside Ω.
  lo.array() -= 0.01 * diag;
  hi.array() += 0.01 * diag;
  const std::array<HalfPlane, 4> box = {HalfPlane{lo, Vec<2>(0, -1)}, HalfPlane{lo, Vec<2>(-1, 0)},
                                        HalfPlane{hi, Vec<2>(0, 1)}, HalfPlane{hi, Vec<2>(1, 0)}};
  auto half_plane = [&](Index cell, Index tag) {
    return tag >= 0 ? bisector(nodes_[static_cast<std::size_t>(cell)], nodes_[static_cast<std::size_t>(tag)])
                    : box[static_cast<std::size_t>(-1 - tag)];
  };

  // Voronoi cells V_L: the box clipped by the bisectors of the Delaunay neighbours (CSR).
  const DelaunayNeighbours neighbours = delaunay_neighbours(nodes_);
  std::vector<Index> poly_offsets(n + 1, 0);
  std::vector<Vec<2>> poly_v;
  std::vector<Index> poly_tag;
  poly_v.reserve(7 * n);
  poly_tag.reserve(7 * n);
  TaggedPolygon poly, scratch;
  for (std::size_t l = 0; l < n; ++l) {
    if (n > 1 && neighbours.of(static_cast<Index>(l)).empty())
      throw InputError("nodal integration: node " + std::to_string(l) +
                       " duplicates another node (it has no Voronoi cell of its own)");
    poly.v = {lo, Vec<2>(hi[0], lo[1]), hi, Vec<2>(lo[0], hi[1])};
    poly.tag = {-1, -4, -3, -2};  // the sides y = lo, x = hi, y = hi, x = lo
    for (const Index j : neighbours.of(static_cast<Index>(l))) {
      clip(poly, half_plane(static_cast<Index>(l), j), j, scratch);
      std::swap(poly, scratch);
    }
    poly_v.insert(poly_v.end(), poly.v.begin(), poly.v.end());
    poly_tag.insert(poly_tag.end(), poly.tag.begin(), poly.tag.end());
    poly_offsets[l + 1] = static_cast<Index>(poly_v.size());
  }
  auto edge_length = [&](std::size_t k, std::size_t first, std::size_t end) {
    return (poly_v[k + 1 == end ? first : k + 1] - poly_v[k]).norm();
  };

  // Pair the two sides of every Voronoi edge: one SharedEdge, computed by the lower node.
  std::vector<Index> poly_edge(poly_v.size(), -1);
  std::vector<SharedEdge> edges;
  for (std::size_t l = 0; l < n; ++l) {
    const auto f0 = static_cast<std::size_t>(poly_offsets[l]), f1 = static_cast<std::size_t>(poly_offsets[l + 1]);
    for (std::size_t k = f0; k < f1; ++k) {
      const Index j = poly_tag[k];
      if (j < 0 || static_cast<std::size_t>(j) < l) continue;
      const auto g0 = static_cast<std::size_t>(poly_offsets[static_cast<std::size_t>(j)]),
                 g1 = static_cast<std::size_t>(poly_offsets[static_cast<std::size_t>(j) + 1]);
      std::size_t m = g0;
      while (m < g1 && poly_tag[m] != static_cast<Index>(l)) ++m;
      if (m == g1) continue;  // checked below
      if (std::max(edge_length(k, f0, f1), edge_length(m, g0, g1)) <= tol) continue;
      poly_edge[k] = poly_edge[m] = static_cast<Index>(edges.size());
      edges.push_back({static_cast<Index>(l), j});
    }
  }
  for (std::size_t l = 0; l < n; ++l) {
    const auto f0 = static_cast<std::size_t>(poly_offsets[l]), f1 = static_cast<std::size_t>(poly_offsets[l + 1]);
    for (std::size_t k = f0; k < f1; ++k)
      if (poly_tag[k] >= 0 && poly_edge[k] < 0 && edge_length(k, f0, f1) > tol)
        throw NumericalError("nodal integration: the Voronoi cells of nodes " + std::to_string(l) + " and " +
                             std::to_string(poly_tag[k]) + " disagree about their common edge");
  }

  // Clip to Ω, cell by cell in node order (a shared edge's owner comes first):
  //   ∂Ω ∩ V_L: each boundary segment near V_L clipped to V_L's half-planes (Cyrus–Beck);
  //   V_L's edges ∩ Ω: split where ∂Ω crosses them; the part after a crossing is inside Ω
  //   iff ∂Ω (Ω on its left) turns the edge's direction to its left there. Edges ∂Ω does not
  //   cross take the status of the neighbouring edge's end (box sides are outside); a cell no
  //   edge of which is crossed is inside Ω unless ∂Ω ∩ V_L (closed loops then) encloses
  //   positive area, i.e. islands of Ω inside V_L.
  SegmentBins bins(boundary, lo, hi, mean_length, 4 * (n + boundary.size()));
  std::vector<Index> near;
  std::vector<OrientedSegment> pieces;
  std::vector<PieceSource> sources;
  std::vector<Crossing> crossings;
  std::vector<std::size_t> crossing_offsets;
  struct Status {
    bool known, start, end;
  };
  std::vector<Status> status;
  cell_offsets_.assign(n + 1, 0);
  areas_.assign(n, 0.0);
  double total = 0.0;
  for (std::size_t l = 0; l < n; ++l) {
    const Vec<2>& xl = nodes_[l];
    const auto f0 = static_cast<std::size_t>(poly_offsets[l]), f1 = static_cast<std::size_t>(poly_offsets[l + 1]);
    const std::size_t ne = f1 - f0;
    Vec<2> clo = poly_v[f0], chi = poly_v[f0];
    for (std::size_t k = f0; k < f1; ++k) clo = clo.cwiseMin(poly_v[k]), chi = chi.cwiseMax(poly_v[k]);
    // ∂Ω ∩ V_L.
    pieces.clear();
    sources.clear();
    double island_area = 0.0;
    bins.near(clo, chi, near);
    for (const Index s : near) {
      const Vec<2>& a = boundary[static_cast<std::size_t>(s)].a;
      const Vec<2>& b = boundary[static_cast<std::size_t>(s)].b;
      double t0 = 0.0, t1 = 1.0;
      for (std::size_t k = f0; k < f1 && t0 < t1; ++k) {
        const HalfPlane h = half_plane(static_cast<Index>(l), poly_tag[k]);
        const double fa = h(a), fb = h(b);
        if (fa > 0.0 && fb > 0.0)
          t1 = -1.0;
        else if (fa > 0.0 && fb <= 0.0)
          t0 = std::max(t0, fa / (fa - fb));
        else if (fa <= 0.0 && fb > 0.0)
          t1 = std::min(t1, fa / (fa - fb));
      }
      if (!(t1 > t0) || (t1 - t0) * (b - a).norm() <= tol) continue;
      const OrientedSegment p{t0 == 0.0 ? a : Vec<2>(a + t0 * (b - a)), t1 == 1.0 ? b : Vec<2>(a + t1 * (b - a))};
      pieces.push_back(p);
      sources.push_back({s, t0, t1});
      island_area += 0.5 * cross(p.a - xl, p.b - xl);
    }
    // Crossings of ∂Ω with the edges this cell owns.
    crossings.clear();
    crossing_offsets.assign(ne + 1, 0);
    for (std::size_t k = f0; k < f1; ++k) {
      const Index e = poly_edge[k];
      if (e >= 0 && static_cast<std::size_t>(edges[static_cast<std::size_t>(e)].owner) == l) {
        const std::size_t first = crossings.size();
        const Vec<2>& p = poly_v[k];
        const Vec<2> pq = poly_v[k + 1 == f1 ? f0 : k + 1] - p;
        const HalfPlane h = half_plane(static_cast<Index>(l), poly_tag[k]);
        bins.near(p.cwiseMin(p + pq), p.cwiseMax(p + pq), near);
        for (const Index s : near) {
          const Vec<2>& a = boundary[static_cast<std::size_t>(s)].a;
          const Vec<2>& b = boundary[static_cast<std::size_t>(s)].b;
          const double fa = h(a), fb = h(b);
          if (!((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0))) continue;
          const Vec<2> x = a + (fa / (fa - fb)) * (b - a);
          const double u = (x - p).dot(pq) / pq.squaredNorm();
          if (u < -1e-12 || u > 1.0 + 1e-12) continue;  // round-off at the ends
          crossings.push_back({std::clamp(u, 0.0, 1.0), x, cross(b - a, pq) > 0.0});
        }
        std::sort(crossings.begin() + static_cast<std::ptrdiff_t>(first), crossings.end(),
                  [](const Crossing& x, const Crossing& y) { return x.u < y.u; });
      }
      crossing_offsets[k - f0 + 1] = crossings.size();
    }
    // Ω-status along ∂V_L.
    status.assign(ne, Status{false, false, false});
    for (std::size_t i = 0; i < ne; ++i) {
      const std::size_t k = f0 + i;
      const Index e = poly_edge[k];
      if (poly_tag[k] < 0) {
        status[i] = {true, false, false};
      } else if (e >= 0 && static_cast<std::size_t>(edges[static_cast<std::size_t>(e)].owner) != l) {
        const SharedEdge& se = edges[static_cast<std::size_t>(e)];
        status[i] = {true, se.end_inside, se.start_inside};
      } else if (crossing_offsets[i + 1] > crossing_offsets[i]) {
        status[i] = {true, !crossings[crossing_offsets[i]].after_inside,
                     crossings[crossing_offsets[i + 1] - 1].after_inside};
      }
    }
    std::size_t known = 0;
    while (known < ne && !status[known].known) ++known;
    if (known == ne) {
      const bool inside = !(island_area > 0.0);
      for (auto& st : status) st = {true, inside, inside};
    } else {
      bool previous = status[known].end;
      for (std::size_t step = 1; step < ne; ++step) {
        Status& st = status[(known + step) % ne];
        if (!st.known) st = {true, previous, previous};
        previous = st.end;
      }
    }
    // The owned edges' parts inside Ω, then the cell's segment list.
    for (std::size_t i = 0; i < ne; ++i) {
      const std::size_t k = f0 + i;
      const Index e = poly_edge[k];
      if (e < 0) continue;
      SharedEdge& se = edges[static_cast<std::size_t>(e)];
      if (static_cast<std::size_t>(se.owner) == l) {
        se.first_piece = static_cast<Index>(segments_.size());
        se.start_inside = status[i].start;
        se.end_inside = status[i].end;
        Vec<2> from = poly_v[k];
        bool inside = status[i].start;
        for (std::size_t c = crossing_offsets[i]; c <= crossing_offsets[i + 1]; ++c) {
          const Vec<2> to = c < crossing_offsets[i + 1] ? crossings[c].x : poly_v[k + 1 == f1 ? f0 : k + 1];
          if (inside && (to - from).norm() > tol) segments_.push_back({from, to});
          if (c < crossing_offsets[i + 1]) inside = crossings[c].after_inside;
          from = to;
        }
        se.n_pieces = static_cast<Index>(segments_.size()) - se.first_piece;
      }
      for (Index p = se.first_piece; p < se.first_piece + se.n_pieces; ++p)
        cell_segments_.push_back({p, static_cast<std::size_t>(se.owner) != l});
    }
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      boundary_pieces_.push_back(static_cast<Index>(segments_.size()));
      piece_sources_.push_back(sources[k]);
      cell_segments_.push_back({static_cast<Index>(segments_.size()), false});
      segments_.push_back(pieces[k]);
    }
    cell_offsets_[l + 1] = static_cast<Index>(cell_segments_.size());
    double area = 0.0;
    for (auto k = static_cast<std::size_t>(cell_offsets_[l]); k < cell_segments_.size(); ++k) {
      const OrientedSegment& s = segments_[static_cast<std::size_t>(cell_segments_[k].segment)];
      area += (cell_segments_[k].reversed ? -0.5 : 0.5) * cross(s.a - xl, s.b - xl);
    }
    if (!(area > 0.0))
      throw NumericalError("nodal integration: node " + std::to_string(l) +
                           " has no Voronoi cell inside the domain (a node outside the domain?)");
    areas_[l] = area;
    total += area;
  }
  if (std::abs(total - domain_area_) > 1e-10 * domain_area_)
    throw NumericalError("nodal integration: the Voronoi cells clipped to the domain cover " + std::to_string(total) +
                         " of the domain's " + std::to_string(domain_area_) +
                         " (nodes outside the domain, or a boundary that is not closed)");
}

namespace {

/// Gauss points on a list of straight boundary segments (outward normal: right of a → b).
class SegmentGauss final : public QuadratureScheme<2> {
 public:
  SegmentGauss(std::vector<OrientedSegment> segments, ReferenceRule rule)
      : segments_(std::move(segments)), rule_(std::move(rule)) {}
  [[nodiscard]] Index n_cells() const override { return static_cast<Index>(segments_.size()); }
  void cell_points(Index c, std::vector<QuadraturePoint<2>>& out) const override {
    const OrientedSegment& s = segments_[static_cast<std::size_t>(c)];
    const Vec<2> t = s.b - s.a;
    const double length = t.norm();
    out.resize(static_cast<std::size_t>(rule_.n_points()));
    for (int q = 0; q < rule_.n_points(); ++q) {
      QuadraturePoint<2>& p = out[static_cast<std::size_t>(q)];
      p = QuadraturePoint<2>{};
      p.x = s.a + 0.5 * (1.0 + rule_.points[static_cast<std::size_t>(q)]) * t;
      p.JxW = 0.5 * rule_.weights[static_cast<std::size_t>(q)] * length;
      p.normal = Vec<2>(t[1], -t[0]) / length;
      p.facet = c;
    }
  }
  [[nodiscard]] std::string name() const override { return "voronoi-boundary-gauss"; }

 private:
  std::vector<OrientedSegment> segments_;
  ReferenceRule rule_;
};

/// Precomputed points, one integration cell per boundary facet (CSR).
class FacetPointRule final : public QuadratureScheme<2> {
 public:
  FacetPointRule(std::vector<Index> offsets, std::vector<QuadraturePoint<2>> points, std::string name)
      : offsets_(std::move(offsets)), points_(std::move(points)), name_(std::move(name)) {}
  [[nodiscard]] Index n_cells() const override { return static_cast<Index>(offsets_.size()) - 1; }
  void cell_points(Index c, std::vector<QuadraturePoint<2>>& out) const override {
    out.assign(points_.begin() + offsets_[static_cast<std::size_t>(c)],
               points_.begin() + offsets_[static_cast<std::size_t>(c) + 1]);
  }
  [[nodiscard]] std::string name() const override { return name_; }

 private:
  std::vector<Index> offsets_;
  std::vector<QuadraturePoint<2>> points_;
  std::string name_;
};

}  // namespace

std::unique_ptr<QuadratureScheme<2>> NodalIntegration::boundary_rule(const Mesh<2>& mesh, const std::string& group,
                                                                     int degree) const {
  if (&mesh != source_mesh_) return QuadratureScheme<2>::boundary_rule(mesh, group, degree);
  const auto& facets = mesh.boundary(group);
  // Input segment of each (cell, face); the ∂Ω pieces of each input segment.
  std::map<std::pair<Index, int>, Index> segment_of;
  for (std::size_t s = 0; s < segment_facets_.size(); ++s)
    segment_of[{segment_facets_[s].cell, segment_facets_[s].face}] = static_cast<Index>(s);
  std::vector<std::vector<std::size_t>> pieces_of(segment_facets_.size());
  for (std::size_t k = 0; k < piece_sources_.size(); ++k)
    pieces_of[static_cast<std::size_t>(piece_sources_[k].segment)].push_back(k);
  std::vector<Index> offsets{0};
  std::vector<QuadraturePoint<2>> points;
  for (std::size_t f = 0; f < facets.size(); ++f) {
    const auto it = segment_of.find({facets[f].cell, facets[f].face});
    if (it == segment_of.end())
      throw InputError("boundary group '" + group + "': facet " + std::to_string(f) + " (cell " +
                       std::to_string(facets[f].cell) + ") is not on the boundary of the mesh");
    for (const std::size_t k : pieces_of[static_cast<std::size_t>(it->second)]) {
      const PieceSource& src = piece_sources_[k];
      const OrientedSegment& piece = segments_[static_cast<std::size_t>(boundary_pieces_[k])];
      const Vec<2> t = piece.b - piece.a;
      const double length = t.norm();
      for (int q = 0; q < edge_rule_.n_points(); ++q) {
        const double u = 0.5 * (1.0 + edge_rule_.points[static_cast<std::size_t>(q)]);
        QuadraturePoint<2> p;
        p.x = piece.a + u * t;
        p.JxW = 0.5 * edge_rule_.weights[static_cast<std::size_t>(q)] * length;
        p.normal = Vec<2>(t[1], -t[0]) / length;
        p.face_s[0] = 2.0 * (src.t0 + u * (src.t1 - src.t0)) - 1.0;
        double xi[3] = {0, 0, 0};
        face_to_cell(mesh.cell_type, facets[f].face, p.face_s.data(), xi);
        p.hint.cell = facets[f].cell;
        p.hint.xi = Vec<2>(xi[0], xi[1]);
        p.facet = static_cast<Index>(f);
        points.push_back(p);
      }
    }
    offsets.push_back(static_cast<Index>(points.size()));
  }
  return std::make_unique<FacetPointRule>(std::move(offsets), std::move(points), "voronoi-edge-points(" + group + ")");
}

std::unique_ptr<QuadratureScheme<2>> NodalIntegration::boundary_scheme() const {
  std::vector<OrientedSegment> segments;
  segments.reserve(boundary_pieces_.size());
  for (const Index p : boundary_pieces_) segments.push_back(segments_[static_cast<std::size_t>(p)]);
  return std::make_unique<SegmentGauss>(std::move(segments), edge_rule_);
}

void NodalIntegration::cell_segments(Index c, std::vector<OrientedSegment>& out) const {
  out.clear();
  for (Index k = cell_offsets_[static_cast<std::size_t>(c)]; k < cell_offsets_[static_cast<std::size_t>(c) + 1]; ++k) {
    const CellSegment& cs = cell_segments_[static_cast<std::size_t>(k)];
    const OrientedSegment& s = segments_[static_cast<std::size_t>(cs.segment)];
    out.push_back(cs.reversed ? OrientedSegment{s.b, s.a} : s);
  }
}

// Calls f(x, w·n) for the Gauss points of cell c's boundary: x on the stored segment (the same
// point for both cells sharing it), w the reference weight / 2, n the outward normal times the
// segment's length.
template <class F>
void NodalIntegration::for_each_edge_point(Index c, F&& f) const {
  for (Index k = cell_offsets_[static_cast<std::size_t>(c)]; k < cell_offsets_[static_cast<std::size_t>(c) + 1]; ++k) {
    const CellSegment& cs = cell_segments_[static_cast<std::size_t>(k)];
    const OrientedSegment& s = segments_[static_cast<std::size_t>(cs.segment)];
    const Vec<2> t = s.b - s.a;
    const Vec<2> n = cs.reversed ? Vec<2>(-t[1], t[0]) : Vec<2>(t[1], -t[0]);
    for (int q = 0; q < edge_rule_.n_points(); ++q)
      f(Vec<2>(s.a + 0.5 * (1.0 + edge_rule_.points[static_cast<std::size_t>(q)]) * t),
        Vec<2>(0.5 * edge_rule_.weights[static_cast<std::size_t>(q)] * n));
  }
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
  for_each_edge_point(c, [&](const Vec<2>& x, const Vec<2>&) {
    approximation.support(x, {}, at);
    ids.insert(ids.end(), at.begin(), at.end());
  });
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
}

void NodalIntegration::reinit(Index c, const Approximation<2>& approximation, PointValues<2>& pv) const {
  cell_points(c, pv.points());
  if (!smoothed_) {
    pv.evaluate(approximation);
    return;
  }
  // Shape data at the node (values) and at the edge Gauss points (smoothed gradients), all
  // evaluated as one group (one neighbour search; the union of the supports).
  struct Scratch {
    std::vector<Vec<2>> x;   // [0]: the node, then the edge points
    std::vector<Vec<2>> wn;  // edge points: w n / A_L
    std::vector<PointHint<2>> hints;
    ShapeTable<2> table;
    std::vector<double> values;
    std::vector<Vec<2>> grads;
  };
  thread_local Scratch tls;
  Scratch& sc = tls;
  const double inv_area = 1.0 / areas_[static_cast<std::size_t>(c)];
  sc.x.assign(1, nodes_[static_cast<std::size_t>(c)]);
  sc.wn.clear();
  for_each_edge_point(c, [&](const Vec<2>& x, const Vec<2>& wn) {
    sc.x.push_back(x);
    sc.wn.push_back(inv_area * wn);
  });
  sc.hints.resize(sc.x.size());
  approximation.evaluate_group(sc.x, sc.hints, sc.table);
  const std::size_t ns = sc.table.ids.size();
  sc.values.assign(sc.table.values.begin(), sc.table.values.begin() + static_cast<std::ptrdiff_t>(ns));
  sc.grads.assign(ns, Vec<2>::Zero());
  for (std::size_t q = 1; q < sc.x.size(); ++q)
    for (std::size_t i = 0; i < ns; ++i) sc.grads[i] += sc.table.values[q * ns + i] * sc.wn[q - 1];
  pv.assign_single_point(sc.table.ids, sc.values, sc.grads);
}

}  // namespace xefg
