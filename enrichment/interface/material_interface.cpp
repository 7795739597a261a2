#include "enrichment/interface/material_interface.hpp"

#include <cmath>
#include <map>

#include "enrichment/interface/ridge_enrichment.hpp"
#include "framework/core/error.hpp"

namespace xefg {

LevelSetInterface level_set_interface(const Mesh<2>& mesh, const std::function<double(const Vec<2>&)>& phi) {
  if (mesh.cell_type != CellType::T3)
    throw InputError("a level-set material interface needs a T3 mesh (the zero set of the linear interpolant)");
  double h = 0.0;
  for (Index c = 0; c < std::min<Index>(mesh.n_cells(), 1); ++c) {
    const auto n = mesh.cell_nodes(c);
    h = (mesh.nodes[static_cast<std::size_t>(n[1])] - mesh.nodes[static_cast<std::size_t>(n[0])]).norm();
  }
  std::vector<double> nodal(mesh.nodes.size());
  for (std::size_t i = 0; i < nodal.size(); ++i) {
    nodal[i] = phi(mesh.nodes[i]);
    if (std::abs(nodal[i]) < 1e-9 * h) nodal[i] = 1e-9 * h;  // off the interface
  }
  // Each cut triangle: a segment between the crossings of its two sign-changing edges; crossings
  // are keyed by their edge, so neighbours share them and the segments chain into the loop.
  using Edge = std::pair<Index, Index>;
  std::map<Edge, Vec<2>> crossing;
  std::map<Edge, std::vector<Edge>> next;
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const auto n = mesh.cell_nodes(c);
    std::vector<Edge> cut;
    for (int k = 0; k < 3; ++k) {
      const Index a = n[static_cast<std::size_t>(k)], b = n[static_cast<std::size_t>((k + 1) % 3)];
      const double fa = nodal[static_cast<std::size_t>(a)], fb = nodal[static_cast<std::size_t>(b)];
      if ((fa < 0.0) == (fb < 0.0)) continue;
      const Edge e{std::min(a, b), std::max(a, b)};
      const Vec<2>& xa = mesh.nodes[static_cast<std::size_t>(a)];
      crossing[e] = xa + fa / (fa - fb) * (mesh.nodes[static_cast<std::size_t>(b)] - xa);
      cut.push_back(e);
    }
    if (cut.size() == 2) next[cut[0]].push_back(cut[1]), next[cut[1]].push_back(cut[0]);
  }
  if (crossing.empty()) throw InputError("the material interface does not cross the mesh");
  for (const auto& [e, nb] : next)
    if (nb.size() != 2)
      throw InputError("the material interface leaves the mesh or touches itself; it must be one closed loop inside");
  std::vector<Vec<2>> loop;
  Edge prev = crossing.begin()->first, at = next[prev][0];
  loop.push_back(crossing[prev]);
  while (at != crossing.begin()->first) {
    loop.push_back(crossing[at]);
    const auto& nb = next[at];
    const Edge following = nb[0] == prev ? nb[1] : nb[0];
    prev = at;
    at = following;
    if (loop.size() > crossing.size()) throw Error("level_set_interface: the loop does not close");
  }
  if (loop.size() != crossing.size())
    throw InputError("the material interface has " + std::to_string(crossing.size() - loop.size()) +
                     " crossings off its first loop; one closed loop is supported");
  // Orient the loop clockwise, so that φ > 0 (left of the direction) is outside, as for the level set.
  double area = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec<2>&p = loop[i], &q = loop[(i + 1) % loop.size()];
    area += p[0] * q[1] - p[1] * q[0];
  }
  if (area > 0.0) std::reverse(loop.begin(), loop.end());
  return {std::move(nodal), Crack::closed(std::move(loop))};
}

void RidgeFunction::evaluate(const Vec<2>& x, const PointHint<2>& hint, double* values, Vec<2>* grads) const {
  thread_local ShapeSet<2> shapes;
  base_.evaluate(x, hint, shapes);
  double abs_sum = 0.0, sum = 0.0;
  Vec<2> g_abs = Vec<2>::Zero(), g = Vec<2>::Zero();
  for (int i = 0; i < shapes.size(); ++i) {
    const Index I = shapes.ids[static_cast<std::size_t>(i)];
    if (I >= static_cast<Index>(phi_.size())) continue;
    const double p = phi_[static_cast<std::size_t>(I)];
    abs_sum += shapes.values[static_cast<std::size_t>(i)] * std::abs(p);
    sum += shapes.values[static_cast<std::size_t>(i)] * p;
    g_abs += shapes.grads[static_cast<std::size_t>(i)] * std::abs(p);
    g += shapes.grads[static_cast<std::size_t>(i)] * p;
  }
  values[0] = abs_sum - std::abs(sum);
  grads[0] = g_abs - (sum >= 0.0 ? 1.0 : -1.0) * g;
}

std::unique_ptr<Enriched<2>> enrich_interface(std::unique_ptr<Approximation<2>> base, const QuadratureScheme<2>& scheme,
                                              const CrackCells& cells, const LevelSetInterface& interface,
                                              std::vector<std::shared_ptr<const EnrichmentKind>> kinds) {
  if (kinds.empty()) kinds.push_back(std::make_shared<RidgeEnrichment>());
  EnrichmentSite site(*base, scheme, cells);
  site.nodal_phi = &interface.nodal_phi;
  CrackEnrichmentReport report;
  std::vector<EnrichmentFamily<2>> families = enrichment_families(site, std::move(kinds), report);
  return std::make_unique<Enriched<2>>(std::move(base), std::move(families));
}

}  // namespace xefg
