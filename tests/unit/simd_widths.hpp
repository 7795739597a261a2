// Runs a test body once per SIMD width this CPU can run: 2 lanes (the SSE2 baseline) and 4
// lanes where it has AVX2 + FMA (see framework/core/simd.hpp); restores the setting after.
#pragma once

#include <gtest/gtest.h>

#include "framework/core/simd.hpp"

namespace xefg {

template <class F>
void for_each_simd_width(F&& body) {
  const bool initial = simd::wide();
  for (const bool wide : {false, true}) {
    simd::use_wide(wide);
    if (simd::wide() != wide) continue;  // no AVX2 + FMA here
    SCOPED_TRACE(wide ? "SIMD: 4 lanes" : "SIMD: 2 lanes");
    body();
  }
  simd::use_wide(initial);
}

}  // namespace xefg
