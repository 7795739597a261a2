#include "framework/materials/j2_plasticity.hpp"

#include <algorithm>

namespace xefg {

double J2Material::yield(double plastic_strain) const {
  if (table.empty()) return yield_stress + hardening * plastic_strain;
  if (plastic_strain >= table.back()[0]) return table.back()[1] + hardening * (plastic_strain - table.back()[0]);
  const auto upper = std::upper_bound(table.begin(), table.end(), plastic_strain,
                                      [](double e, const std::array<double, 2>& p) { return e < p[0]; });
  if (upper == table.begin()) return table.front()[1];
  const auto lower = upper - 1;
  const double t = (plastic_strain - (*lower)[0]) / ((*upper)[0] - (*lower)[0]);
  return (*lower)[1] + t * ((*upper)[1] - (*lower)[1]);
}

double J2Material::slope(double plastic_strain) const {
  if (table.empty() || plastic_strain >= table.back()[0]) return hardening;
  const auto upper = std::upper_bound(table.begin(), table.end(), plastic_strain,
                                      [](double e, const std::array<double, 2>& p) { return e < p[0]; });
  if (upper == table.begin()) return hardening;
  const auto lower = upper - 1;
  return ((*upper)[1] - (*lower)[1]) / ((*upper)[0] - (*lower)[0]);
}

}  // namespace xefg
