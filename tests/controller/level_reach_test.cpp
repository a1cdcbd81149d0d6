// Reach-aware levelling: the correction is cut where a leg would leave its workspace, and
// the legs' IK (an independent check of the reach) is then unclamped.
#include "hyperdog/controller/level_reach.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hyperdog/controller/ik.hpp"
#include "test_driver.hpp"
#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

constexpr float kDeg = 0.017453292f;

// Whether every paw target of `pose` (gait offsets `gait`) is inside the IK's workspace.
bool ik_reaches(const ControllerParams& p, const BodyPose& pose, const GaitOutput& gait) {
  std::array<Vec3f, kNumLegs> t{};
  body_paw_targets(p, pose, gait, t);
  for (int i = 0; i < kNumLegs; ++i)
    if (leg_ik(p.leg[i], &p.joint_limit[3 * i], t[i]).clamped) return false;
  return true;
}

TEST(LevelReach, StandingPoseHasMarginAndSmallCorrectionsPass) {
  const ControllerParams p = test::model_params();
  const BodyPose pose{0.20f, 0, 0, 0, 0, 0};
  const GaitOutput gait{};
  EXPECT_GT(reach_margin_m(p, pose, gait, ReachEnvelope{}), p.feedback.level_reach_margin_m);
  EXPECT_EQ(level_reach_scale(p, pose, 0.0f, 3 * kDeg, gait, ReachEnvelope{}), 1.0f);
}

TEST(LevelReach, LargeCorrectionIsCutToTheReach) {
  const ControllerParams p = test::model_params();
  const BodyPose pose{0.22f, 0, 0, 0, 0, 0};
  const GaitOutput gait{};
  ReachEnvelope env;
  env.walking = true;
  env.half_stride_x_m = 0.05f;
  env.lift_m = 0.05f;
  const float pitch_c = 30 * kDeg;
  // Uncut, the front legs cannot reach: the IK clamps.
  BodyPose full = pose;
  full.pitch_rad += pitch_c;
  EXPECT_FALSE(ik_reaches(p, full, gait));
  const float s = level_reach_scale(p, pose, 0.0f, pitch_c, gait, env);
  EXPECT_GT(s, 0.1f);
  EXPECT_LT(s, 1.0f);
  BodyPose cut = pose;
  cut.pitch_rad += s * pitch_c;
  EXPECT_GE(reach_margin_m(p, cut, gait, env), p.feedback.level_reach_margin_m - 1e-4f);
  // Every point of the stride envelope is inside the IK's workspace.
  for (float dx : {-0.05f, 0.0f, 0.05f}) {
    GaitOutput g = gait;
    for (auto& o : g.paw_offset_m) o = {dx, 0.0f, 0.0f};
    EXPECT_TRUE(ik_reaches(p, cut, g)) << dx;
  }
}

TEST(LevelReach, LinkLostHeightKeepsTheReachWithTheBodyLevel) {
  const ControllerParams p = test::model_params();
  const GaitOutput gait{};
  const float low = p.failsafe.link_lost_height_m;
  const BodyPose pose{low, 0, 0, 0, 0, 0};
  // Level ground: the documented height.
  EXPECT_EQ(level_reach_height_m(p, pose, low, p.teleop.height_max_m, 0.0f, 0.0f, gait), low);
  // A slope to level out: a height within the range at which the levelled pose keeps the margin
  // (or loses at most the slack where the level pose is already short of it).
  for (float pitch_deg : {-10.0f, 10.0f, -20.0f}) {
    const float h = level_reach_height_m(p, pose, low, p.teleop.height_max_m, 0.0f, pitch_deg * kDeg, gait);
    ASSERT_GE(h, low);
    ASSERT_LE(h, p.teleop.height_max_m);
    const BodyPose flat{h, 0, 0, 0, 0, 0}, levelled{h, 0, pitch_deg * kDeg, 0, 0, 0};
    const float m0 = reach_margin_m(p, flat, gait, ReachEnvelope{});
    const float need =
        m0 >= p.feedback.level_reach_margin_m ? p.feedback.level_reach_margin_m : m0 - p.feedback.level_reach_slack_m;
    EXPECT_GE(reach_margin_m(p, levelled, gait, ReachEnvelope{}), need - 1e-6f) << pitch_deg;
  }
  // Steeper than the legs can level at the lowest height: the body is raised.
  EXPECT_GT(level_reach_height_m(p, pose, low, p.teleop.height_max_m, 0.0f, -20 * kDeg, gait), low);
}

