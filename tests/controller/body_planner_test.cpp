// Body planner: neutral points, height, slant, body shift, and roll/pitch/yaw with the paws
// fixed (R = Rz Ry Rx), checked through IK + the independent FK.
#include "hyperdog/controller/body_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hyperdog/controller/ik.hpp"
#include "test_driver.hpp"
#include "test_kinematics.hpp"
#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

// Elementary rotations written out by hand (the oracle).
Eigen::Matrix3d rx(double a) {
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return m;
}
Eigen::Matrix3d ry(double a) {
  Eigen::Matrix3d m;
  m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return m;
}
Eigen::Matrix3d rz(double a) {
  Eigen::Matrix3d m;
  m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}

TEST(BodyPlanner, NeutralPawPoints) {
  const ControllerParams p = test::model_params();
  const std::array<Vec3f, kNumLegs> expected = {Vec3f{0.165f, -0.170f, -0.2f}, Vec3f{0.165f, 0.170f, -0.2f},
                                                Vec3f{-0.245f, -0.170f, -0.2f}, Vec3f{-0.245f, 0.170f, -0.2f}};
  for (int i = 0; i < kNumLegs; ++i) {
    const Vec3f n = neutral_paw_m(p, i, 0.2f);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(n[k], expected[i][k], 1e-6f);
  }
}

// Body rotated and shifted over fixed paws: FK(IK(target)) seen from the ground frame is
// the ground point again, for R = Rz(yaw) Ry(pitch) Rx(roll).
TEST(BodyPlanner, AttitudeAndSlantWithPawsFixed) {
  const ControllerParams p = test::model_params();
  const std::array<std::array<float, 6>, 5> poses = {std::array<float, 6>{0.21f, 0.15f, 0.05f, 0.1f, 0.0f, 0.0f},
                                                     std::array<float, 6>{0.20f, -0.2f, 0.05f, -0.15f, -0.03f, -0.02f},
                                                     std::array<float, 6>{0.22f, 0.0f, 0.06f, 0.0f, 0.02f, 0.0f},
                                                     std::array<float, 6>{0.21f, 0.1f, -0.05f, 0.12f, 0.0f, 0.03f},
                                                     std::array<float, 6>{0.20f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f}};
  GaitOutput gait{};
  gait.shift_x_m = -0.01f;
  gait.shift_y_m = 0.03f;
  gait.paw_offset_m[kLegFL] = {0.02f, 0.01f, 0.015f};
  for (const auto& v : poses) {
    const BodyPose pose{v[0], v[1], v[2], v[3], v[4], v[5]};
    std::array<Vec3f, kNumLegs> targets{};
    body_paw_targets(p, pose, gait, targets);
    const Eigen::Matrix3d rot = rz(pose.yaw_rad) * ry(pose.pitch_rad) * rx(pose.roll_rad);
    const Eigen::Vector3d t(pose.slant_x_m + gait.shift_x_m, pose.slant_y_m + gait.shift_y_m, 0);
    for (int i = 0; i < kNumLegs; ++i) {
      const LegIkResult ik = leg_ik(p.leg[i], &p.joint_limit[3 * i], targets[i]);
      ASSERT_FALSE(ik.clamped) << "leg " << i << " pose " << pose.height_m << " " << pose.roll_rad << " "
                               << pose.pitch_rad << " " << pose.yaw_rad << " target " << targets[i][0] << " "
                               << targets[i][1] << " " << targets[i][2];
      const Eigen::Vector3d ground = rot * test::paw_fk(p.leg[i], ik.joint_rad) + t;
      const Vec3f n = neutral_paw_m(p, i, pose.height_m);
      const Vec3f& o = gait.paw_offset_m[i];
      const Eigen::Vector3d expected(n[0] + o[0], n[1] + o[1], n[2] + o[2]);
      EXPECT_LT((ground - expected).norm(), 1e-4) << "leg " << i;
    }
  }
}

// The order matters: Rx Ry Rz would put the paws elsewhere.
TEST(BodyPlanner, RotationOrderIsZYX) {
  const ControllerParams p = test::model_params();
  const BodyPose pose{0.2f, 0.4f, 0.3f, 0.5f, 0.0f, 0.0f};
  std::array<Vec3f, kNumLegs> targets{};
  body_paw_targets(p, pose, GaitOutput{}, targets);
  const Vec3f n = neutral_paw_m(p, kLegFL, pose.height_m);
  const Eigen::Vector3d g(n[0], n[1], n[2]);
  const Eigen::Vector3d zyx = (rz(0.5) * ry(0.3) * rx(0.4)).transpose() * g;
  const Eigen::Vector3d xyz = (rx(0.4) * ry(0.3) * rz(0.5)).transpose() * g;
  const Eigen::Vector3d got(targets[kLegFL][0], targets[kLegFL][1], targets[kLegFL][2]);
  EXPECT_LT((got - zyx).norm(), 1e-6);
  EXPECT_GT((got - xyz).norm(), 0.01);
}

// End to end: a stick roll reaches the body pose smoothly (rate-limited), paws stay put.
TEST(BodyPlanner, StickRollThroughController) {
  test::Driver d;
  d.tap(kButtonStart);
  const std::array<Vec3f, kNumLegs> before = d.out.paw_target_body_m;
  d.pad.axes[kAxisLeftX] = -0.5f;  // roll = +22.5 deg
  // Commanded roll without the IMU levelling part (which reacts to the echoed IMU's lag).
  const auto cmd_roll = [](const ControllerOutput& o) { return o.body_pose.roll_rad - o.roll_correction_rad; };
  float max_step_rad = 0, prev = cmd_roll(d.out);
  d.run_ms(1000, [&](const ControllerOutput& o) {
    max_step_rad = std::max(max_step_rad, std::fabs(cmd_roll(o) - prev));
    prev = cmd_roll(o);
  });
  EXPECT_NEAR(cmd_roll(d.out), 22.5f * 0.017453292f, 1e-5f);
  EXPECT_LE(max_step_rad, d.params.planner.angle_rate_radps * 0.001f + 1e-6f);
  // +roll lifts the left side: left paws reach further down in the body frame, right paws less.
  EXPECT_LT(d.out.paw_target_body_m[kLegFL][2], before[kLegFL][2] - 0.03f);
  EXPECT_GT(d.out.paw_target_body_m[kLegFR][2], before[kLegFR][2] + 0.03f);
}

}  // namespace
}  // namespace hyperdog::controller
