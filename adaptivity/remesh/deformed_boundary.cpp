#include "adaptivity/remesh/deformed_boundary.hpp"

#include <cmath>
#include <map>

#include "framework/core/error.hpp"
#include "framework/mesh/reference_element.hpp"

namespace xefg {

double signed_area(const std::vector<Vec<2>>& loop) {
  double a = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec<2>& p = loop[i];
    const Vec<2>& q = loop[(i + 1) % loop.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

PolygonDomain deformed_domain(const Mesh<2>& mesh, const std::vector<Vec<2>>& positions, double min_spacing) {
  // Each boundary facet as a directed edge between its two vertex nodes (the body on the left).
  std::map<Index, std::pair<Index, std::string>> next;
  for (const auto& [name, facets] : mesh.boundaries)
    for (const BoundaryFacet& f : facets) {
      const auto local = face_nodes(mesh.cell_type, f.face);
      const auto cell = mesh.cell_nodes(f.cell);
      const Index a = cell[static_cast<std::size_t>(local[0])], b = cell[static_cast<std::size_t>(local[1])];
      if (!next.emplace(a, std::make_pair(b, name)).second)
        throw Error("deformed_domain: node " + std::to_string(a) + " starts two boundary facets (groups overlap)");
    }
  std::vector<PolygonLoop> loops;
  while (!next.empty()) {
    PolygonLoop loop;
    const Index start = next.begin()->first;
    Index n = start;
    std::vector<Vec<2>> vertices;
    std::vector<std::string> names;
    do {
      const auto it = next.find(n);
      if (it == next.end()) throw Error("deformed_domain: the boundary facets do not close into loops");
      vertices.push_back(positions[static_cast<std::size_t>(n)]);
      names.push_back(it->second.second);
      n = it->second.first;
      next.erase(it);
    } while (n != start);
    // Thin out: keep vertex i when it is far enough from the last kept one, or when the group
    // changes there (edge i − 1 and edge i differ), always the first.
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      const bool corner = i == 0 || names[i] != names[i - 1];
      const bool far = loop.vertices.empty() || (vertices[i] - loop.vertices.back()).norm() >= min_spacing;
      const bool far_from_first = i == 0 || (vertices[i] - loop.vertices.front()).norm() >= min_spacing;
      if (corner || (far && far_from_first)) {
        if (!corner && !loop.vertices.empty() && (vertices[i] - loop.vertices.back()).norm() < 1e-12) continue;
        loop.vertices.push_back(vertices[i]);
        loop.edge_names.push_back(names[i]);
      }
    }
    if (loop.vertices.size() < 3) throw Error("deformed_domain: a boundary loop collapsed below three vertices");
    loops.push_back(std::move(loop));
  }
  std::size_t outer = 0;
  for (std::size_t k = 1; k < loops.size(); ++k)
    if (std::abs(signed_area(loops[k].vertices)) > std::abs(signed_area(loops[outer].vertices))) outer = k;
  PolygonDomain domain;
  domain.outer = loops[outer];
  domain.outer.name = "outer";
  for (std::size_t k = 0; k < loops.size(); ++k)
    if (k != outer) domain.holes.push_back(loops[k]);
  return domain;
}

}  // namespace xefg
