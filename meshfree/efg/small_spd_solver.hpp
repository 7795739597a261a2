// A small symmetric positive definite solve for one point (V = double) or several at once
// (V = simd::Pack<L>, one system per lane): the factorisation once, then solves for as many
// right-hand sides as needed. M = 3 (the 2D linear MLS basis) by the inverse from cofactors,
// else LDLᵀ without pivoting (Golub & Van Loan, Alg. 4.1.2). Invariant: pivots() are the LDLᵀ
// pivots D (for the 3 × 3 from the leading minors: a00, C22 / a00, det / C22), all > 0 iff A
// is positive definite; the solves are meaningful only then (the caller checks).
#pragma once

#include <array>

#include "framework/core/simd.hpp"

namespace xefg {

/// A: row-major M × M, symmetric.
template <int M, class V>
class SmallSpdSolver {
 public:
  explicit SmallSpdSolver(const std::array<V, M * M>& a) {
    if constexpr (M == 3) {
      const V c00 = a[4] * a[8] - a[5] * a[5];
      const V c01 = a[2] * a[5] - a[1] * a[8];
      const V c02 = a[1] * a[5] - a[2] * a[4];
      const V c11 = a[0] * a[8] - a[2] * a[2];
      const V c12 = a[1] * a[2] - a[0] * a[5];
      const V c22 = a[0] * a[4] - a[1] * a[1];
      const V det = a[0] * c00 + a[1] * c01 + a[2] * c02;
      d_ = {a[0], c22 / a[0], det / c22};
      V one;
      simd::splat_as(one, 1.0);
      const V inv_det = one / det;
      f_ = {c00 * inv_det, c01 * inv_det, c02 * inv_det, c01 * inv_det, c11 * inv_det,
            c12 * inv_det, c02 * inv_det, c12 * inv_det, c22 * inv_det};
    } else {
      // f_ holds the unit lower factor below the diagonal; inv_d_ the reciprocal pivots.
      for (int j = 0; j < M; ++j) {
        V dj = a[j * M + j];
        for (int k = 0; k < j; ++k) dj -= f_[j * M + k] * f_[j * M + k] * d_[k];
        d_[j] = dj;
        V one;
        simd::splat_as(one, 1.0);
        inv_d_[j] = one / dj;
        for (int i = j + 1; i < M; ++i) {
          V v = a[i * M + j];
          for (int k = 0; k < j; ++k) v -= f_[i * M + k] * f_[j * M + k] * d_[k];
          f_[i * M + j] = v * inv_d_[j];
        }
      }
    }
  }
  /// The pivots of LDLᵀ (all > 0 iff A is positive definite).
  [[nodiscard]] const std::array<V, M>& pivots() const { return d_; }
  void solve(const std::array<V, M>& b, std::array<V, M>& y) const {
    if constexpr (M == 3) {
      for (int r = 0; r < M; ++r) y[r] = f_[r * M] * b[0] + f_[r * M + 1] * b[1] + f_[r * M + 2] * b[2];
    } else {
      y = b;
      for (int i = 0; i < M; ++i)
        for (int k = 0; k < i; ++k) y[i] -= f_[i * M + k] * y[k];
      for (int i = 0; i < M; ++i) y[i] *= inv_d_[i];
      for (int i = M - 1; i >= 0; --i)
        for (int k = i + 1; k < M; ++k) y[i] -= f_[k * M + i] * y[k];
    }
  }

 private:
  std::array<V, M * M> f_{};
  std::array<V, M> d_{};
  std::array<V, M> inv_d_{};
};

}  // namespace xefg
