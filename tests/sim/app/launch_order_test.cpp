// The suite's launch order: the longest runs first, ties in the given order.

#include "sim/app/launch_order.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hyperdog::sim {
namespace {

using Order = std::vector<size_t>;

TEST(LongestFirst, FromTheLargestCostToTheSmallest) {
  // The bundled suite's shape: name order puts a 15 s run last.
  EXPECT_EQ(longest_first({4.0, 12.0, 9.0, 16.0, 15.0}), (Order{3, 4, 1, 2, 0}));
}

TEST(LongestFirst, EqualCostsKeepTheirOrder) {
  EXPECT_EQ(longest_first({10.0, 10.0, 12.0, 10.0, 12.0}), (Order{2, 4, 0, 1, 3}));
}

TEST(LongestFirst, EmptyAndSingle) {
  EXPECT_EQ(longest_first({}), Order{});
  EXPECT_EQ(longest_first({3.0}), Order{0});
}

TEST(LongestFirst, InfinityFirstNanAsZero) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  EXPECT_EQ(longest_first({1.0, nan, inf, 0.0, 2.0}), (Order{2, 4, 0, 1, 3}));
}

// Two jobs over the bundled suite's durations [s]: longest first ends half a second of simulated
// time from the ideal half; name order (the 15 s walk last) 2.5 s from it.
double makespan(const std::vector<double>& cost, const Order& order, int jobs) {
  std::vector<double> busy(static_cast<size_t>(jobs), 0.0);
  for (size_t i : order) *std::min_element(busy.begin(), busy.end()) += cost[i];
  return *std::max_element(busy.begin(), busy.end());
}

TEST(LongestFirst, BalancesTwoJobsOverTheBundledDurations) {
  // attitude_sweep .. walk_forward, in name order.
  const std::vector<double> s = {12, 4,  9, 10, 10, 5,  10, 6,  10, 10, 12, 12,
                                 12, 12, 6, 12, 16, 10, 10, 10, 10, 10, 10, 15};
  Order names(s.size());
  for (size_t i = 0; i < s.size(); ++i) names[i] = i;
  const double half = 243.0 / 2;
  EXPECT_LE(makespan(s, longest_first(s), 2), half + 0.5);
  EXPECT_GE(makespan(s, names, 2), half + 2.5);
}

}  // namespace
}  // namespace hyperdog::sim
