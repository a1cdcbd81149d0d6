// Roll foot placement: the sideways landing offset against the IMU's roll rate, checked
// against hand computations of its law (deadband, bound, filter), and that it places nothing
// while switched off, outside a trot or without a usable IMU. In the gait: a linear swing
// lands at its target moved by the placement, also when the placement changes mid-swing,
// and the stance starts where it landed; a matched swing lands as planned.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hyperdog/controller/gait.hpp"
#include "hyperdog/controller/placement.hpp"
#include "test_driver.hpp"
#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

PlacementParams on_params() {
  PlacementParams p;
  p.enabled = true;
  p.time_s = 0.03f;
  p.filter_s = 0.0f;  // unfiltered unless a test sets one
  p.deadband_radps = 0.3f;
  p.max_m = 0.01f;
  return p;
}

PlacementInput trotting(float gyro_x_radps) {
  PlacementInput in;
  in.trotting = true;
  in.imu_usable = true;
  in.gyro_x_radps = gyro_x_radps;
  in.height_m = 0.25f;
  in.dt_s = 0.001f;
  return in;
}

// Rolling right (positive roll rate) lands the swings to the right (negative y), by the roll
// rate beyond the deadband times height and placement time, up to the bound.
TEST(Placement, TheSwingsLandTowardTheSideTheBodyRollsTo) {
  const PlacementParams p = on_params();
  PlacementState s;
  EXPECT_EQ(placement_step(p, s, trotting(0.25f)), 0.0f);
  EXPECT_EQ(placement_step(p, s, trotting(-0.3f)), 0.0f);
  EXPECT_NEAR(placement_step(p, s, trotting(1.0f)), -0.03f * 0.25f * 0.7f, 1e-7f);
  EXPECT_NEAR(placement_step(p, s, trotting(-1.0f)), 0.03f * 0.25f * 0.7f, 1e-7f);
  EXPECT_EQ(placement_step(p, s, trotting(5.0f)), -p.max_m);
  EXPECT_EQ(placement_step(p, s, trotting(-5.0f)), p.max_m);
}

// The roll rate is low-passed: a step of it reaches 1 - 1/e of its size after filter_s.
TEST(Placement, TheRollRateIsLowPassed) {
  PlacementParams p = on_params();
  p.filter_s = 0.01f;
  p.deadband_radps = 0.0f;
  p.max_m = 1.0f;
  PlacementState s;
  float y_m = 0.0f;
  for (int i = 0; i < 10; ++i) y_m = placement_step(p, s, trotting(2.0f));
  const float full_m = -0.03f * 0.25f * 2.0f;
  EXPECT_NEAR(y_m / full_m, 1.0f - std::pow(0.9f, 10.0f), 1e-5f);
  EXPECT_GT(y_m / full_m, 0.6f);
  EXPECT_LT(y_m / full_m, 0.7f);
}

// Nothing is placed switched off, outside a trot or without a usable IMU; the filter runs
// outside a trot, and without the IMU it decays to 0 (the placement goes back over the filter
// time, not in one step).
TEST(Placement, NothingIsPlacedOffOutsideATrotOrWithoutTheImu) {
  PlacementParams p = on_params();
  PlacementState s;
  PlacementInput in = trotting(2.0f);
  in.trotting = false;
  EXPECT_EQ(placement_step(p, s, in), 0.0f);
  EXPECT_EQ(s.roll_rate_radps, 2.0f);
  in = trotting(2.0f);
  in.imu_usable = false;
  EXPECT_EQ(placement_step(p, s, in), 0.0f);
  EXPECT_EQ(s.roll_rate_radps, 0.0f);
  p.filter_s = 0.01f;
  p.deadband_radps = 0.0f;
  p.max_m = 1.0f;
  for (int i = 0; i < 100; ++i) placement_step(p, s, trotting(2.0f));
  const float before_m = placement_step(p, s, trotting(2.0f));
  const float first_m = placement_step(p, s, in);
  EXPECT_NEAR(first_m, 0.9f * before_m, 1e-6f);
  for (int i = 0; i < 100; ++i) placement_step(p, s, in);
  EXPECT_NEAR(placement_step(p, s, in), 0.0f, 1e-6f);
  p.enabled = false;
  EXPECT_EQ(placement_step(p, s, trotting(2.0f)), 0.0f);
  EXPECT_EQ(s.roll_rate_radps, 0.0f);
}

// Runs a trot (B) at 40 % stick through the gait alone, with `placement_y_m` from `at` (time
// since the start [us] -> placement), until leg FR's second full swing has landed; returns FR's
// paw y at its first stance step, the placement then, how far its path moves in one step at
// most and whether the stance starts where the swing ended.
struct Landing {
  float y_m = 0;
  float placement_m = 0;
  float max_jump_m = 0;
  bool stance_starts_there = false;
};
template <typename F>
Landing land_fr(const GaitParams& p, F at) {
  GaitState s;
  gait_init(s);
  GaitCommand c;
  c.walk = true;
  c.gait_type = GaitType::kTrot;
  c.step_x_m = 0.1f;
  c.swing_height_m = 0.05f;
  const std::array<std::array<float, 2>, kNumLegs> neutral{
      {{0.2f, -0.1f}, {0.2f, 0.1f}, {-0.2f, -0.1f}, {-0.2f, 0.1f}}};
  GaitOutput out;
  Landing l;
  int swings = 0;
  bool was_swing = false;
  Vec3f prev{};
  for (uint64_t t = 0; t < 5000000; t += 1000) {
    c.placement_y_m = at(t);
    gait_step(p, s, c, neutral, t, out);
    const Vec3f& o = out.paw_offset_m[kLegFR];
    if (t > 0) l.max_jump_m = std::max(l.max_jump_m, std::fabs(o[1] - prev[1]));
    if (was_swing && !out.in_swing[kLegFR] && ++swings == 2) {
      l.y_m = o[1];
      l.placement_m = c.placement_y_m;
      l.stance_starts_there = std::fabs(o[1] - prev[1]) < 1e-4f;
      return l;
    }
    was_swing = out.in_swing[kLegFR];
    prev = o;
  }
  return l;
}

TEST(Placement, ALinearSwingLandsAtItsTargetMovedByThePlacement) {
  GaitParams p = test::model_params().gait;
  const Landing plain = land_fr(p, [](uint64_t) { return 0.0f; });
  const Landing placed = land_fr(p, [](uint64_t) { return -0.01f; });
  EXPECT_NEAR(placed.y_m - plain.y_m, -0.01f, 1e-5f);
  EXPECT_TRUE(placed.stance_starts_there);
  // A placement that changes during the swing (here a ramp) moves the landing point with it,
  // the paw's path moving on smoothly (at most 1 mm a step: the plain swing's own largest).
  const Landing moving = land_fr(p, [](uint64_t t) { return 0.005f * std::min(1.0f, static_cast<float>(t) * 5e-7f); });
  EXPECT_GT(moving.placement_m, 0.002f);
  EXPECT_LT(moving.placement_m, 0.004f);
  EXPECT_NEAR(moving.y_m - plain.y_m, moving.placement_m, 1e-5f);
  EXPECT_LT(moving.max_jump_m, std::max(plain.max_jump_m, 1e-3f));
  // A matched swing lands as planned.
  p.touchdown_matching = true;
  const Landing matched_plain = land_fr(p, [](uint64_t) { return 0.0f; });
  const Landing matched_placed = land_fr(p, [](uint64_t) { return -0.01f; });
  EXPECT_EQ(matched_placed.y_m, matched_plain.y_m);
}

}  // namespace
}  // namespace hyperdog::controller
