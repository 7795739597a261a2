// SIMD width chosen at run time for hand-vectorised kernels (now the gradient-moment stiffness
// of meshfree cells): packs of 4 doubles with AVX2 + FMA where the CPU has them, else
// packs of 2 (SSE2, the x86-64 baseline the library is built for). A kernel is a template on
// the pack width L; run_wide() compiles its L = 4 instance for AVX2 by inlining it completely
// (gnu::flatten), so no AVX2 code leaks into shared symbols and no pack crosses a function
// boundary: plugins built without -mavx2 stay ABI-compatible. XEFG_SIMD=sse2 in the
// environment forces the baseline (bitwise-reproducible results across machines).
#pragma once

#include <cstring>

namespace xefg::simd {

template <int L>
struct PackOf;
template <>
struct PackOf<2> {
  typedef double type __attribute__((vector_size(16)));  // NOLINT(modernize-use-using): attribute
};
template <>
struct PackOf<4> {
  typedef double type __attribute__((vector_size(32)));  // NOLINT(modernize-use-using): attribute
};
/// L doubles in one register (GCC/Clang vector extension); L = 2 or 4.
template <int L>
using Pack = typename PackOf<L>::type;

// 4-lane packs pass by reference only: a 32-byte pack by value would change the calling
// convention between AVX2 and baseline code (-Wpsabi). 2-lane packs travel in one SSE register
// either way, so the lane-wise helpers below take and return them by value.
template <int L>
[[gnu::always_inline]] inline void load(Pack<L>& v, const double* p) {
  std::memcpy(&v, p, sizeof v);
}

template <int L>
[[gnu::always_inline]] inline void store(double* p, const Pack<L>& v) {
  std::memcpy(p, &v, sizeof v);
}

template <int L>
[[gnu::always_inline]] inline void splat(Pack<L>& v, double x) {
  for (int i = 0; i < L; ++i) v[i] = x;
}

/// Lane-wise min(x, c), |x| and |m| sign(d) of a 2-lane pack, branch-free (compare + mask).
[[gnu::always_inline]] inline Pack<2> min_with(Pack<2> x, double c) {
  Pack<2> cv;
  splat<2>(cv, c);
  return x < cv ? x : cv;
}
[[gnu::always_inline]] inline Pack<2> abs(Pack<2> x) {
  return x < 0.0 ? -x : x;
}
[[gnu::always_inline]] inline Pack<2> with_sign_of(Pack<2> m, Pack<2> d) {
  return d < 0.0 ? -m : m;
}
/// max(x, 0); lane-wise for a pack (V: double or Pack<2>).
template <class V>
[[gnu::always_inline]] inline V positive_part(const V& x) {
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
