// Reach-aware levelling: the correction is cut where a leg would leave its workspace, and
// the legs' IK (an independent check of the reach) is then unclamped.
#include "hyperdog/controller/level_reach.hpp"

#include <gtest/gtest.h>

#include "hyperdog/controller/ik.hpp"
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

}  // namespace
}  // namespace hyperdog::controller
