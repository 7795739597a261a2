// SIMD width chosen at run time for hand-vectorised kernels (the gradient-moment stiffness of
// meshfree cells, the MLS group evaluation): packs of 4 doubles with AVX2 + FMA where the CPU has them, else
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
// The typedefs carry vector attributes, which `using` cannot:
// NOLINTBEGIN(modernize-use-using)
template <>
struct PackOf<2> {
  typedef double type __attribute__((vector_size(16)));
  typedef double unaligned __attribute__((vector_size(16), aligned(8), may_alias));
  typedef long long bits __attribute__((vector_size(16)));
};
template <>
struct PackOf<4> {
  typedef double type __attribute__((vector_size(32)));
  typedef double unaligned __attribute__((vector_size(32), aligned(8), may_alias));
  typedef long long bits __attribute__((vector_size(32)));
};
// NOLINTEND(modernize-use-using)
/// L doubles in one register (GCC/Clang vector extension); L = 2 or 4.
template <int L>
using Pack = typename PackOf<L>::type;

/// Lanes of V: 1 for double, L for Pack<L>. The helpers below that take V serve both, so one
/// kernel body compiles for a scalar tail and for the packs.
template <class V>
inline constexpr int lanes_of = sizeof(V) == sizeof(double) ? 1 : static_cast<int>(sizeof(V) / sizeof(double));

// Passing packs: kernels pass 4-lane packs by reference, and every helper here is
// always_inline, so no 32-byte pack crosses a real call (that would change the calling
// convention between AVX2 and baseline code); the helpers that return a pack by value exist
// only inlined. 2-lane packs travel in one SSE register either way.
// Loads and stores go through an unaligned, may_alias view of the pack (as _mm256_loadu_pd
// does): one vector move. A memcpy of 32 bytes is expanded by pieces of 16 under generic
// tuning, and the pack reloaded whole from the stack stalls store forwarding.
template <int L>
[[gnu::always_inline]] inline void load(Pack<L>& v, const double* p) {
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): the may_alias view
  v = *reinterpret_cast<const typename PackOf<L>::unaligned*>(p);
}

template <int L>
[[gnu::always_inline]] inline void store(double* p, const Pack<L>& v) {
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): the may_alias view
  *reinterpret_cast<typename PackOf<L>::unaligned*>(p) = v;
}

template <int L>
[[gnu::always_inline]] inline void splat(Pack<L>& v, double x) {
  Pack<L> r{};
  for (int i = 0; i < L; ++i) r[i] = x;
  v = r;
}

/// load, store and splat for V = double or a pack.
template <class V>
[[gnu::always_inline]] inline void load_as(V& v, const double* p) {
  if constexpr (lanes_of<V> == 1)
    v = *p;
  else
    load<lanes_of<V>>(v, p);
}
template <class V>
[[gnu::always_inline]] inline void store_as(double* p, const V& v) {
  if constexpr (lanes_of<V> == 1)
    *p = v;
  else
    store<lanes_of<V>>(p, v);
}
template <class V>
[[gnu::always_inline]] inline void splat_as(V& v, double x) {
  if constexpr (lanes_of<V> == 1)
    v = x;
  else
    splat<lanes_of<V>>(v, x);
}

/// The sum of the lanes, by halving in registers (lane extraction from a spilled pack would
/// read a wide store back in pieces, which stalls store forwarding). The order is fixed,
/// (v0 + v1) + (v2 + v3), the order of the transposed sums of several packs (pair_sums), so
/// that a sum does not depend on which of the two forms computed it.
template <int L>
[[gnu::always_inline]] inline double sum(const Pack<L>& v) {
  if constexpr (L == 4) {
    const Pack<2> half = __builtin_shufflevector(v, v, 0, 2) + __builtin_shufflevector(v, v, 1, 3);
    return half[0] + half[1];
  } else {
    return v[0] + v[1];
  }
}

