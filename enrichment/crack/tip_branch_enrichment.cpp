#include "enrichment/crack/tip_branch_enrichment.hpp"

#include "enrichment/crack/crack_enrichment.hpp"
#include "enrichment/crack/crack_functions.hpp"
#include "framework/core/error.hpp"

namespace xefg {

TipBranchEnrichment::TipBranchEnrichment(std::string tip, double radius)
    : geometric_(tip == "geometric"), radius_(radius) {
  if (tip != "topological" && tip != "geometric")
    throw InputError("tip enrichment '" + tip + "' is not one of: topological, geometric");
  if (geometric_ && !(radius > 0.0)) throw InputError("geometric tip enrichment needs a radius > 0");
}

void TipBranchEnrichment::enrich(EnrichmentSite& site, std::vector<EnrichmentFamily<2>>& families,
                                 CrackEnrichmentReport& report) const {
  const Crack& crack = site.cells.crack();
  for (std::size_t t = 0; t < crack.tips().size(); ++t) {
    EnrichmentFamily<2> f;
    f.functions = std::make_shared<TipBranchFunctions>(crack, static_cast<int>(t));
    for (Index I = 0; I < site.n_nodal; ++I) {
      bool take = site.near_tip(t, I);
      if (geometric_) take = take || (site.base.basis_node(I) - crack.tips()[t].origin).norm() <= radius_;
      if (take) f.nodes.push_back(I), site.tip_enriched[static_cast<std::size_t>(I)] = 1;
    }
    report.tip_nodes += static_cast<Index>(f.nodes.size());
    families.push_back(std::move(f));
  }
}

}  // namespace xefg
