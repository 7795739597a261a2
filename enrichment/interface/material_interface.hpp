// A material interface inside cells as a level set (Sukumar et al. 2001, CMAME 190:6183; Moës,
// Cloirec, Cartraud & Remacle 2003, CMAME 192:3163): nodal values φ_I of a level set (φ < 0 in
// the inclusion) interpolated by the T3 shape functions, whose zero set, a closed polyline with
// vertices on cell edges, is the interface the cut cells follow. The ridge enrichment
// (enrichment/interface/ridge_enrichment.hpp)
//   ψ(x) = Σ_I N_I(x) |φ_I| − |Σ_I N_I(x) φ_I|
// is continuous, kinked exactly on that polyline and zero in uncut cells, so the decorated
// approximation stays conforming; it enriches the nodes of cut cells. Invariant: one closed loop;
// nodal values are never exactly zero (a node on the interface is moved off it by 1e-9 h).
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "enrichment/crack/crack.hpp"
#include "enrichment/crack/crack_cells.hpp"
#include "enrichment/enriched.hpp"
#include "enrichment/enrichment_kind.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

struct LevelSetInterface {
  std::vector<double> nodal_phi;  ///< per mesh node
  Crack polyline;                 ///< the zero set of the interpolated level set (closed)
};

/// The interface of `phi` on a T3 mesh: InputError for other cells or when the zero set is not one
/// closed loop inside the mesh.
LevelSetInterface level_set_interface(const Mesh<2>& mesh, const std::function<double(const Vec<2>&)>& phi);

class RidgeFunction final : public EnrichmentFunctions<2> {
 public:
  /// `base` is the approximation being enriched (its nodal functions are the N_I).
  RidgeFunction(const Approximation<2>& base, std::vector<double> nodal_phi)
      : base_(base), phi_(std::move(nodal_phi)) {}
  [[nodiscard]] int count() const override { return 1; }
  void evaluate(const Vec<2>& x, const PointHint<2>& hint, double* values, Vec<2>* grads) const override;
  [[nodiscard]] std::string name() const override { return "ridge"; }

 private:
  const Approximation<2>& base_;
  std::vector<double> phi_;
};

/// The kinds' families (empty: the ridge, RidgeEnrichment) on the nodal functions of the cells
/// the interface cuts (`cells` from the interface's polyline; `scheme` the method's, for the
/// cells' supports).
std::unique_ptr<Enriched<2>> enrich_interface(std::unique_ptr<Approximation<2>> base, const QuadratureScheme<2>& scheme,
                                              const CrackCells& cells, const LevelSetInterface& interface,
                                              std::vector<std::shared_ptr<const EnrichmentKind>> kinds = {});

}  // namespace xefg
