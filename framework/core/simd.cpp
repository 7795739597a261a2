#include "framework/core/simd.hpp"

#include <atomic>
#include <cstdlib>
#include <string>
#include <string_view>

#include "framework/core/error.hpp"

namespace xefg::simd {
namespace {

bool cpu_has_wide() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

std::atomic<bool>& wide_setting() {
  static std::atomic<bool> on = [] {
    const char* forced = std::getenv("XEFG_SIMD");
    return cpu_has_wide() && !(forced && std::string_view(forced) == "sse2");
  }();
  return on;
}

}  // namespace

const char* width_name() {
  return wide() ? "avx2" : "sse2";
}

void check_environment() {
  const char* forced = std::getenv("XEFG_SIMD");
  if (forced == nullptr) return;
  const std::string_view v(forced);
  if (v.empty() || v == "auto" || v == "sse2") return;
  throw InputError("environment variable XEFG_SIMD = '" + std::string(v) +
                   "' is not one of '', 'auto', 'sse2' (sse2 forces the baseline kernels; unset or auto: the "
                   "widest the CPU has)");
}

bool wide() {
  return wide_setting().load(std::memory_order_relaxed);
}

bool use_wide(bool on) {
  return wide_setting().exchange(on && cpu_has_wide());
}

}  // namespace xefg::simd
