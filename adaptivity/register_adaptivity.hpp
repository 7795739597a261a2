// Registration of the adaptivity wing's built-ins: the error estimators (recovery, residual),
// the markers (dorfler, maximum) and the adaptive strategies (uniform, h, r), each with the
// schema of its [adaptivity] keys. Explicit, called from apps' register_builtin.
#pragma once

#include "framework/plugin/registries.hpp"

namespace xefg {

void register_adaptivity(Registries& registries);

}  // namespace xefg
