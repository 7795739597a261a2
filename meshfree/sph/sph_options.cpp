#include "meshfree/sph/sph_options.hpp"

#include <sstream>

namespace xefg {

std::optional<SphInputProblem> periodic_box_problem(const SphOptions& options, int dim) {
  const double h = options.h0() * (options.variable_h ? options.h_max : 1.0);
  const double reach = (1.0 + options.skin) * support_per_h(options.kernel) * h;
  for (int k = 0; k < dim; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    if (!options.periodic[uk]) continue;
    const double length = options.periodic_hi[k] - options.periodic_lo[k];
    std::ostringstream why;
    why.precision(12);
    if (!(length > 0.0)) {
      why << "the periodic box has no extent along axis " << k << " (periodic_lo " << options.periodic_lo[k]
          << " m, periodic_hi " << options.periodic_hi[k] << " m); periodic_hi must exceed periodic_lo";
      return SphInputProblem{uk, why.str()};
    }
    if (!(length > 2.0 * reach)) {
      why << "the periodic box is " << length << " m along axis " << k
          << ", not more than twice the pair search radius " << reach
          << " m: a particle would meet its own image; make the box longer than " << 2.0 * reach << " m";
      return SphInputProblem{uk, why.str()};
    }
  }
  return std::nullopt;
}

std::optional<std::string> graded_spacing_problem(const SphOptions& options) {
  if (!options.graded_spacing || (options.artificial_stress <= 0.0 && options.shifting <= 0.0)) return std::nullopt;
  return std::string(
      "artificial_stress and shifting (scaled by W(d0) of the one spacing d0) are on, and the blocks sit on "
      "lattices of different spacings: set them to 0 or give the blocks one spacing");
}

}  // namespace xefg
