// Compactly supported radial weight/kernel functions w(q), q = r / ρ ∈ [0, 1], shared by EFG
// (MLS weights) and SPH (smoothing kernels). Each returns w and dw/dq; w(q ≥ 1) = 0, w(0) = 1
// (EFG normalisation; SPH scales by its own dimension-dependent constant).
//   cubic spline   (seed paper eq. 4; Belytschko, Lu & Gu 1994): 2/3 − 4q² + 4q³ (q ≤ ½),
//                  4/3 − 4q + 4q² − 4/3 q³ (q ≤ 1), here divided by 2/3
//   quartic spline (Belytschko et al. 1994): 1 − 6q² + 8q³ − 3q⁴
//   Wendland C2    (Wendland 1995): (1 − q)⁴ (1 + 4q)
#pragma once

#include <string>
#include <type_traits>
#include <vector>

#include "framework/core/simd.hpp"

namespace xefg {

enum class KernelType { CubicSpline, QuarticSpline, WendlandC2 };

KernelType parse_kernel(const std::string& name);
std::string to_string(KernelType type);
std::vector<std::string> kernel_names();

/// w and dw/dq; V = double, or a SIMD pack of lanes (simd::Pack<L>: L points at once).
template <class V>
struct KernelValues {
  V w;
  V dw_dq;
};
using KernelValue = KernelValues<double>;

/// The kernel known at compile time (inlined in hot loops); q ∈ [0, 1) is the caller's check.
template <KernelType type, class V = double>
[[gnu::always_inline]] inline KernelValues<V> kernel_value_of(const V& q) {
  using simd::positive_part;
  if constexpr (type == KernelType::CubicSpline) {
    // As truncated powers (de Boor, A Practical Guide to Splines, ch. IX): with s = 1 − q and
    // t = max(½ − q, 0), w = 2 s³ − 8 t³ (= 1 − 6q² + 6q³ for q ≤ ½). No select: GCC turned the
    // two-piece select into a branch, which mispredicts (q is data).
    const V s = 1.0 - q, t = positive_part(V(0.5 - q));
    return {2.0 * s * s * s - 8.0 * t * t * t, -6.0 * s * s + 24.0 * t * t};
  } else if constexpr (type == KernelType::QuarticSpline) {
    return {1.0 - 6.0 * q * q + 8.0 * q * q * q - 3.0 * q * q * q * q, -12.0 * q + 24.0 * q * q - 12.0 * q * q * q};
  } else {
    const V s = 1.0 - q;
    const V s3 = s * s * s;
    return {s3 * s * (1.0 + 4.0 * q), -20.0 * q * s3};
  }
}

/// Calls f(std::integral_constant<KernelType, type>{}) for the runtime kernel type.
template <class F>
decltype(auto) with_kernel(KernelType type, F&& f) {
  switch (type) {
    case KernelType::QuarticSpline:
      return f(std::integral_constant<KernelType, KernelType::QuarticSpline>{});
    case KernelType::WendlandC2:
      return f(std::integral_constant<KernelType, KernelType::WendlandC2>{});
    default:
      return f(std::integral_constant<KernelType, KernelType::CubicSpline>{});
  }
}

inline KernelValue kernel_value(KernelType type, double q) {
  if (q >= 1.0) return {0.0, 0.0};
  return with_kernel(type, [q](auto t) { return kernel_value_of<decltype(t)::value>(q); });
}

}  // namespace xefg
