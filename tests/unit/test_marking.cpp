// Marking (adaptivity/mark): Dörfler marks the fewest largest cells whose η² reaches θ Σ η²,
// the maximum strategy every cell with η ≥ θ max η, and θ outside (0, 1] is refused.
#include <gtest/gtest.h>

#include "adaptivity/mark/marking.hpp"
#include "framework/core/error.hpp"

namespace xefg {
namespace {

TEST(Marking, DorflerMarksTheFewestLargestCellsReachingTheFraction) {
  const std::vector<double> eta2{1.0, 8.0, 0.5, 4.0, 2.0};  // Σ = 15.5
  // θ = 0.5 needs 7.75: the largest cell (8) alone reaches it.
  EXPECT_EQ(mark_cells(eta2, Marking::Dorfler, 0.5), (std::vector<char>{0, 1, 0, 0, 0}));
  // θ = 0.8 needs 12.4: 8 + 4 = 12 is short, 8 + 4 + 2 = 14 reaches it.
  EXPECT_EQ(mark_cells(eta2, Marking::Dorfler, 0.8), (std::vector<char>{0, 1, 0, 1, 1}));
  EXPECT_EQ(mark_cells(eta2, Marking::Dorfler, 1.0), (std::vector<char>{1, 1, 1, 1, 1}));
}

TEST(Marking, MaximumMarksCellsNearTheLargestIndicator) {
  const std::vector<double> eta2{1.0, 16.0, 0.25, 9.0};                                 // η = 1, 4, 0.5, 3
  EXPECT_EQ(mark_cells(eta2, Marking::Maximum, 0.5), (std::vector<char>{0, 1, 0, 1}));  // η ≥ 2
}

TEST(Marking, ThetaOutsideTheUnitIntervalIsAnInputError) {
  const std::vector<double> eta2{1.0, 2.0};
  EXPECT_THROW(mark_cells(eta2, Marking::Dorfler, 0.0), InputError);
  EXPECT_THROW(mark_cells(eta2, Marking::Dorfler, 1.5), InputError);
  EXPECT_THROW(parse_marking("bulk"), InputError);
}

}  // namespace
}  // namespace xefg
