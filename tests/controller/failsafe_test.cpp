// Failsafe timings: link hold (0.5 s), link loss (2 s), fall (60 deg for 0.3 s); rejected
// non-finite and backward inputs never reach the servos.
#include <gtest/gtest.h>

#include <cmath>

#include "test_driver.hpp"

namespace hyperdog::controller {
namespace {

using test::Driver;
constexpr float kDeg = 0.017453292f;

bool all_finite(const ControllerOutput& o) {
  for (int c = 0; c < kNumJoints; ++c) {
    if (!std::isfinite(o.servo_angle_rad[c]) || !std::isfinite(o.pulse_us[c]) || !std::isfinite(o.joint_angle_rad[c])) {
      return false;
    }
  }
  return true;
}

// Walks, then the gamepad goes silent right after a message.
Driver walking_then_silent() {
  Driver d;
  d.pad.axes[kAxisRightY] = 0.4f;
  d.start_walking(kButtonB);
  d.run_ms(1000);
  do {
    d.step_once();
  } while (!d.in.gamepad_message);
  d.link = false;
  return d;
}

TEST(Failsafe, LinkHoldAfterHalfASecond) {
  Driver d = walking_then_silent();
  const uint64_t last = d.state.last_message_us;
  while (d.t_us <= last + 500000) {
    d.step_once();
    ASSERT_EQ(d.out.failsafe, FailsafeState::kNormal) << d.in.time_us - last;
  }
  ASSERT_TRUE(d.out.walking);
  const BodyPose pose = d.out.body_pose;
  d.step_once();  // 501 ms
  EXPECT_EQ(d.out.failsafe, FailsafeState::kLinkHold);
  EXPECT_FLOAT_EQ(d.out.vx_mps, 0.0f);
  // The gait stops (swings finish), the pose holds.
  d.run_ms(450);
  EXPECT_FALSE(d.out.walking);
  for (bool s : d.out.in_swing) EXPECT_FALSE(s);
  EXPECT_FLOAT_EQ(d.out.body_pose.height_m, pose.height_m);
  // The link comes back: walking resumes.
  d.link = true;
  d.msg_origin_us = d.t_us;
  d.run_ms(100);
  EXPECT_EQ(d.out.failsafe, FailsafeState::kNormal);
  EXPECT_TRUE(d.out.walking);
}

TEST(Failsafe, LinkLostAfterTwoSecondsLowersAndStops) {
  Driver d = walking_then_silent();
  const uint64_t last = d.state.last_message_us;
  while (d.t_us <= last + 2000000) {
    d.step_once();
    ASSERT_NE(d.out.failsafe, FailsafeState::kLinkLost) << d.in.time_us - last;
  }
  EXPECT_EQ(d.out.failsafe, FailsafeState::kLinkHold);
  d.step_once();  // 2001 ms
  EXPECT_EQ(d.out.failsafe, FailsafeState::kLinkLost);
  EXPECT_FALSE(d.out.active);
  d.run_ms(1000);
  EXPECT_NEAR(d.out.body_pose.height_m, d.params.failsafe.link_lost_height_m, 1e-6f);
  EXPECT_FALSE(d.out.walking);
  EXPECT_TRUE(d.out.servos_enabled);
  // Messages again: normal, but inactive until Start.
  d.link = true;
  d.msg_origin_us = d.t_us;
  d.run_ms(100);
  EXPECT_EQ(d.out.failsafe, FailsafeState::kNormal);
  EXPECT_FALSE(d.out.active);
}

// Feeds a constant IMU tilt for `ms` steps.
void tilt_for(Driver& d, float roll_rad, int ms) {
  d.in.sensors.imu = Imu{};
  d.in.sensors.imu.valid = true;
  d.in.sensors.imu.roll_rad = roll_rad;
  d.run_ms(ms);
}

TEST(Failsafe, FallAfterTiltAboveSixtyDegreesForThreeTenthsOfASecond) {
  // Synthetic inputs: no servo feedback (the servo fault monitor would take every servo for
  // dead) and a noise-free, constant IMU tilt (the plausibility check would take it for frozen
  // and keep the fall detector off it; imu_check_test covers that case). Both are off here.
  ControllerParams p = test::model_params();
  p.faults.enabled = false;
  p.imu_check.enabled = false;
  Driver d(p);
  d.echo_sensors = false;
  d.start_walking(kButtonB);
  tilt_for(d, 65 * kDeg, 300);  // tilted at samples 0..299 ms: 299 ms elapsed
  EXPECT_FALSE(d.out.fall_detected);
  tilt_for(d, 0.0f, 10);
  tilt_for(d, 55 * kDeg, 2000);  // below the threshold: never
  EXPECT_FALSE(d.out.fall_detected);
  tilt_for(d, 0.0f, 10);
  tilt_for(d, 65 * kDeg, 300);
  EXPECT_FALSE(d.out.fall_detected);
  tilt_for(d, 65 * kDeg, 1);  // 300 ms
  EXPECT_TRUE(d.out.fall_detected);
  EXPECT_EQ(d.out.failsafe, FailsafeState::kFallen);
  EXPECT_FALSE(d.out.servos_enabled);
  EXPECT_FALSE(d.out.walking);
  // No more motion is commanded.
  const ControllerOutput frozen = d.out;
  d.pad.axes[kAxisLeftX] = 1.0f;
  tilt_for(d, 0.0f, 500);
  EXPECT_TRUE(d.out.fall_detected);
  EXPECT_EQ(d.out.servo_angle_rad, frozen.servo_angle_rad);
  // Righted and Start pressed: cleared, inactive.
  d.pad.axes[kAxisLeftX] = 0.0f;
  d.tap(kButtonStart);
  EXPECT_FALSE(d.out.fall_detected);
  EXPECT_TRUE(d.out.servos_enabled);
  EXPECT_FALSE(d.out.active);
  EXPECT_TRUE(all_finite(d.out));
}

TEST(Failsafe, NonFiniteInputsRejected) {
  // No servo feedback is simulated (angles and currents read 0): the servo fault monitor,
  // which would rightly take every servo for dead, is off.
  ControllerParams p = test::model_params();
  p.faults.enabled = false;
  Driver d(p);
  d.echo_sensors = false;
  d.tap(kButtonStart);
  d.run_ms(100);
  const ControllerOutput before = d.out;
  // A gamepad message with NaN / inf axes is dropped.
  d.pad.axes[kAxisLeftX] = NAN;
  d.pad.axes[kAxisRightY] = INFINITY;
  d.pad.axes[kAxisDpadY] = 1.0f;
  d.run_ms(40);
  EXPECT_TRUE(d.out.input_rejected || d.in.gamepad_message == false);
  EXPECT_EQ(d.out.command.height_m, before.command.height_m);
  EXPECT_EQ(d.out.servo_angle_rad, before.servo_angle_rad);
  // Dropped messages do not keep the link alive.
  d.run_ms(500);
  EXPECT_EQ(d.out.failsafe, FailsafeState::kLinkHold);
  d.pad = Gamepad{};
  d.run_ms(40);
  // Non-finite sensors: rejected, outputs finite and unchanged.
  d.in.sensors.servo_current_A[4] = INFINITY;
  d.in.sensors.servo_angle_rad[5] = NAN;
  d.in.sensors.imu.valid = true;
  d.in.sensors.imu.roll_rad = NAN;
  d.in.sensors.imu.accel_mps2[2] = INFINITY;
  for (int i = 0; i < 1000; ++i) {
    d.step_once();
    ASSERT_TRUE(d.out.input_rejected);
    ASSERT_TRUE(all_finite(d.out));
  }
  EXPECT_FALSE(d.out.fall_detected);
  EXPECT_EQ(d.out.roll_correction_rad, before.roll_correction_rad);
  EXPECT_EQ(d.out.servo_angle_rad, before.servo_angle_rad);
  // Time running backwards is rejected too.
  d.in.sensors = Sensors{};
  d.t_us -= 5000;
  d.step_once();
  EXPECT_TRUE(d.out.input_rejected);
  EXPECT_TRUE(all_finite(d.out));
}

}  // namespace
}  // namespace hyperdog::controller
