// Servo compliance compensation (controller.cpp): the servo commands of a standing robot,
// checked against a static balance computed apart (central differences of the forward
// kinematics, the knee linkage by virtual work).
#include <gtest/gtest.h>

#include <cmath>

#include "hyperdog/controller/controller.hpp"
#include "hyperdog/controller/servo_map.hpp"
#include "hyperdog/controller/velocity_loop.hpp"
#include "test_driver.hpp"
#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

using test::Driver;

// Off: the servo commands are the IK solution's.
TEST(ComplianceCompensation, OffTheServoCommandsAreTheIkSolution) {
  ControllerParams p = test::model_params();
  p.planner.compliance_compensation = false;
  Driver d(p);
  d.run_ms(500);
  const std::array<float, kNumJoints> ik = servo_from_joint(d.out.joint_angle_rad);
  for (int c = 0; c < kNumJoints; ++c) EXPECT_EQ(d.out.servo_angle_rad[c], ik[c]) << "channel " << c;
}

// On, standing: every servo's offset from the IK solution times the stiffness is the torque
// the servo holds, and in joint space those torques balance a quarter of the weight pushing
// each paw up (tau_upper_joint = tau_upper_servo + tau_knee_servo, tau_knee = tau_knee_servo).
TEST(ComplianceCompensation, StandingEachLegHoldsAQuarterOfTheWeight) {
  ControllerParams p = test::model_params();
  p.planner.compliance_compensation = true;
  Driver d(p);
  d.run_ms(500);  // the load shares settle (30 ms filter)
  const std::array<float, kNumJoints> ik = servo_from_joint(d.out.joint_angle_rad);
  const float k = p.planner.compliance_stiffness_Nm_per_rad;
  const float load_N = 0.25f * p.planner.compliance_weight_N;
  for (int i = 0; i < kNumLegs; ++i) {
    SCOPED_TRACE(i);
    float servo_tau[3];
    for (int j = 0; j < 3; ++j) servo_tau[j] = k * (ik[3 * i + j] - d.out.servo_angle_rad[3 * i + j]);
    const float joint_tau[3] = {servo_tau[0], servo_tau[1] + servo_tau[2], servo_tau[2]};
    const Vec3f q = {d.out.joint_angle_rad[3 * i], d.out.joint_angle_rad[3 * i + 1], d.out.joint_angle_rad[3 * i + 2]};
    for (int j = 0; j < 3; ++j) {
      constexpr float kH = 2e-3f;
      Vec3f a = q, b = q;
      a[j] += kH;
      b[j] -= kH;
      const float dz_dq = (leg_fk(p.leg[i], a)[2] - leg_fk(p.leg[i], b)[2]) / (2.0f * kH);
      EXPECT_NEAR(joint_tau[j], load_N * dz_dq, 0.02f) << "joint " << j;
    }
    // The sagittal servos carry a real load (the test is not vacuous).
    EXPECT_GT(std::fabs(joint_tau[2]), 0.2f);
  }
}

// By default the walk alone compensates (gait.walk_compliance) and lands matched
// (gait.walk_matching): standing and in the short-swing trot the servo commands are the IK
// solution's and the trot's touchdowns linear; walking, the commands carry the deflection and
// every leg runs matched segments. Both switched off, the walk is as the trot.
TEST(ComplianceCompensation, ByDefaultTheWalkAloneCompensatesAndLandsMatched) {
  const auto offset_rad = [](const ControllerOutput& o) {
    const std::array<float, kNumJoints> ik = servo_from_joint(o.joint_angle_rad);
    float worst = 0.0f;
    for (int c = 0; c < kNumJoints; ++c) worst = std::fmax(worst, std::fabs(o.servo_angle_rad[c] - ik[c]));
    return worst;
  };
  const auto all_matched = [](const Driver& d) {
    bool all = true;
    for (const GaitLegState& l : d.state.gait.leg) all = all && l.matched;
    return all;
  };
  for (const bool walk_features : {true, false}) {
    SCOPED_TRACE(walk_features ? "defaults" : "walk_matching and walk_compliance off");
    ControllerParams p = test::model_params();
    ASSERT_FALSE(p.planner.compliance_compensation);
    ASSERT_FALSE(p.gait.touchdown_matching);
    p.gait.walk_matching = p.gait.walk_compliance = walk_features;
    Driver stand(p);
    stand.run_ms(500);
    EXPECT_EQ(offset_rad(stand.out), 0.0f);
    Driver trot(p);
    trot.start_walking(kButtonY);
    trot.pad.axes[kAxisRightY] = 0.4f;
    trot.run_ms(2000);
    ASSERT_TRUE(trot.out.walking);
    EXPECT_EQ(offset_rad(trot.out), 0.0f);
    EXPECT_FALSE(all_matched(trot));
    Driver walk(p);
    walk.start_walking(kButtonX);
    walk.pad.axes[kAxisRightY] = 0.4f;
    walk.run_ms(3000);
    ASSERT_TRUE(walk.out.walking);
    if (walk_features) {
      EXPECT_GT(offset_rad(walk.out), 0.005f);  // the deflection under a share of 49 N
      EXPECT_TRUE(all_matched(walk));
    } else {
      EXPECT_EQ(offset_rad(walk.out), 0.0f);
      EXPECT_FALSE(all_matched(walk));
    }
  }
}

}  // namespace
}  // namespace hyperdog::controller
