#include "adaptivity/refine/error_relocation.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "adaptivity/refine/triangle_edges.hpp"
#include "framework/core/error.hpp"

namespace xefg {

double triangle_quality(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c) {
  const Vec<2> ab = b - a, ac = c - a, bc = c - b;
  const double area2 = ab[0] * ac[1] - ab[1] * ac[0];  // twice the signed area
  const double edges2 = ab.squaredNorm() + ac.squaredNorm() + bc.squaredNorm();
  return edges2 > 0.0 ? 2.0 * std::sqrt(3.0) * area2 / edges2 : 0.0;
}

namespace {

enum class NodeKind : char { Free, Slide, Fixed };

struct EdgeUse {
  int cells = 0;
  Index first_cell = -1;
  bool interface = false;
  const std::string* group = nullptr;  ///< the named boundary group of a boundary edge
};

}  // namespace

Mesh<2> relocate_nodes(const Mesh<2>& mesh, std::span<const double> cell_eta2, const RelocationOptions& options,
                       RelocationReport* report) {
  const bool quadratic = mesh.cell_type == CellType::T6;
  if (mesh.cell_type != CellType::T3 && !quadratic)
    throw InputError("node relocation moves triangle meshes (T3, T6), not " +
                     std::string(cell_info(mesh.cell_type).name));
  const Index n_cells = mesh.n_cells();
  if (cell_eta2.size() != static_cast<std::size_t>(n_cells))
    throw Error("relocate_nodes: one indicator per cell expected");
  const auto tri = corner_triangles(mesh);
  const auto at = [](auto& v, Index i) -> auto& {
    return v[static_cast<std::size_t>(i)];
  };

  // The edges: boundary (one cell), interior, or a region interface (two cells, two regions).
  std::vector<Index> region(static_cast<std::size_t>(n_cells), 0);
  Index region_id = 0;
  for (const auto& [name, cells] : mesh.regions) {
    for (const Index c : cells) at(region, c) = region_id;
    ++region_id;
  }
  std::unordered_map<Edge, EdgeUse, EdgeHash> edges;
  edges.reserve(static_cast<std::size_t>(3 * n_cells));
  for (Index c = 0; c < n_cells; ++c)
    for (int k = 0; k < 3; ++k) {
      EdgeUse& e =
          edges[edge_of(at(tri, c)[static_cast<std::size_t>(k)], at(tri, c)[static_cast<std::size_t>((k + 1) % 3)])];
      if (e.cells++ == 0)
        e.first_cell = c;
      else if (at(region, e.first_cell) != at(region, c))
        e.interface = true;
    }
  for (const auto& [name, facets] : mesh.boundaries)
    for (const BoundaryFacet& f : facets) {
      const auto& t = at(tri, f.cell);
      const auto it =
          edges.find(edge_of(t[static_cast<std::size_t>(f.face)], t[static_cast<std::size_t>((f.face + 1) % 3)]));
      if (it != edges.end()) it->second.group = &name;
    }

  // Node kinds: a node on two collinear boundary edges of one group slides along them; any other
  // boundary node, an interface node or a single-node set (a corner, a point support) is fixed.
  std::vector<NodeKind> kind(mesh.nodes.size(), NodeKind::Free);
  std::vector<Vec<2>> tangent(mesh.nodes.size(), Vec<2>::Zero());
  std::vector<int> boundary_edges(mesh.nodes.size(), 0);
  std::vector<const std::string*> group_of(mesh.nodes.size(), nullptr);
  for (const auto& [e, use] : edges) {
    if (use.interface) {
      at(kind, e.first) = at(kind, e.second) = NodeKind::Fixed;
      continue;
    }
    if (use.cells != 1) continue;
    const Vec<2> d = (at(mesh.nodes, e.second) - at(mesh.nodes, e.first)).normalized();
    for (const Index v : {e.first, e.second}) {
      if (at(boundary_edges, v)++ == 0) {
        at(tangent, v) = d, at(group_of, v) = use.group;
        if (at(kind, v) == NodeKind::Free) at(kind, v) = NodeKind::Slide;
        continue;
      }
      const double cross = at(tangent, v)[0] * d[1] - at(tangent, v)[1] * d[0];
      if (std::abs(cross) > 1e-9 || at(group_of, v) != use.group || at(boundary_edges, v) > 2)
        at(kind, v) = NodeKind::Fixed;
    }
  }
  for (const auto& [name, set] : mesh.node_sets)
    if (set.size() == 1) at(kind, set.front()) = NodeKind::Fixed;
  std::vector<char> corner(mesh.nodes.size(), 0);
  for (const auto& t : tri)
    for (const Index v : t) at(corner, v) = 1;

  // Each corner node's cells (CSR), the cells' densities and the initial qualities.
  std::vector<Index> patch_start(mesh.nodes.size() + 1, 0), patch;
  for (const auto& t : tri)
    for (const Index v : t) ++patch_start[static_cast<std::size_t>(v) + 1];
  for (std::size_t v = 0; v < mesh.nodes.size(); ++v) patch_start[v + 1] += patch_start[v];
  patch.resize(static_cast<std::size_t>(patch_start.back()));
  {
    std::vector<Index> fill(patch_start.begin(), patch_start.end() - 1);
    for (Index c = 0; c < n_cells; ++c)
      for (const Index v : at(tri, c)) patch[static_cast<std::size_t>(at(fill, v)++)] = c;
  }
  std::vector<Vec<2>> x = mesh.nodes;
  const auto quality = [&](Index c, const std::vector<Vec<2>>& p) {
    const auto& t = at(tri, c);
    return triangle_quality(at(p, t[0]), at(p, t[1]), at(p, t[2]));
  };
  const auto area = [&](Index c, const std::vector<Vec<2>>& p) {
    const auto& t = at(tri, c);
    const Vec<2> ab = at(p, t[1]) - at(p, t[0]), ac = at(p, t[2]) - at(p, t[0]);
    return 0.5 * (ab[0] * ac[1] - ab[1] * ac[0]);
  };
  const double exponent = 3.0 / (2.0 * (options.order + 1.0));
  std::vector<double> density(static_cast<std::size_t>(n_cells));
  std::vector<double> floor_quality(static_cast<std::size_t>(n_cells));
  double total_area = 0.0, max_density = 0.0;
  for (Index c = 0; c < n_cells; ++c) {
    const double a = area(c, x);
    total_area += a;
    at(density, c) =
        std::pow(std::max(cell_eta2[static_cast<std::size_t>(c)], 0.0) / std::pow(a, options.order + 1.0), exponent);
    max_density = std::max(max_density, at(density, c));
    at(floor_quality, c) = std::min(options.min_quality, quality(c, x));
  }
  for (double& d : density) d = std::max(d, max_density / options.max_density_ratio);
  if (!(max_density > 0.0)) return mesh;  // no error anywhere: nothing to equidistribute

  std::vector<Vec<2>> step(mesh.nodes.size(), Vec<2>::Zero()), trial;
  std::vector<double> scale(mesh.nodes.size());
  std::vector<Index> bad;
  for (int sweep = 0; sweep < options.sweeps; ++sweep) {
    for (std::size_t v = 0; v < mesh.nodes.size(); ++v) {
      step[v].setZero();
      if (!corner[v] || kind[v] == NodeKind::Fixed) continue;
      Vec<2> centroid = Vec<2>::Zero();
      double mass = 0.0;
      for (Index e = patch_start[v]; e < patch_start[v + 1]; ++e) {
        const Index c = patch[static_cast<std::size_t>(e)];
        const auto& t = at(tri, c);
        const double m = at(density, c) * area(c, x);
        centroid += m * (at(x, t[0]) + at(x, t[1]) + at(x, t[2])) / 3.0;
        mass += m;
      }
      if (!(mass > 0.0)) continue;
      step[v] = options.relaxation * (centroid / mass - x[v]);
      if (kind[v] == NodeKind::Slide) step[v] = step[v].dot(tangent[v]) * tangent[v];
    }
    // Halve the step of the nodes of any cell that would fall below its quality floor; after
    // five halvings such nodes stay put.
    std::fill(scale.begin(), scale.end(), 1.0);
    for (int attempt = 0;; ++attempt) {
      trial = x;
      for (std::size_t v = 0; v < x.size(); ++v) trial[v] += scale[v] * step[v];
      bad.clear();
      for (Index c = 0; c < n_cells; ++c)
        if (quality(c, trial) < at(floor_quality, c)) bad.push_back(c);
      if (bad.empty()) break;
      for (const Index c : bad)
        for (const Index v : at(tri, c)) at(scale, v) = attempt < 5 ? 0.5 * at(scale, v) : 0.0;
    }
    x.swap(trial);
  }

  Mesh<2> out = mesh;
  out.nodes = x;
  if (quadratic)  // midside nodes 3, 4, 5 on the corner edges 01, 12, 20 (VTK order)
    for (Index c = 0; c < n_cells; ++c) {
      const auto n = mesh.cell_nodes(c);
      for (int e = 0; e < 3; ++e)
        at(out.nodes, n[static_cast<std::size_t>(3 + e)]) =
            0.5 * (at(x, n[static_cast<std::size_t>(e)]) + at(x, n[static_cast<std::size_t>((e + 1) % 3)]));
    }
  if (report) {
    const double h = std::sqrt(total_area / static_cast<double>(n_cells));
    *report = {};
    for (std::size_t v = 0; v < x.size(); ++v) {
      report->max_move = std::max(report->max_move, (x[v] - mesh.nodes[v]).norm() / h);
      report->fixed_nodes += corner[v] && kind[v] == NodeKind::Fixed;
      report->sliding_nodes += corner[v] && kind[v] == NodeKind::Slide;
    }
    for (Index c = 0; c < n_cells; ++c) report->min_quality = std::min(report->min_quality, quality(c, out.nodes));
  }
  return out;
}

}  // namespace xefg
