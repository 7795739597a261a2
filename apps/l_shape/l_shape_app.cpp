// The L-shaped panel's exact corner singularity for solid scenes: [exact] type = "l-shape-mode-i"
// (l_shape_exact.hpp), with [[exact_traction]] on the outer edges. Sample run:
//   xefg run apps/solid/l-shape.toml --out out/l-shape
#include "apps/l_shape/l_shape_exact.hpp"
#include "apps/register_apps.hpp"

namespace xefg::apps {

void register_l_shape(Registries& r) {
  Schema e("the L-shaped panel's mode-I corner field on [-1, 1]^2 minus (0, 1) x (-1, 0) (l_shape_exact.hpp)");
  e.add_double("amplitude", 1.0, "A: sigma ~ A r^(lambda - 1)", "Pa");
  r.exact_solutions.add(
      "l-shape-mode-i", "mode-I re-entrant corner field, lambda = 0.5444837 (Szabo & Babuska 1991; compiled)",
      std::move(e),
      ExactSolutionFactory{[](const Parameters& p, const IsotropicElastic& m, ElasticModel model) {
                             return LShapeExact(p.get_double("amplitude"), m, model).as_exact_solution();
                           },
                           nullptr});
}

}  // namespace xefg::apps