// Paws on the ground plane z = -h - tan(pitch) x + tan(roll) y (gravity frame), seen from a
// body with IMU attitude (roll_b, pitch_b): p_body = (Ry(pitch_b) Rx(roll_b))^T p.
std::array<Vec3f, kNumLegs> paws_on_plane(float pitch, float roll, float roll_b, float pitch_b) {
  const std::array<std::array<float, 2>, kNumLegs> xy = {{{0.2f, -0.1f}, {0.2f, 0.1f}, {-0.2f, -0.1f}, {-0.2f, 0.1f}}};
  std::array<Vec3f, kNumLegs> out{};
  const float cr = std::cos(roll_b), sr = std::sin(roll_b), cp = std::cos(pitch_b), sp = std::sin(pitch_b);
  for (int i = 0; i < kNumLegs; ++i) {
    const float x = xy[i][0], y = xy[i][1], z = -0.2f - std::tan(pitch) * x + std::tan(roll) * y;
    // Ry^T, then Rx^T.
    const float x1 = cp * x - sp * z, z1 = sp * x + cp * z;
    out[i] = {x1, cr * y + sr * z1, -sr * y + cr * z1};
  }
  return out;
}

TEST(LevelGround, TheTrotsDiagonalsInTurnGiveTheGroundsPitchAndRoll) {
  const ControllerParams p = test::model_params();
  GroundState g;
  const auto paws = paws_on_plane(20 * kDeg, -6 * kDeg, 3 * kDeg, -4 * kDeg);
  const std::array<bool, kNumLegs> diag_a = {true, false, false, true}, diag_b = {false, true, true, false};
  for (int k = 0; k < 3000; ++k) {
    ground_step(p.feedback, g, paws, (k / 300) % 2 == 0 ? diag_a : diag_b, 3 * kDeg, -4 * kDeg, 0.001f);
  }
  ASSERT_TRUE(g.valid);
  EXPECT_NEAR(ground_pitch_rad(g), 20 * kDeg, 0.2f * kDeg);
  EXPECT_NEAR(ground_roll_rad(g), -6 * kDeg, 0.2f * kDeg);
}

TEST(LevelGround, FewerThanTwoStancePawsHoldTheEstimate) {
  const ControllerParams p = test::model_params();
  GroundState g;
  const auto paws = paws_on_plane(15 * kDeg, 0, 0, 0);
  ground_step(p.feedback, g, paws, {true, false, false, false}, 0, 0, 0.001f);
  EXPECT_FALSE(g.valid);
  EXPECT_EQ(g.tan_pitch, 0.0f);
  for (int k = 0; k < 1000; ++k) ground_step(p.feedback, g, paws, {true, true, true, true}, 0, 0, 0.001f);
  const float held = g.tan_pitch;
  EXPECT_NEAR(ground_pitch_rad(g), 15 * kDeg, 0.1f * kDeg);
  ground_step(p.feedback, g, paws_on_plane(0, 0, 0, 0), {false, false, true, false}, 0, 0, 0.001f);
  EXPECT_EQ(g.tan_pitch, held);
}

