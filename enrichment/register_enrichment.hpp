// Registration of the built-in enrichment families (heaviside, tip-branch, ridge) with
// registries.enrichments: explicit, called from apps' register_builtin.
#pragma once

#include "framework/plugin/registries.hpp"

namespace xefg {

void register_enrichment(Registries& registries);

}  // namespace xefg
