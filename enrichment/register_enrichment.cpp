#include "enrichment/register_enrichment.hpp"

#include <algorithm>

#include "enrichment/crack/heaviside_enrichment.hpp"
#include "enrichment/crack/tip_branch_enrichment.hpp"
#include "enrichment/interface/ridge_enrichment.hpp"

namespace xefg {

namespace {

// The section's value of key, or the fallback when the section's schema has no such key.
double double_or(const Parameters& p, const char* key, double fallback) {
  const auto keys = p.names();
  return std::find(keys.begin(), keys.end(), key) != keys.end() ? p.get_double(key) : fallback;
}
std::string string_or(const Parameters& p, const char* key, const std::string& fallback) {
  const auto keys = p.names();
  return std::find(keys.begin(), keys.end(), key) != keys.end() ? p.get_string(key) : fallback;
}

}  // namespace

void register_enrichment(Registries& r) {
  // A kind's keys live in the section that selects it ([[crack]]); its schema lists them for
  // `xefg describe`. Sections that lack a key (an interface's) get the default.
  Schema heaviside("crack faces: sign of the crack's level set on the nodes whose support the crack splits");
  heaviside.add_double("sliver", 1e-4, "least area fraction of a node's support on either side of the crack")
      .range_exclusive_max(0.0, 0.5);
  r.enrichments.add("heaviside", "the jump across the crack faces, H = sign(phi)", std::move(heaviside),
                    [](const Parameters& p) -> std::shared_ptr<const EnrichmentKind> {
                      return std::make_shared<HeavisideEnrichment>(double_or(p, "sliver", 1e-4));
                    });
  Schema tip("crack tips: the four branch functions of Fleming et al. 1997 on the nodes near each tip");
  tip.add_string("tip_enrichment", "topological",
                 "tip functions on the tip cells' nodes (topological) or on all nodes within radius (geometric)")
      .choices({"topological", "geometric"});
  tip.add_double("radius", 0.0, "geometric tip enrichment radius r_e", "m").non_negative();
  r.enrichments.add("tip-branch", "the near-tip displacement fields of modes I and II (sqrt(r) branch functions)",
                    std::move(tip), [](const Parameters& p) -> std::shared_ptr<const EnrichmentKind> {
                      return std::make_shared<TipBranchEnrichment>(string_or(p, "tip_enrichment", "topological"),
                                                                   double_or(p, "radius", 0.0));
                    });
  r.enrichments.add(
      "ridge", "material interface: Moes' ridge, a kink on the level set's zero line, zero in uncut cells", Schema{},
      [](const Parameters&) -> std::shared_ptr<const EnrichmentKind> { return std::make_shared<RidgeEnrichment>(); });
}

}  // namespace xefg
