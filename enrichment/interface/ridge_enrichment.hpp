// The material-interface enrichment kind "ridge" (Moës, Cloirec, Cartraud & Remacle 2003): the
// ridge ψ = Σ N_I |φ_I| − |Σ N_I φ_I| (RidgeFunction) on the nodal functions whose support holds
// a cell the interface cuts. It needs the site's nodal level set (a material interface; a crack
// has none: InputError).
#pragma once

#include "enrichment/enrichment_kind.hpp"

namespace xefg {

class RidgeEnrichment final : public EnrichmentKind {
 public:
  void enrich(EnrichmentSite& site, std::vector<EnrichmentFamily<2>>& families,
              CrackEnrichmentReport& report) const override;
};

}  // namespace xefg
