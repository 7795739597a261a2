#include "adaptivity/estimate/error_estimate.hpp"

#include <cmath>

namespace xefg {

double ErrorEstimate::relative() const {
  const double norm2 = energy2 + total2;
  return norm2 > 0.0 ? std::sqrt(total2 / norm2) : 0.0;
}

void finish_estimate(const Mesh<2>& mesh, ErrorEstimate& estimate) {
  estimate.total2 = 0.0;
  estimate.node_eta2.assign(mesh.nodes.size(), 0.0);
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const double e = estimate.cell_eta2[static_cast<std::size_t>(c)];
    estimate.total2 += e;
    const auto n = mesh.cell_nodes(c);
    for (int k = 0; k < 3; ++k) estimate.node_eta2[static_cast<std::size_t>(n[static_cast<std::size_t>(k)])] += e / 3.0;
  }
}

}  // namespace xefg
