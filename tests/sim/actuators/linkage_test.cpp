// Tests of sim/actuators/linkage: the knee mapping, its inverse, the torque map against
// virtual work, and agreement with the controller's (float) servo map.

#include "sim/actuators/linkage.hpp"

#include <gtest/gtest.h>

#include "hyperdog/controller/servo_map.hpp"

namespace hyperdog::sim {
namespace {

TEST(Linkage, KneeServoIsUpperPlusKnee) {
  const LegVec3d servo = leg_servo_from_joint({0.1, -0.7, 1.5});
  EXPECT_DOUBLE_EQ(servo[0], 0.1);
  EXPECT_DOUBLE_EQ(servo[1], -0.7);
  EXPECT_DOUBLE_EQ(servo[2], 0.8);
  const LegVec3d joint = leg_joint_from_servo(servo);
  EXPECT_DOUBLE_EQ(joint[2], 1.5);
}

// Virtual work: for any joint velocity and servo torques, the servos' power equals the
// joint power, sum(tau_s * w_s) = sum(Q * q_dot), with w_s the mapped velocities.
TEST(Linkage, TorqueMapConservesPower) {
  const LegVec3d velocities[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.3, -2.0, 1.7}};
  const LegVec3d torques[] = {{0.5, 1.0, 2.0}, {-7, 3, 7}};
  for (const LegVec3d& q_dot : velocities) {
    for (const LegVec3d& tau : torques) {
      const LegVec3d w = leg_servo_from_joint(q_dot);
      const LegVec3d q = leg_joint_torque_from_servo(tau);
      const double servo_power = tau[0] * w[0] + tau[1] * w[1] + tau[2] * w[2];
      const double joint_power = q[0] * q_dot[0] + q[1] * q_dot[1] + q[2] * q_dot[2];
      EXPECT_NEAR(servo_power, joint_power, 1e-12);
    }
  }
  // The stated split: Q_upper = tau_upper + tau_knee, Q_knee = tau_knee
  const LegVec3d q = leg_joint_torque_from_servo({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(q[0], 1.0);
  EXPECT_DOUBLE_EQ(q[1], 5.0);
  EXPECT_DOUBLE_EQ(q[2], 3.0);
}

TEST(Linkage, TwelveChannelMapsApplyPerLeg) {
  ServoVec12d joint{};
  for (int i = 0; i < kNumServos; ++i) joint[i] = 0.1 * (i + 1);
  const ServoVec12d servo = servo_from_joint(joint);
  const ServoVec12d back = joint_from_servo(servo);
  const ServoVec12d q = joint_torque_from_servo(servo);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int i = 3 * leg;
    EXPECT_DOUBLE_EQ(servo[i + 2], joint[i + 1] + joint[i + 2]);
    EXPECT_NEAR(back[i + 2], joint[i + 2], 1e-15);
    EXPECT_DOUBLE_EQ(q[i + 1], servo[i + 1] + servo[i + 2]);
  }
}

TEST(Linkage, AgreesWithTheControllerServoMap) {
  const controller::Vec3f joint_f = {0.2f, -0.8f, 1.6f};
  const controller::Vec3f servo_f = controller::servo_from_joint(joint_f);
  const LegVec3d servo = leg_servo_from_joint({joint_f[0], joint_f[1], joint_f[2]});
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(servo[k], servo_f[k], 1e-6);
}

}  // namespace
}  // namespace hyperdog::sim
