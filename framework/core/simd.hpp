// SIMD width chosen at run time for hand-vectorised kernels (now the gradient-moment stiffness
// of meshfree cells): packs of 4 doubles with AVX2 + FMA where the CPU has them, else
// packs of 2 (SSE2, the x86-64 baseline the library is built for). A kernel is a template on
// the pack width L; run_wide() compiles its L = 4 instance for AVX2 by inlining it completely
// (gnu::flatten), so no AVX2 code leaks into shared symbols and no pack crosses a function
// boundary: plugins built without -mavx2 stay ABI-compatible. XEFG_SIMD=sse2 in the
// environment forces the baseline (bitwise-reproducible results across machines).
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace xefg::simd {

template <int L>
struct PackOf;
template <>
struct PackOf<2> {
  typedef double type __attribute__((vector_size(16)));                              // NOLINT(modernize-use-using)
  typedef double unaligned __attribute__((vector_size(16), aligned(8), may_alias));  // NOLINT
};
template <>
struct PackOf<4> {
  typedef double type __attribute__((vector_size(32)));                              // NOLINT(modernize-use-using)
  typedef double unaligned __attribute__((vector_size(32), aligned(8), may_alias));  // NOLINT
};
/// L doubles in one register (GCC/Clang vector extension); L = 2 or 4.
template <int L>
using Pack = typename PackOf<L>::type;

// 4-lane packs pass by reference only: a 32-byte pack by value would change the calling
// convention between AVX2 and baseline code (-Wpsabi). 2-lane packs travel in one SSE register
// either way, so the lane-wise helpers below take and return them by value.
// Loads and stores go through an unaligned, may_alias view of the pack (as _mm256_loadu_pd
// does): one vector move. A memcpy of 32 bytes is expanded by pieces of 16 under generic
// tuning, and the pack reloaded whole from the stack stalls store forwarding.
template <int L>
[[gnu::always_inline]] inline void load(Pack<L>& v, const double* p) {
  v = *reinterpret_cast<const typename PackOf<L>::unaligned*>(
      p);  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
}

template <int L>
[[gnu::always_inline]] inline void store(double* p, const Pack<L>& v) {
  *reinterpret_cast<typename PackOf<L>::unaligned*>(p) = v;  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
}

template <int L>
[[gnu::always_inline]] inline void splat(Pack<L>& v, double x) {
  Pack<L> r{};
  for (int i = 0; i < L; ++i) r[i] = x;
  v = r;
}

/// The sum of the lanes, by halving in registers (lane extraction from a spilled pack would
/// read a wide store back in pieces, which stalls store forwarding).
template <int L>
[[gnu::always_inline]] inline double sum(const Pack<L>& v) {
  if constexpr (L == 4) {
    const Pack<2> half = __builtin_shufflevector(v, v, 0, 1) + __builtin_shufflevector(v, v, 2, 3);
    return half[0] + half[1];
  } else {
    return v[0] + v[1];
  }
}

/// Lane-wise min(x, c), |x|, |m| sign(d) (m ≥ 0) and max(x, 0) of a pack (V = Pack<2> or
/// Pack<4>; for V = double the same with scalars), branch-free: for 2 lanes one SSE2
/// instruction each (minpd, andnot, and + or, maxpd; the compare-and-blend forms take 3–9),
/// for 4 lanes the same through bit masks (compiled inside run_wide, so AVX).
template <class V>
[[gnu::always_inline]] inline V min_with(const V& x, double c) {
  if constexpr (sizeof(V) == sizeof(double)) {
    return x < c ? x : c;
  } else {
    V cv;
    splat<sizeof(V) / sizeof(double)>(cv, c);
#if defined(__SSE2__)
    if constexpr (sizeof(V) == 16) return _mm_min_pd(x, cv);
#endif
    return x < cv ? x : cv;
  }
}
template <class V>
[[gnu::always_inline]] inline V abs(const V& x) {
#if defined(__SSE2__)
  if constexpr (sizeof(V) == 16) return _mm_andnot_pd(_mm_set1_pd(-0.0), x);
#endif
  return x < 0.0 ? -x : x;
}
template <class V>
[[gnu::always_inline]] inline V with_sign_of(const V& m, const V& d) {
#if defined(__SSE2__)
  if constexpr (sizeof(V) == 16) return _mm_or_pd(m, _mm_and_pd(_mm_set1_pd(-0.0), d));
#endif
  return d < 0.0 ? -m : m;
}
template <class V>
[[gnu::always_inline]] inline V positive_part(const V& x) {
#if defined(__SSE2__)
  if constexpr (sizeof(V) == 16) return _mm_max_pd(x, _mm_setzero_pd());
#endif
  const V zero{};
  return x > zero ? x : zero;
}

/// True when the wide (AVX2 + FMA) kernels run: the CPU has both and neither XEFG_SIMD=sse2
/// nor use_wide(false) turned them off.
bool wide();
/// Turns the wide kernels on (when the CPU has them) or off; returns the previous setting.
/// For tests that compare both paths; not thread-safe against running kernels.
bool use_wide(bool on);

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
/// Runs f (a lambda calling a kernel's L = 4 instance) compiled for AVX2 + FMA.
template <class F>
[[gnu::target("avx2,fma"), gnu::flatten]] inline void run_wide(F&& f) {
  f();
}
#else
template <class F>
inline void run_wide(F&& f) {
  f();
}
#endif

}  // namespace xefg::simd
