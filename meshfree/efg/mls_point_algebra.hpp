// The per-point algebra of moving least squares, for several evaluation points at once: from
// the moments A = Σ w p pᵀ and ∂_k A = Σ ∂_k w p pᵀ to γ = A⁻¹ p(x) and
// ∂_k γ = A⁻¹(∂_k p − ∂_k A γ) (Belytschko, Lu & Gu 1994, eqs. 16–18). V is double (one point)
// or simd::Pack<L> (L points, one per lane: no horizontal sums, independent lanes, so the
// divisions and the solve of one point overlap those of the others). Invariant: a lane whose
// moment matrix is not positive definite, or whose pivot ratio is below min_rcond, is
// reported (the lane's outputs are then meaningless and must not be used).
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>

#include "framework/core/simd.hpp"

namespace xefg::mls_algebra {

template <class V>
inline constexpr int lanes_of = std::is_same_v<V, double> ? 1 : static_cast<int>(sizeof(V) / sizeof(double));

template <class V>
[[gnu::always_inline]] inline void load(V& v, const double* p) {
  if constexpr (std::is_same_v<V, double>)
    v = *p;
  else
    simd::load<lanes_of<V>>(v, p);
}
template <class V>
[[gnu::always_inline]] inline void store(double* p, const V& v) {
  if constexpr (std::is_same_v<V, double>)
    *p = v;
  else
    simd::store<lanes_of<V>>(p, v);
}
template <class V>
[[gnu::always_inline]] inline void splat(V& v, double x) {
  if constexpr (std::is_same_v<V, double>)
    v = x;
  else
    simd::splat<lanes_of<V>>(v, x);
}

/// The M basis terms at the scaled coordinates ξ: 1, ξ_k, then (quadratic, M > dim + 1)
/// ξ_k ξ_l for k ≤ l.
template <int dim, int M, class V>
[[gnu::always_inline]] inline void basis_terms(const std::array<V, dim>& xi, std::array<V, M>& p) {
  splat(p[0], 1.0);
  for (int k = 0; k < dim; ++k) p[1 + k] = xi[k];
  if constexpr (M > dim + 1) {
    int m = dim + 1;
    for (int k = 0; k < dim; ++k)
      for (int l = k; l < dim; ++l) p[m++] = xi[k] * xi[l];
  }
}

/// ∂p/∂x_j = (∂p/∂ξ_j) s⁻¹ of the basis in the scaled coordinates ξ = (x − c) s⁻¹.
template <int dim, int M, class V>
[[gnu::always_inline]] inline void basis_gradient(const std::array<V, dim>& xi, double inv_s,
                                                  std::array<std::array<V, M>, dim>& dp) {
  for (int j = 0; j < dim; ++j) {
    for (auto& v : dp[j]) splat(v, 0.0);
    splat(dp[j][1 + j], inv_s);
    if constexpr (M > dim + 1) {
      int m = dim + 1;
      for (int k = 0; k < dim; ++k)
        for (int l = k; l < dim; ++l, ++m) {
          if (j == k) dp[j][m] += xi[l] * inv_s;
          if (j == l) dp[j][m] += xi[k] * inv_s;
        }
    }
  }
}

/// The solution of A y = b for a small symmetric positive definite A (row-major M × M), by one
/// of two forms chosen per size: M = 3 (2D linear basis) the inverse from cofactors, else
/// LDLᵀ without pivoting (Golub & Van Loan, Alg. 4.1.2). Either gives the pivots D (for the
/// 3 × 3 from its leading minors: a00, C22 / a00, det / C22) for the conditioning check.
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
      splat(one, 1.0);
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
        splat(one, 1.0);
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

/// γ and ∂γ at the lanes_of<V> points q0, q0 + 1, … from their moments, all arrays point-minor
/// (stride nq): moment[(k · n_products + rc) · nq + q] with k = 0 for A and 1 + j for ∂_j A, rc
/// the upper-triangle index of (r, c); xi[j · nq + q] the scaled coordinates; gamma[r · nq + q];
/// dgamma[(j · M + r) · nq + q]. Returns the first lane that fails the positivity or
/// conditioning check (min D > min_rcond · max D), or −1.
template <int dim, int M, class V>
[[gnu::always_inline]] inline int solve_points(const double* moment, const double* xi, std::size_t nq, std::size_t q0,
                                               double inv_s, double min_rcond, double* gamma, double* dgamma) {
  constexpr int n_products = M * (M + 1) / 2;
  std::array<V, M * M> a;
  for (int r = 0, rc = 0; r < M; ++r)
    for (int c = r; c < M; ++c, ++rc) {
      load(a[r * M + c], moment + static_cast<std::size_t>(rc) * nq + q0);
      a[c * M + r] = a[r * M + c];
    }
  const SmallSpdSolver<M, V> solver(a);
  // The check, lane by lane: a NaN pivot (a zero one upstream) fails it too.
  const auto& d = solver.pivots();
  V lo = d[0], hi = d[0];
  for (int j = 1; j < M; ++j) lo = d[j] < lo ? d[j] : lo, hi = d[j] > hi ? d[j] : hi;
  V rcond;
  splat(rcond, min_rcond);
  const V threshold = rcond * hi;
  for (int lane = 0; lane < lanes_of<V>; ++lane) {
    double lo_l, th_l;
    if constexpr (std::is_same_v<V, double>)
      lo_l = lo, th_l = threshold;
    else
      lo_l = lo[lane], th_l = threshold[lane];
    if (!(lo_l > 0.0 && lo_l > th_l)) return lane;
  }
  std::array<V, dim> x;
  for (int j = 0; j < dim; ++j) load(x[j], xi + static_cast<std::size_t>(j) * nq + q0);
  std::array<V, M> p, g;
  basis_terms<dim, M, V>(x, p);
  solver.solve(p, g);
  for (int r = 0; r < M; ++r) store(gamma + static_cast<std::size_t>(r) * nq + q0, g[r]);
  std::array<std::array<V, M>, dim> dp;
  basis_gradient<dim, M, V>(x, inv_s, dp);
  for (int j = 0; j < dim; ++j) {
    // rhs = ∂_j p − ∂_j A γ, ∂_j A read row by row from its upper triangle.
    const double* da = moment + static_cast<std::size_t>((1 + j) * n_products) * nq + q0;
    std::array<V, M> rhs = dp[j], dg;
    for (int r = 0; r < M; ++r)
      for (int c = 0; c < M; ++c) {
        const int lo_rc = r <= c ? r : c, hi_rc = r <= c ? c : r;
        const int rc = lo_rc * M - lo_rc * (lo_rc - 1) / 2 + (hi_rc - lo_rc);
        V v;
        load(v, da + static_cast<std::size_t>(rc) * nq);
        rhs[r] -= v * g[c];
      }
    solver.solve(rhs, dg);
    for (int r = 0; r < M; ++r) store(dgamma + static_cast<std::size_t>(j * M + r) * nq + q0, dg[r]);
  }
  return -1;
}

}  // namespace xefg::mls_algebra
