// Tests of sim/sensors/rng: reference values, reproducibility, stream independence and the
// normal deviates' statistics.

#include "sim/sensors/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hyperdog::sim {
namespace {

constexpr int kSamples = 100000;

TEST(Rng, Splitmix64MatchesTheReferenceOutput) {
  uint64_t state = 0;
  EXPECT_EQ(splitmix64_next(state), 0xE220A8397B1DCDAFull);  // published first output for seed 0
}

// xoshiro256** from state {1, 2, 3, 4}, by hand: rotl(2 * 5, 7) * 9 = 1280 * 9 = 11520; after
// one update s[1] = 2 ^ (3 ^ 1) = 0, so the second output is rotl(0, 7) * 9 = 0.
TEST(Rng, Xoshiro256StarStarMatchesHandComputation) {
  RngStream r;
  r.s = {1, 2, 3, 4};
  EXPECT_EQ(rng_next_u64(r), 11520u);
  EXPECT_EQ(rng_next_u64(r), 0u);
}

TEST(Rng, SameSeedAndComponentGiveTheSameStream) {
  RngStream a = make_rng_stream(42, component_id("imu"));
  RngStream b = make_rng_stream(42, component_id("imu"));
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(rng_normal(a), rng_normal(b));
}

TEST(Rng, DifferentComponentsOrSeedsGiveDifferentStreams) {
  const uint64_t ids[] = {component_id("imu"), component_id("servo_pot", 0), component_id("servo_pot", 1),
                          component_id("servo_current", 0)};
  for (const uint64_t a : ids) {
    for (const uint64_t b : ids) {
      if (a == b) continue;
      RngStream ra = make_rng_stream(7, a);
      RngStream rb = make_rng_stream(7, b);
      int equal = 0;
      for (int i = 0; i < 100; ++i) equal += rng_next_u64(ra) == rng_next_u64(rb);
      EXPECT_EQ(equal, 0);
    }
  }
  RngStream s1 = make_rng_stream(1, ids[0]);
  RngStream s2 = make_rng_stream(2, ids[0]);
  EXPECT_NE(rng_next_u64(s1), rng_next_u64(s2));
  // Swapping seed and id does not alias
  RngStream x = make_rng_stream(3, 5);
  RngStream y = make_rng_stream(5, 3);
  EXPECT_NE(rng_next_u64(x), rng_next_u64(y));
}

TEST(Rng, UniformIsInUnitIntervalWithMeanOneHalf) {
  RngStream r = make_rng_stream(1, 1);
  double sum = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double u = rng_uniform(r);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / kSamples, 0.5, 4 * std::sqrt(1.0 / 12.0 / kSamples));
}

// Mean within 4 standard errors (4 / sqrt(1e5) = 0.0126), stddev within 1.5 %, and the
// share within one sigma 0.6827 within 4 standard errors of a proportion.
TEST(Rng, NormalDeviatesHaveUnitStatistics) {
  RngStream r = make_rng_stream(2024, component_id("stats"));
  double sum = 0, sum_sq = 0;
  int within_one = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double x = rng_normal(r);
    sum += x;
    sum_sq += x * x;
    within_one += std::abs(x) < 1.0;
  }
  const double mean = sum / kSamples;
  EXPECT_NEAR(mean, 0.0, 4.0 / std::sqrt(kSamples));
  EXPECT_NEAR(std::sqrt(sum_sq / kSamples - mean * mean), 1.0, 0.015);
  EXPECT_NEAR(within_one / double(kSamples), 0.6827, 4 * std::sqrt(0.6827 * 0.3173 / kSamples));
}

}  // namespace
}  // namespace hyperdog::sim