/// Adjacent lanes of a and b summed, interleaved: (a0 + a1, b0 + b1) for 2 lanes,
/// (a0 + a1, b0 + b1, a2 + a3, b2 + b3) for 4 (one step of a transposed lane sum).
template <int L>
[[gnu::always_inline]] inline Pack<L> pair_sums(const Pack<L>& a, const Pack<L>& b) {
  if constexpr (L == 4)
    return __builtin_shufflevector(a, b, 0, 4, 2, 6) + __builtin_shufflevector(a, b, 1, 5, 3, 7);
  else
    return __builtin_shufflevector(a, b, 0, 2) + __builtin_shufflevector(a, b, 1, 3);
}

/// The lanes of a and b interleaved into two packs: (a0, b0, a1, b1), (a2, b2, a3, b3) for 4
/// lanes, (a0, b0), (a1, b1) for 2 (the x, y pairs of 2D vectors from their components).
template <int L>
[[gnu::always_inline]] inline void interleave(const Pack<L>& a, const Pack<L>& b, Pack<L>& first, Pack<L>& second) {
  if constexpr (L == 4) {
    first = __builtin_shufflevector(a, b, 0, 4, 1, 5);
    second = __builtin_shufflevector(a, b, 2, 6, 3, 7);
  } else {
    first = __builtin_shufflevector(a, b, 0, 2);
    second = __builtin_shufflevector(a, b, 1, 3);
  }
}

/// Lane-wise min(x, c), |x|, |m| sign(d) (m ≥ 0; the sign bit of d, so −0 counts as negative,
/// as std::copysign) and max(x, 0), for V = double or a pack, branch-free: for 2 lanes one SSE2
/// instruction each (minpd, andnot, and + or, maxpd; the compare-and-blend forms take 3–9),
/// for 4 lanes compare-and-blend or bit operations (compiled inside run_wide, so AVX).
template <class V>
[[gnu::always_inline]] inline V min_with(const V& x, double c) {
  if constexpr (lanes_of<V> == 1) {
    return x < c ? x : c;
  } else {
    V cv;
    splat<lanes_of<V>>(cv, c);
#if defined(__SSE2__)
    if constexpr (lanes_of<V> == 2) return _mm_min_pd(x, cv);
#endif
    return x < cv ? x : cv;
  }
}
template <class V>
[[gnu::always_inline]] inline V abs(const V& x) {
  if constexpr (lanes_of<V> == 1) {
    return __builtin_fabs(x);
  } else {
    using Bits = typename PackOf<lanes_of<V>>::bits;
    V sign;
    splat<lanes_of<V>>(sign, -0.0);
    return (V)((Bits)x & ~(Bits)sign);  // NOLINT(google-readability-casting): vector bit cast
  }
}
template <class V>
[[gnu::always_inline]] inline V with_sign_of(const V& m, const V& d) {
  if constexpr (lanes_of<V> == 1) {
    return __builtin_copysign(m, d);
  } else {
    using Bits = typename PackOf<lanes_of<V>>::bits;
    V sign;
    splat<lanes_of<V>>(sign, -0.0);
    return (V)((Bits)m | ((Bits)d & (Bits)sign));  // NOLINT(google-readability-casting): vector bit cast
  }
}
template <class V>
[[gnu::always_inline]] inline V positive_part(const V& x) {
#if defined(__SSE2__)
  if constexpr (lanes_of<V> == 2) return _mm_max_pd(x, _mm_setzero_pd());
#endif
  const V zero{};
  return x > zero ? x : zero;
}

/// True when the wide (AVX2 + FMA) kernels run: the CPU has both and neither XEFG_SIMD=sse2
/// nor use_wide(false) turned them off.
bool wide();
/// "avx2" or "sse2": the kernels in use (recorded in summary.json).
const char* width_name();
/// Throws InputError when XEFG_SIMD holds a value other than "", "auto" or "sse2".
void check_environment();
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