TEST(LevelGround, TheCorrectionStaysWithinTheMarginOfTheGrounds) {
  ControllerParams p = test::model_params();
  GroundState g;
  g.tan_pitch = std::tan(15 * kDeg);  // both above level_ground_full_slope_rad (12 deg)
  g.tan_roll = std::tan(-13 * kDeg);
  g.valid = true;
  AttitudeState a{0.0f, -20 * kDeg};  // wound up for a steeper descent
  p.feedback.level_ground_margin_rad = 0.0f;
  ground_window(p.feedback, g, a);
  EXPECT_NEAR(a.pitch_correction_rad, -15 * kDeg, 1e-5f);
  EXPECT_NEAR(a.roll_correction_rad, 13 * kDeg, 1e-5f);
  p.feedback.level_ground_margin_rad = 2 * kDeg;
  a = AttitudeState{0.0f, -20 * kDeg};
  ground_window(p.feedback, g, a);
  EXPECT_NEAR(a.pitch_correction_rad, -17 * kDeg, 1e-5f);
  EXPECT_NEAR(a.roll_correction_rad, 11 * kDeg, 1e-5f);
  // A slope below level_ground_min_slope_rad leaves the integrator the gentle-ground margin.
  g.tan_roll = std::tan(2 * kDeg);
  a.roll_correction_rad = -1 * kDeg;
  ground_window(p.feedback, g, a);
  EXPECT_EQ(a.roll_correction_rad, -1 * kDeg);
  a.roll_correction_rad = 6 * kDeg;
  ground_window(p.feedback, g, a);
  EXPECT_NEAR(a.roll_correction_rad, -2 * kDeg + p.feedback.level_ground_gentle_margin_rad, 1e-5f);
  // Never beyond the largest correction.
  g.tan_pitch = std::tan(35 * kDeg);
  ground_window(p.feedback, g, a);
  EXPECT_NEAR(a.pitch_correction_rad, -p.feedback.attitude_max_correction_rad, 1e-6f);
}

TEST(LevelGround, OnADescentTheBodyMovesBackUphillOverItsPaws) {
  ControllerParams p = test::model_params();
  GroundState g;
  g.tan_pitch = std::tan(20 * kDeg);  // falls away ahead
  g.tan_roll = std::tan(15 * kDeg);   // left side up
  BodyPose pose{0.22f, 0, 0, 0, 0.01f, 0};
  ground_shift(p.feedback, g, pose);
  EXPECT_NEAR(pose.slant_x_m, 0.01f - p.feedback.level_ground_shift * 0.22f * std::tan(20 * kDeg), 1e-6f);
  EXPECT_NEAR(pose.slant_y_m, p.feedback.level_ground_shift * 0.22f * std::tan(15 * kDeg), 1e-6f);
  // Between the min and the full slope the shift grows in with the slope's weight.
  g.tan_roll = std::tan(9.5f * kDeg);
  BodyPose gentle{0.22f, 0, 0, 0, 0, 0};
  ground_shift(p.feedback, g, gentle);
  EXPECT_NEAR(gentle.slant_y_m, 0.5f * p.feedback.level_ground_shift * 0.22f * std::tan(9.5f * kDeg), 1e-5f);
  EXPECT_LT(pose.slant_x_m, 0.0f);
  // On a climb the body is not moved forward.
  g.tan_pitch = -std::tan(20 * kDeg);
  BodyPose climb{0.22f, 0, 0, 0, 0.01f, 0};
  ground_shift(p.feedback, g, climb);
  EXPECT_EQ(climb.slant_x_m, 0.01f);
}

TEST(LevelGround, TheWeightGrowsFromTheMinToTheFullSlope) {
  const ControllerParams p = test::model_params();
  const FeedbackParams& f = p.feedback;
  ASSERT_NEAR(f.level_ground_min_slope_rad, 7 * kDeg, 1e-6f);
  ASSERT_NEAR(f.level_ground_full_slope_rad, 12 * kDeg, 1e-6f);
  EXPECT_EQ(ground_weight(f, 0.0f), 0.0f);
  EXPECT_EQ(ground_weight(f, -6 * kDeg), 0.0f);
  EXPECT_NEAR(ground_weight(f, 9.5f * kDeg), 0.5f, 1e-4f);
  EXPECT_NEAR(ground_weight(f, -9.5f * kDeg), 0.5f, 1e-4f);
  EXPECT_EQ(ground_weight(f, 13 * kDeg), 1.0f);
  // A full slope not above the min slope: a step at the min slope.
  FeedbackParams step = f;
  step.level_ground_full_slope_rad = step.level_ground_min_slope_rad;
  EXPECT_EQ(ground_weight(step, 6.9f * kDeg), 0.0f);
  EXPECT_EQ(ground_weight(step, 7.1f * kDeg), 1.0f);
}

