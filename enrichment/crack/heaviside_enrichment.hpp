// The crack's jump enrichment kind "heaviside": H(x) = sign φ(x) (HeavisideFunction) on every
// node whose support the crack splits and that is not near a tip (so also the geometric tip
// nodes behind the tip cells: the discontinuous base of GetFEM's mesh_fem_level_set, which
// lowers the K_I error at nx = 65 from 0.14 % to 0.09 %) — unless the crack leaves at most
// `sliver` of the support's area {φ_I ≠ 0} on one side (such a function is nearly a multiple of
// the base one and makes the matrix singular; it is dropped, and the jump there is carried by
// the neighbours; an MLS support that a cut cell touches but the crack misses has fraction 0).
// A crack that splits no cell and no support is an InputError.
#pragma once

#include <array>
#include <vector>

#include "enrichment/enrichment_kind.hpp"

namespace xefg {

class HeavisideEnrichment final : public EnrichmentKind {
 public:
  /// sliver: the least area fraction of a support on either side, in [0, 0.5).
  explicit HeavisideEnrichment(double sliver);
  void enrich(EnrichmentSite& site, std::vector<EnrichmentFamily<2>>& families,
              CrackEnrichmentReport& report) const override;

 private:
  double sliver_;
};

/// Per nodal function (zero where the crack does not split the support): the area of its support
/// {φ_I ≠ 0} on the crack's + and − side, by quadrature over the cells the split supports touch:
/// a 3-point interior rule on the sub-triangles of cut cells, the method's points elsewhere.
std::vector<std::array<double, 2>> split_support_areas(const EnrichmentSite& site);

}  // namespace xefg
