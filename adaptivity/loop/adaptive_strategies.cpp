#include "adaptivity/loop/adaptive_strategies.hpp"

namespace xefg {

std::vector<char> BisectionStrategy::mark(const ErrorEstimate& estimate, const Marker& marker) const {
  if (every_cell_) return std::vector<char>(estimate.cell_eta2.size(), 1);
  return marker.mark(estimate.cell_eta2);
}

Mesh<2> BisectionStrategy::adapt(const Mesh<2>& mesh, const ErrorEstimate&, const std::vector<char>& marked) const {
  return refine_longest_edge(mesh, marked, project_boundary_);
}

std::vector<char> RelocationStrategy::mark(const ErrorEstimate& estimate, const Marker&) const {
  return std::vector<char>(estimate.cell_eta2.size(), 0);
}

Mesh<2> RelocationStrategy::adapt(const Mesh<2>& mesh, const ErrorEstimate& estimate, const std::vector<char>&) const {
  return relocate_nodes(mesh, estimate.cell_eta2, options_);
}

}  // namespace xefg
