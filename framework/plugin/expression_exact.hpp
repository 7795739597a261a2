// The exact solution given as expressions in a scene ([exact] type = "expression", the
// default): u from expressions; ∇u from expressions or, when absent, from 4th-order central
// differences of u, f' = (f(x−2h) − 8f(x−h) + 8f(x+h) − f(x+2h)) / 12h (exact for quartics'
// derivatives up to cubics), h = 1e-3 (1 + |x|). Interpreted per point (muParser): a compiled
// solution registered by name (registries.exact_solutions) costs less in the error norms.
#pragma once

#include "framework/plugin/registries.hpp"

namespace xefg {

/// Registers "expression" in registries.exact_solutions.
void register_expression_exact(Registries& registries);

}  // namespace xefg
