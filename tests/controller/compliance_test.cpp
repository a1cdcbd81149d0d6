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

}  // namespace
}  // namespace hyperdog::controller
