// The IMU plausibility check, the reach-aware and the ground-following levelling, the eased swing, the climbing
// touchdowns and swings, through their bundled scenarios:
// with the feature switched off (a controller parameter set to false), the expectation that
// watches it fails.

#include <gtest/gtest.h>

#include "sim/run/runner.hpp"
#include "tests/common/scenario_variant.hpp"

namespace hyperdog::sim {
namespace {

using test::failed;

// The bundled scenario with one boolean controller parameter set to false, run to the end.
RunResult run_with_param_off(const std::string& name, const std::string& param) {
  return test::run_bundled_with(name, {{"params." + param, "false"}}, "off");
}

TEST(LevelScenarios, WithoutThePlausibilityCheckAStuckImuTiltsTheBody) {
  const RunResult r = run_with_param_off("imu_stuck_stand_30s", "imu_check.enabled");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "max_tilt")) << "levelling on a frozen reading winds the body over";
  EXPECT_TRUE(failed(r, "frozen_imu_found"));
}

TEST(LevelScenarios, WithoutThePlausibilityCheckASaturatedImuDropsTheRobot) {
  const RunResult r = run_with_param_off("imu_saturated_stand", "imu_check.enabled");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "still_standing")) << "the railed attitude reads as a fall: servos off";
}

TEST(LevelScenarios, WithoutThePlausibilityCheckADriftingImuTiltsTheBody) {
  const RunResult r = run_with_param_off("imu_drift_stand", "imu_check.enabled");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "max_tilt"));
}

TEST(LevelScenarios, WithoutTheReachLimitTheLevelledClimbIsSlow) {
  const RunResult r = run_with_param_off("slope_level_15_up", "feedback.level_reach_enabled");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "speed"));
}

TEST(LevelScenarios, WithoutTheReachLimitLinkLossLeavesTheBodyPitched) {
  const RunResult r = run_with_param_off("link_loss_slope_10", "feedback.level_reach_enabled");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "level_to_gravity"));
}

// The ground-following descents with linear landings (gait.descent_matching false): with the
// descending touchdowns they also pass without the ground-following (controller/README.md,
// "Descending touchdowns"), so its own effect shows with linear landings.
RunResult run_linear_descent_with(const std::string& name, const std::string& key, const std::string& value,
                                  const std::string& tag) {
  return test::run_bundled_with(name, {{"params.gait.descent_matching", "false"}, {"params." + key, value}}, tag);
}

TEST(LevelScenarios, WithoutGroundFollowingTheLoadedDescentPitchesOver) {
  const RunResult r =
      run_linear_descent_with("slope_level_20_down_2kg", "feedback.level_ground_enabled", "false", "off");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "no_fall")) << "the overloaded front knees give way on the ramp";
}

TEST(LevelScenarios, WithoutGroundFollowingTheDescentTiltsAtTheRampsFoot) {
  const RunResult r = run_linear_descent_with("slope_20_down", "feedback.level_ground_enabled", "false", "off");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "max_tilt")) << "the ramp's pose held on the flat: front knees stall, the body rolls";
}

TEST(LevelScenarios, WithAHardGroundHandOverTheDescentTiltsAtTheRampsFoot) {
  // The window let go at the min slope (full slope = min slope, no margin on gentle ground):
  // the released correction winds up again on the flat.
  const RunResult r = test::run_bundled_with("slope_20_down",
                                             {{"params.gait.descent_matching", "false"},
                                              {"params.feedback.level_ground_full_slope_rad", "0.12217305"},
                                              {"params.feedback.level_ground_gentle_margin_rad", "0.7854"}},
                                             "hard_hand_over");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "max_tilt"));
}

TEST(LevelScenarios, WithoutClimbingTouchdownsTheSteepClimbIsSlow) {
  // Linear swings land moving forward: each landing kicks the body down the 20 deg ramp and
  // the stance paws, pushing near the friction limit, slide back.
  const RunResult r = run_with_param_off("slope_level_20_up", "gait.climb_matching");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "speed"));
}

TEST(LevelScenarios, WithoutClimbingTouchdownsTheSlowerClimbFallsShortToo) {
  // The climbing swings alone keep this slower climb above its bound (0.84 of the command):
  // both off, the old linear landings.
  const RunResult r = test::run_bundled_with(
      "slope_level_18_up_slow", {{"params.gait.climb_matching", "false"}, {"params.gait.climb_ease", "0"}}, "off");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "speed"));
}

TEST(LevelScenarios, WithoutClimbingSwingsTheSteepClimbLosesTheRampsFoot) {
  // Below the matched touchdowns' 12 deg, at the ramp's foot, linear swings land moving forward
  // and strike the ramp: the body is pushed back and the rear paws slide on the flat. With the
  // velocity loop off: the file's loop lengthens the stride there and makes the loss up at its seed.
  const RunResult r = test::run_bundled_with(
      "slope_level_20_up", {{"params.gait.climb_ease", "0"}, {"params.velocity.enabled", "false"}}, "linear_swing");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "speed"));
}

TEST(LevelScenarios, WithoutClimbingComplianceTheLoadedClimbIsSlow) {
  // The loaded rear legs sag over each diagonal, the body pitches up and the rear swings meet
  // the ramp early: the stance paws slide back.
  const RunResult r = run_with_param_off("slope_level_20_up_2kg", "gait.climb_compliance");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "speed"));
}

TEST(LevelScenarios, WithoutTheEasedSwingTheStepsAreClimbedLateOrNotAtAll) {
  const RunResult r = test::run_bundled_with("steps_4cm", {{"params.gait.swing_ease", "0"}}, "linear_swing");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "climbed_without_stalling")) << "the front paws stub the first riser";
}

}  // namespace
}  // namespace hyperdog::sim
