#include "enrichment/interface/ridge_enrichment.hpp"

#include "enrichment/interface/material_interface.hpp"
#include "framework/core/error.hpp"

namespace xefg {

void RidgeEnrichment::enrich(EnrichmentSite& site, std::vector<EnrichmentFamily<2>>& families,
                             CrackEnrichmentReport&) const {
  if (site.nodal_phi == nullptr)
    throw InputError("the ridge enrichment needs a material interface's level set (a crack has none)");
  if (static_cast<Index>(site.nodal_phi->size()) != site.n_nodal)
    throw InputError("the interface's nodal level set does not match the approximation's nodes");
  EnrichmentFamily<2> ridge;
  ridge.functions = std::make_shared<RidgeFunction>(site.base, *site.nodal_phi);
  for (Index I = 0; I < site.n_nodal; ++I)
    if (site.support[static_cast<std::size_t>(I)] & EnrichmentSite::cut_cell) ridge.nodes.push_back(I);
  families.push_back(std::move(ridge));
}

}  // namespace xefg
