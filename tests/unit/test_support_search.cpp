// SupportSearch (meshfree/search): on a graded node set whose radii span four decades, every
// query visits each node at most once and every node whose box support meets the query box
// (brute force, the oracle); radii within a factor 2 of each other make one level.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "meshfree/search/support_search.hpp"

namespace xefg {
namespace {

TEST(SupportSearch, GradedRadiiFindEverySupportMeetingTheBoxOnce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec<2>> nodes;
  std::vector<double> radius;
  for (int i = 0; i < 3000; ++i) {
    // Nodes crowd the origin, radii proportional to the distance (an adaptive corner).
    const double r = std::pow(10.0, -4.0 * unit(rng)), t = 2.0 * std::acos(-1.0) * unit(rng);
    nodes.emplace_back(r * std::cos(t), r * std::sin(t));
    radius.push_back(0.3 * r + 1e-5);
  }
  const SupportSearch<2> search(nodes, radius);
  EXPECT_GT(search.n_levels(), 8U);
  std::vector<int> visits(nodes.size());
  for (int q = 0; q < 200; ++q) {
    const double s = std::pow(10.0, -4.0 * unit(rng));
    const Vec<2> lo(s * (2.0 * unit(rng) - 1.0), s * (2.0 * unit(rng) - 1.0));
    const Vec<2> hi = lo + Vec<2>::Constant(0.1 * s);
    std::fill(visits.begin(), visits.end(), 0);
    search.for_each_near_box(lo, hi, [&](Index I) { ++visits[static_cast<std::size_t>(I)]; });
    for (std::size_t I = 0; I < nodes.size(); ++I) {
      EXPECT_LE(visits[I], 1);
      const Vec<2> gap = (lo - nodes[I]).cwiseMax(nodes[I] - hi).cwiseMax(0.0);
      if ((gap.array() <= radius[I]).all()) {
        EXPECT_EQ(visits[I], 1) << "query " << q << ", node " << I;
      }
    }
  }
  const SupportSearch<2> uniform(nodes, std::vector<double>(nodes.size(), 0.1));
  EXPECT_EQ(uniform.n_levels(), 1U);
}

}  // namespace
}  // namespace xefg
