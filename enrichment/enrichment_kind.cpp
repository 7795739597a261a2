#include "enrichment/enrichment_kind.hpp"

#include <algorithm>

namespace xefg {

EnrichmentSite::EnrichmentSite(const Approximation<2>& base_, const QuadratureScheme<2>& scheme_,
                               const CrackCells& cells_)
    : base(base_), scheme(scheme_), cells(cells_), n_nodal(base_.n_nodal_basis()) {
  const auto n = static_cast<std::size_t>(n_nodal);
  support.assign(n, 0);
  tip_cell.assign(cells.crack().tips().size(), std::vector<char>(n, 0));
  tip_enriched.assign(n, 0);
  std::vector<Index> ids;
  for (Index c = 0; c < cells.mesh().n_cells(); ++c) {
    const auto kind = cells.kind(c);
    unsigned flags = 0;
    if (kind != CrackCells::Kind::uncut) flags |= cut_cell;
    if (cells.crack_on_edge(c)) flags |= edge_crack;
    if (cells.on_extension(c)) flags |= extension;
    scheme.cell_support(c, base, ids);
    for (const Index I : ids) {
      if (I >= n_nodal) continue;
      support[static_cast<std::size_t>(I)] |= flags;
      if (kind == CrackCells::Kind::tip)
        tip_cell[static_cast<std::size_t>(cells.tip_of(c))][static_cast<std::size_t>(I)] = 1;
    }
  }
}

bool EnrichmentSite::near_tip(std::size_t t, Index I) const {
  const auto Is = static_cast<std::size_t>(I);
  return tip_cell[t][Is] || (split(I) && (support[Is] & extension));
}

bool EnrichmentSite::near_any_tip(Index I) const {
  for (std::size_t t = 0; t < tip_cell.size(); ++t)
    if (near_tip(t, I)) return true;
  return false;
}

std::vector<EnrichmentFamily<2>> enrichment_families(EnrichmentSite& site,
                                                     std::vector<std::shared_ptr<const EnrichmentKind>> kinds,
                                                     CrackEnrichmentReport& report) {
  std::stable_partition(kinds.begin(), kinds.end(), [](const auto& k) { return k->near_tip(); });
  std::vector<EnrichmentFamily<2>> families;
  for (const auto& kind : kinds) kind->enrich(site, families, report);
  return families;
}

}  // namespace xefg
