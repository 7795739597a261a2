// Convergence rates for the tests: the least-squares slope of ln y against ln x over all the
// given pairs (x, y > 0), e.g. ln(error) against ln(h), or −slope against ln(dofs). The tests'
// own arithmetic, independent of the framework's study code.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace xefg::test {

inline double log_log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double u = std::log(x[i]), v = std::log(y[i]);
    sx += u, sy += v, sxx += u * u, sxy += u * v;
  }
  const auto m = static_cast<double>(n);
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

/// The rate in dofs, −d ln(error) / d ln(dofs), over the last `count` entries.
inline double rate_in_dofs(const std::vector<double>& dofs, const std::vector<double>& error, std::size_t count) {
  const auto first = static_cast<std::ptrdiff_t>(dofs.size() - count);
  return -log_log_slope(std::vector<double>(dofs.begin() + first, dofs.end()),
                        std::vector<double>(error.begin() + first, error.end()));
}

}  // namespace xefg::test
