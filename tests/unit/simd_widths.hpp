// Runs a test body once per SIMD width this CPU can run: 2 lanes (the SSE2 baseline) and 4
// lanes where it has AVX2 + FMA (see framework/core/simd.hpp); restores the setting after.
#pragma once

#include <gtest/gtest.h>

#include <iostream>

#include "framework/core/simd.hpp"

namespace xefg {

template <class F>
void for_each_simd_width(F&& body) {
  struct Restore {  // the initial setting, also when the body throws
    bool initial = simd::wide();
    ~Restore() { simd::use_wide(initial); }
  } restore;
  for (const bool wide : {false, true}) {
    simd::use_wide(wide);
    if (simd::wide() != wide) {
      std::cout << "[ NOTE ] no AVX2 + FMA on this CPU: the 4-lane kernels are not tested here\n";
      continue;
    }
    SCOPED_TRACE(wide ? "SIMD: 4 lanes" : "SIMD: 2 lanes");
    body();
  }
}

}  // namespace xefg