// Where a 20 deg descent ends (the estimate falling to 0 over half a second) the window hands
// the correction back gradually: it follows the slope down, never jumps, and ends within the
// gentle-ground margin of level. A hard hand-over (the full slope at the min slope, no margin
// on gentle ground) lets go of it at the min slope and leaves it there.
TEST(LevelGround, WhereTheSlopeEndsTheCorrectionIsHandedBackGradually) {
  const auto ramp_foot = [](const FeedbackParams& f, float* largest_jump_rad) {
    GroundState g;
    g.valid = true;
    AttitudeState a{0.0f, -20 * kDeg};
    *largest_jump_rad = 0.0f;
    for (int k = 0; k <= 500; ++k) {
      g.tan_pitch = std::tan(20 * kDeg * (1.0f - k / 500.0f));
      const float before = a.pitch_correction_rad;
      a.pitch_correction_rad -= 0.2f * kDeg;  // the integrator, pushing for more nose-up
      ground_window(f, g, a);
      *largest_jump_rad = std::fmax(*largest_jump_rad, std::fabs(a.pitch_correction_rad - before));
    }
    return a.pitch_correction_rad;
  };
  const ControllerParams p = test::model_params();
  float jump = 0.0f;
  const float gradual = ramp_foot(p.feedback, &jump);
  EXPECT_NEAR(gradual, -p.feedback.level_ground_gentle_margin_rad, 1e-5f);
  EXPECT_LT(jump, 0.25f * kDeg);  // the integrator's push; the slope falls 0.04 deg a step
  FeedbackParams hard = p.feedback;
  hard.level_ground_full_slope_rad = hard.level_ground_min_slope_rad;
  hard.level_ground_gentle_margin_rad = 0.7854f;  // never binds: the integrator alone
  const float released = ramp_foot(hard, &jump);
  EXPECT_LT(released, -15 * kDeg) << "released at 7 deg, the integrator winds it up";
}

// Climbing swings: eased to at least climb_ease above their slope on a climb; the configured
// ease on gentler ground, on a descent, without an estimate or with climb_ease 0; a larger
// configured ease is kept.
TEST(LevelReach, ClimbingSwingsAreEasedAboveTheirSlope) {
  ControllerParams p = test::model_params();
  GroundState g;
  g.valid = true;
  const auto climb = [&](float deg) { g.tan_pitch = std::tan(-deg * kDeg); };
  p.gait.swing_ease = 0.0f;
  climb(3.0f);
  EXPECT_EQ(climb_swing_ease(p.gait, g), 0.0f);
  climb(5.0f);
  EXPECT_EQ(climb_swing_ease(p.gait, g), p.gait.climb_ease);
  EXPECT_EQ(p.gait.climb_ease, 1.0f);
  climb(-20.0f);  // a descent
  EXPECT_EQ(climb_swing_ease(p.gait, g), 0.0f);
  climb(20.0f);
  g.valid = false;
  EXPECT_EQ(climb_swing_ease(p.gait, g), 0.0f);
  g.valid = true;
  p.gait.climb_ease = 0.3f;
  p.gait.swing_ease = 0.5f;
  EXPECT_EQ(climb_swing_ease(p.gait, g), 0.5f) << "a larger configured ease is kept";
  p.gait.swing_ease = 0.0f;
  EXPECT_EQ(climb_swing_ease(p.gait, g), 0.3f);
  p.gait.climb_ease = 0.0f;
  EXPECT_EQ(climb_swing_ease(p.gait, g), 0.0f) << "climb_ease 0: off";
}

