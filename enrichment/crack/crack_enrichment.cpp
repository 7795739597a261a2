#include "enrichment/crack/crack_enrichment.hpp"

#include "enrichment/crack/heaviside_enrichment.hpp"
#include "enrichment/crack/tip_branch_enrichment.hpp"
#include "framework/core/error.hpp"

namespace xefg {

std::unique_ptr<Enriched<2>> enrich_crack(std::unique_ptr<Approximation<2>> base, const QuadratureScheme<2>& scheme,
                                          const CrackCells& cells, const CrackEnrichmentOptions& options,
                                          CrackEnrichmentReport& report) {
  std::vector<std::shared_ptr<const EnrichmentKind>> kinds = options.kinds;
  if (kinds.empty())
    kinds = {std::make_shared<TipBranchEnrichment>(options.tip, options.radius),
             std::make_shared<HeavisideEnrichment>(options.sliver)};
  const Crack& crack = cells.crack();
  const Mesh<2>& mesh = cells.mesh();
  EnrichmentSite site(*base, scheme, cells);
  const auto n_tips = crack.tips().size();
  bool any_tip_cell = false;
  for (Index c = 0; c < mesh.n_cells() && !any_tip_cell; ++c) any_tip_cell = cells.kind(c) == CrackCells::Kind::tip;
  if (n_tips > 0 && !any_tip_cell)
    throw InputError("no crack tip lies in the mesh: the crack is outside the domain (check its points)");
  for (std::size_t t = 0; t < n_tips; ++t) {
    bool found = false;
    for (Index c = 0; c < mesh.n_cells() && !found; ++c) found = cells.tip_of(c) == static_cast<int>(t);
    if (!found) {
      const Vec<2>& x = crack.tips()[t].origin;
      throw InputError("crack tip (" + std::to_string(x[0]) + ", " + std::to_string(x[1]) +
                       ") lies outside the mesh; an end outside the body must not be a tip");
    }
  }
  report = {};
  std::vector<EnrichmentFamily<2>> families = enrichment_families(site, std::move(kinds), report);
  std::vector<Index> ids;
  report.tip_support_cells.assign(static_cast<std::size_t>(mesh.n_cells()), 0);
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    if (cells.kind(c) != CrackCells::Kind::uncut) continue;
    scheme.cell_support(c, *base, ids);
    for (const Index I : ids)
      if (I < site.n_nodal && site.tip_enriched[static_cast<std::size_t>(I)]) {
        report.tip_support_cells[static_cast<std::size_t>(c)] = 1;
        ++report.n_tip_support_cells;
        break;
      }
  }
  auto enriched = std::make_unique<Enriched<2>>(std::move(base), std::move(families));
  report.enriched_functions = enriched->n_basis() - enriched->n_base();
  return enriched;
}

}  // namespace xefg
