// The scene's [adaptivity] section, read from the registries. The section is selected by its
// `estimator` key (default "recovery"): the selected estimator's own keys, plus the loop's keys,
// `strategy` (none, or a registered adaptive strategy), `marking` (a registered marker) and the
// keys of every registered marker and strategy (all of them, whichever is selected, as the
// section was flat before the registries). The alternatives are composed when a scene is
// validated or described, so entries a plugin registers later bring their keys. An unknown
// estimator, marker or strategy is an InputError at its line with did-you-mean. Entries that
// share a key (the markers' theta) must declare it with the same type.
#pragma once

#include "adaptivity/loop/adaptive_run.hpp"
#include "framework/io/schema.hpp"
#include "framework/plugin/registries.hpp"

namespace xefg {

/// Adds [adaptivity] to `scene`.
void add_adaptivity_section(Schema& scene, const Registries& registries);

/// The loop's options from a validated [adaptivity] section whose strategy is not "none": the
/// components built by their factories. InputError on the estimator key when the estimator
/// refuses `method`.
AdaptivityOptions read_adaptivity(const Registries& registries, const Parameters& section, const MethodInfo& method,
                                  const AdaptContext& context);

}  // namespace xefg
