// The calibration check of an error estimate in the tests: the effectivity index (estimate /
// true error) of each of the last `count` adaptive cycles within [lo, hi] (the band for
// the linear bases is [0.7, 1.5]).
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

namespace xefg::test {

inline void expect_effectivity_within(const std::vector<double>& effectivity, double lo = 0.7, double hi = 1.5,
                                      std::size_t count = 3) {
  ASSERT_GE(effectivity.size(), count);
  for (std::size_t k = effectivity.size() - count; k < effectivity.size(); ++k) {
    EXPECT_GE(effectivity[k], lo) << "cycle " << k;
    EXPECT_LE(effectivity[k], hi) << "cycle " << k;
  }
}

}  // namespace xefg::test
