// The crack-tip enrichment kind "tip-branch": the four branch functions of Fleming et al. 1997
// (TipBranchFunctions) at each tip, one family per tip, on (Béchet et al. 2005, IJNME 64:1033)
//   topological: the nodal functions of the tip cells' supports (the nodes of the tip cells
//                for FE); geometric: also every node within `radius` of the tip.
// Either way also the nodes whose support holds both a split cell and a cell the tip's
// extension crosses. Invariant: geometric needs radius > 0 (InputError).
#pragma once

#include <string>

#include "enrichment/enrichment_kind.hpp"

namespace xefg {

class TipBranchEnrichment final : public EnrichmentKind {
 public:
  /// tip: "topological" or "geometric" (radius r_e > 0 then) [m].
  TipBranchEnrichment(std::string tip, double radius);
  [[nodiscard]] bool near_tip() const override { return true; }
  void enrich(EnrichmentSite& site, std::vector<EnrichmentFamily<2>>& families,
              CrackEnrichmentReport& report) const override;

 private:
  bool geometric_ = false;
  double radius_ = 0.0;
};

}  // namespace xefg