// A trot driven for 1 s with its ground estimate held (IMU unusable) at `climb_deg`: the
// largest ease a swing started with, and the servo commands of the last step.
struct ClimbRun {
  float max_ease = 0.0f;
  std::array<float, kNumJoints> servo_rad{};
  bool matched = false;
  bool landed_early = false;  // a swing ended at a contact
};
// `contact`: every paw's contact estimate held on (a swing meets the ground early).
ClimbRun climb_trot(const ControllerParams& p, float climb_deg, bool climbing, bool contact = false) {
  test::Driver d(p);
  d.start_walking(kButtonB);
  d.pad.axes[kAxisRightY] = 0.4f;
  d.state.ground.valid = true;
  d.state.ground.tan_pitch = std::tan(-climb_deg * kDeg);
  d.state.climbing = climbing;
  d.echo_sensors = false;
  ClimbRun r;
  for (int i = 0; i < 1000; ++i) {
    d.in.sensors.servo_angle_rad = d.out.servo_angle_rad;
    d.in.sensors.imu.valid = false;
    if (contact) d.state.contact.contact = {true, true, true, true};
    d.step_once();
    for (const GaitLegState& l : d.state.gait.leg) {
      r.max_ease = std::fmax(r.max_ease, l.in_swing ? l.ease : 0.0f);
      r.landed_early = r.landed_early || l.landed_early;
    }
  }
  r.servo_rad = d.out.servo_angle_rad;
  r.matched = d.state.gait.leg[0].matched;
  return r;
}

// Through the controller: on a 6 deg climb (below the matched touchdowns' 12 deg) the linear
// swings are eased; on the flat, or with climb_ease 0, they stay linear.
TEST(LevelReach, ATrotOnAGentleClimbEasesItsSwings) {
  ControllerParams p = test::model_params();
  p.gait.trot_matching = false;  // the classic trot's linear touchdowns, not its default matched ones
  EXPECT_EQ(climb_trot(p, 6.0f, false).max_ease, 1.0f);
  EXPECT_EQ(climb_trot(p, 0.0f, false).max_ease, 0.0f);
  p.gait.climb_ease = 0.0f;
  EXPECT_EQ(climb_trot(p, 6.0f, false).max_ease, 0.0f);
}

// Through the controller: while the climbing touchdowns act, the servo commands carry the
// stance legs' deflection (they differ from the same run with climb_compliance off); on the
// flat the switch changes nothing.
TEST(LevelReach, ClimbingTouchdownsCompensateTheServosCompliance) {
  ControllerParams on = test::model_params();
  ControllerParams off = on;
  off.gait.climb_compliance = false;
  const ClimbRun a = climb_trot(on, 20.0f, true), b = climb_trot(off, 20.0f, true);
  ASSERT_TRUE(a.matched);
  float largest_rad = 0.0f;
  for (int c = 0; c < kNumJoints; ++c) largest_rad = std::fmax(largest_rad, std::fabs(a.servo_rad[c] - b.servo_rad[c]));
  EXPECT_GT(largest_rad, 1e-3f) << "the stance legs' deflection is added";
  const ClimbRun flat_a = climb_trot(on, 0.0f, false), flat_b = climb_trot(off, 0.0f, false);
  EXPECT_EQ(flat_a.servo_rad, flat_b.servo_rad);
}

// Through the controller: while the climbing touchdowns act, a contact in a swing's descent
// ends the swing there; with climb_touchdown_from_contact off (and touchdown_from_contact off,
// the default) the swings run to their end.
TEST(LevelReach, ClimbingTouchdownsEndASwingAtItsContact) {
  ControllerParams p = test::model_params();
  ASSERT_FALSE(p.gait.touchdown_from_contact);
  EXPECT_TRUE(climb_trot(p, 20.0f, true, true).landed_early);
  EXPECT_FALSE(climb_trot(p, 0.0f, false, true).landed_early) << "not climbing: linear swings";
  p.gait.climb_touchdown_from_contact = false;
  EXPECT_FALSE(climb_trot(p, 20.0f, true, true).landed_early);
}

}  // namespace
}  // namespace hyperdog::controller
