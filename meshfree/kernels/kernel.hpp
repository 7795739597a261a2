// Compactly supported radial weight/kernel functions w(q), q = r / ρ ∈ [0, 1], shared by EFG
// (MLS weights) and SPH (smoothing kernels). Each returns w and dw/dq; w(q ≥ 1) = 0, w(0) = 1
// (EFG normalisation; SPH scales by its own dimension-dependent constant).
//   cubic spline   (seed paper eq. 4; Belytschko, Lu & Gu 1994): 2/3 − 4q² + 4q³ (q ≤ ½),
//                  4/3 − 4q + 4q² − 4/3 q³ (q ≤ 1), here divided by 2/3
//   quartic spline (Belytschko et al. 1994): 1 − 6q² + 8q³ − 3q⁴
//   Wendland C2    (Wendland 1995): (1 − q)⁴ (1 + 4q)
#pragma once

#include <string>
#include <vector>

namespace xefg {

enum class KernelType { CubicSpline, QuarticSpline, WendlandC2 };

KernelType parse_kernel(const std::string& name);
std::string to_string(KernelType type);
std::vector<std::string> kernel_names();

struct KernelValue {
  double w;
  double dw_dq;
};

inline KernelValue kernel_value(KernelType type, double q) {
  if (q >= 1.0) return {0.0, 0.0};
  switch (type) {
    case KernelType::CubicSpline:
      if (q <= 0.5) return {1.0 - 6.0 * q * q + 6.0 * q * q * q, -12.0 * q + 18.0 * q * q};
      {
        const double s = 1.0 - q;
        return {2.0 * s * s * s, -6.0 * s * s};
      }
    case KernelType::QuarticSpline:
      return {1.0 - 6.0 * q * q + 8.0 * q * q * q - 3.0 * q * q * q * q, -12.0 * q + 24.0 * q * q - 12.0 * q * q * q};
    case KernelType::WendlandC2: {
      const double s = 1.0 - q;
      const double s3 = s * s * s;
      return {s3 * s * (1.0 + 4.0 * q), -20.0 * q * s3};
    }
  }
  return {0.0, 0.0};
}

}  // namespace xefg
