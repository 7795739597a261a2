// Which nodes a crack enriches, and the enriched approximation (Moës et al. 1999; Béchet et al.
// 2005, IJNME 64:1033):
//   tip functions  topological: the nodal functions of the tip cells' supports (the nodes of
//                  the tip cells for FE); geometric: also every node within `radius` of a tip.
//                  Either way also the nodes whose support holds both a cut cell and a cell the
//                  tip's extension crosses (a Heaviside there would open the crack ahead of
//                  the tip).
//   Heaviside      every node whose support a cut cell touches and no tip cell does (so also
//                  the geometric tip nodes behind the tip cells: the discontinuous base of
//                  GetFEM's mesh_fem_level_set, which lowers the K_I error at nx = 65 from 0.14 %
//                  to 0.09 %) — unless the crack leaves at most `sliver` of the support's area
//                  {φ_I ≠ 0} on one side (such a function is nearly a multiple of the base one and
//                  makes the matrix singular; it is dropped, and the jump there is carried by the
//                  neighbours; an MLS support that a cut cell touches but the crack misses has
//                  fraction 0).
// The support of a nodal function is read from the method's scheme: the cells whose support
// lists it (cell nodes for FE, the MLS supports that reach the cell for EFG).
// A crack that lies outside the mesh, or only along its boundary (it splits no cell and no
// node's support), is an InputError.
#pragma once

#include <memory>
#include <string>

#include "enrichment/crack/crack_cells.hpp"
#include "enrichment/enriched.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

struct CrackEnrichmentOptions {
  std::string tip = "topological";  ///< "topological" or "geometric"
  double radius = 0.0;              ///< geometric: enrichment radius r_e [m]
  double sliver = 1e-4;             ///< least area fraction of a support on either side for a Heaviside
};

struct CrackEnrichmentReport {
  Index heaviside_nodes = 0, tip_nodes = 0, dropped_slivers = 0;
  Index enriched_functions = 0;
  /// Per cell: an uncut cell that a tip-enriched node's support covers (its integrand is not
  /// polynomial there, so the method's own rule may be too weak: crack_quadrature gives it more).
  std::vector<char> tip_support_cells;
  Index n_tip_support_cells = 0;
};

std::unique_ptr<Enriched<2>> enrich_crack(std::unique_ptr<Approximation<2>> base, const QuadratureScheme<2>& scheme,
                                          const CrackCells& cells, const CrackEnrichmentOptions& options,
                                          CrackEnrichmentReport& report);

}  // namespace xefg
