// An enrichment family as a registered component (registries.enrichments; a [[crack]] names them
// in `enrichments`, the inclusion app in `enrichment`): from the site (the base approximation,
// the cells the crack or interface cuts and the per-node classification of their supports) it
// chooses the nodes it enriches and gives their functions F_k (EnrichmentFunctions), adding one
// or more EnrichmentFamily (the tip branch functions one per tip). Built-ins: heaviside,
// tip-branch (enrichment/crack), ridge (enrichment/interface). Invariants: a kind is immutable
// after its factory built it; near-tip kinds run first (their families open the enriched index
// space) and mark their nodes in site.tip_enriched.
#pragma once

#include <memory>
#include <vector>

#include "enrichment/crack/crack_cells.hpp"
#include "enrichment/enriched.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

/// What the kinds enriched (summary.json's crack block).
struct CrackEnrichmentReport {
  Index heaviside_nodes = 0, tip_nodes = 0, dropped_slivers = 0;
  Index enriched_functions = 0;
  /// Per cell: an uncut cell that a tip-enriched node's support covers (its integrand is not
  /// polynomial there, so the method's own rule may be too weak: crack_quadrature gives it more).
  std::vector<char> tip_support_cells;
  Index n_tip_support_cells = 0;
};

/// What an enrichment family enriches: the base and the cut cells, and for each nodal function
/// of the base (index < base.n_nodal_basis()) what the cells of its support are (read from the
/// method's scheme: the cell nodes for FE, the MLS supports that reach the cell for EFG).
struct EnrichmentSite {
  enum SupportFlag : unsigned {
    cut_cell = 1,    ///< a cut or tip cell
    edge_crack = 2,  ///< an uncut cell with the crack along one of its edges (its supports are split)
    extension = 4,   ///< a cell the straight extension of a tip crosses
  };
  EnrichmentSite(const Approximation<2>& base, const QuadratureScheme<2>& scheme, const CrackCells& cells);

  const Approximation<2>& base;
  const QuadratureScheme<2>& scheme;
  const CrackCells& cells;  ///< of the crack, or of the interface's polyline
  /// A material interface: its level set per node (φ < 0 inside); null for a crack.
  const std::vector<double>* nodal_phi = nullptr;
  Index n_nodal = 0;
  std::vector<unsigned> support;            ///< per nodal function: SupportFlag bits
  std::vector<std::vector<char>> tip_cell;  ///< per tip, per nodal function: a tip cell of it in the support
  /// Per nodal function: enriched by a near-tip kind (the cut-cell quadrature gives the uncut
  /// cells of its support more points).
  std::vector<char> tip_enriched;

  /// The crack splits the support (a cut cell, or the crack along a cell edge).
  [[nodiscard]] bool split(Index I) const {
    return (support[static_cast<std::size_t>(I)] & (cut_cell | edge_crack)) != 0;
  }
  /// Tip t's cells are in the support, or it holds a split cell and one the tip's extension
  /// crosses (a Heaviside there would open the crack ahead of the tip).
  [[nodiscard]] bool near_tip(std::size_t t, Index I) const;
  [[nodiscard]] bool near_any_tip(Index I) const;
};

class EnrichmentKind {
 public:
  virtual ~EnrichmentKind() = default;
  /// A near-tip kind: runs before the others and marks its nodes in site.tip_enriched.
  [[nodiscard]] virtual bool near_tip() const { return false; }
  /// Appends this kind's families (none when it has no node to enrich) and its counts.
  virtual void enrich(EnrichmentSite& site, std::vector<EnrichmentFamily<2>>& families,
                      CrackEnrichmentReport& report) const = 0;
};

/// The kinds' families on the site, near-tip kinds first (otherwise in the given order).
std::vector<EnrichmentFamily<2>> enrichment_families(EnrichmentSite& site,
                                                     std::vector<std::shared_ptr<const EnrichmentKind>> kinds,
                                                     CrackEnrichmentReport& report);

}  // namespace xefg
