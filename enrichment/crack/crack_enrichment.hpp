// The enriched approximation of a crack (Moës et al. 1999; Béchet et al. 2005, IJNME 64:1033):
// the scene's enrichment kinds (default: tip-branch at the tips and heaviside along the faces,
// enrichment/crack/{tip_branch,heaviside}_enrichment.hpp) applied to the crack's site, near-tip
// kinds first. A crack that lies outside the mesh, or only along its boundary (it splits no cell
// and no node's support), is an InputError.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "enrichment/crack/crack_cells.hpp"
#include "enrichment/enriched.hpp"
#include "enrichment/enrichment_kind.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

struct CrackEnrichmentOptions {
  std::string tip = "topological";  ///< "topological" or "geometric"
  double radius = 0.0;              ///< geometric: enrichment radius r_e [m]
  double sliver = 1e-4;             ///< least area fraction of a support on either side for a Heaviside
  /// The kinds the scene selected; empty: tip-branch (tip, radius) and heaviside (sliver).
  std::vector<std::shared_ptr<const EnrichmentKind>> kinds;
};

std::unique_ptr<Enriched<2>> enrich_crack(std::unique_ptr<Approximation<2>> base, const QuadratureScheme<2>& scheme,
                                          const CrackCells& cells, const CrackEnrichmentOptions& options,
                                          CrackEnrichmentReport& report);

}  // namespace xefg
