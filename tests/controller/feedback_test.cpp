// Paw contact from servo currents and leg compression; IMU levelling on a slope.
#include "hyperdog/controller/feedback.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_driver.hpp"
#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

constexpr float kDeg = 0.017453292f;

// Standing servo command, measured = commanded, all servos idle.
struct Bench {
  ControllerParams p = test::model_params();
  ContactState s{};
  std::array<float, kNumJoints> cmd{}, meas{}, current{};
  Bench() {
    for (int i = 0; i < kNumLegs; ++i) {
      cmd[3 * i] = 0.0f;
      cmd[3 * i + 1] = -45 * kDeg;
      cmd[3 * i + 2] = 45 * kDeg;  // upper + knee (90 deg)
    }
    meas = cmd;
    current.fill(p.feedback.servo_idle_current_A);
  }
  bool run() { return contact_step(p, s, meas, current, cmd); }
};

TEST(Contact, FromLoadCurrent) {
  Bench b;
  b.current[3 * kLegFR + 1] = 0.65f;  // 0.5 A + 0.5 A above idle: score 2
  b.current[3 * kLegFR + 2] = 0.65f;
  b.current[3 * kLegFL + 0] = 2.0f;  // hip current alone does not count
  EXPECT_TRUE(b.run());
  EXPECT_TRUE(b.s.contact[kLegFR]);
  EXPECT_FALSE(b.s.contact[kLegFL]);
  EXPECT_FALSE(b.s.contact[kLegBR]);
  // Hysteresis: a score between off (0.6) and on (1.0) keeps the estimate.
  b.current[3 * kLegFR + 1] = 0.15f + 0.4f;
  b.current[3 * kLegFR + 2] = 0.15f;
  b.run();
  EXPECT_NEAR(b.s.score[kLegFR], 0.8f, 1e-5f);
  EXPECT_TRUE(b.s.contact[kLegFR]);
  b.current[3 * kLegFR + 1] = 0.15f + 0.2f;
  b.run();
  EXPECT_FALSE(b.s.contact[kLegFR]);
}

TEST(Contact, FromLegCompression) {
  Bench b;
  // Knee bent 0.03 rad more than commanded: the leg is ~3.2 mm shorter (ground pushing).
  b.meas[3 * kLegBL + 2] += 0.03f;
  // Knee extended: a swinging leg lagging, not a contact.
  b.meas[3 * kLegBR + 2] -= 0.03f;
  b.run();
  EXPECT_TRUE(b.s.contact[kLegBL]);
  EXPECT_FALSE(b.s.contact[kLegBR]);
  // Independent check of the compression: l1 l2 sin(q2) dq / d.
  const double d = std::sqrt(2 * 0.15 * 0.15 * (1 + std::cos(M_PI / 2)));
  EXPECT_NEAR(b.s.score[kLegBL], 0.15 * 0.15 * 0.03 / d / 0.003, 0.05);
}

TEST(Contact, NonFiniteReadingKeepsEstimate) {
  Bench b;
  b.current[3 * kLegFR + 1] = 1.0f;
  b.run();
  ASSERT_TRUE(b.s.contact[kLegFR]);
  b.current[3 * kLegFR + 1] = NAN;
  EXPECT_FALSE(b.run());
  EXPECT_TRUE(b.s.contact[kLegFR]);
  b.meas[3 * kLegFR + 2] = INFINITY;
  b.current[3 * kLegFR + 1] = 0.0f;
  EXPECT_FALSE(b.run());
  EXPECT_TRUE(b.s.contact[kLegFR]);
}

// The controller reports the estimate from its sensors inside the same step.
TEST(Contact, ReportedByTheStep) {
  test::Driver d;
  d.in.sensors.servo_current_A.fill(0.15f);
  d.in.sensors.servo_current_A[3 * kLegBR + 2] = 1.2f;
  d.run_ms(5);
  EXPECT_TRUE(d.out.contact[kLegBR]);
  EXPECT_FALSE(d.out.contact[kLegFR]);
}

// The body stands on a slope: the IMU reads the commanded attitude plus the slope.
// With levelling on, the body ends level; off, it stays tilted with the ground.
void run_on_slope(bool enabled, float* roll_rad, float* pitch_rad) {
  ControllerParams p = test::model_params();
  p.feedback.attitude_enabled = enabled;
  p.faults.enabled = false;  // no servo feedback simulated: the monitor would see every servo dead
  test::Driver d(p);
  d.echo_sensors = false;
  d.tap(kButtonStart);
  const float slope_roll = 10 * kDeg, slope_pitch = -7 * kDeg;
  for (int i = 0; i < 5000; ++i) {
    d.in.sensors.imu.valid = true;
    d.in.sensors.imu.roll_rad = d.out.body_pose.roll_rad + slope_roll;
    d.in.sensors.imu.pitch_rad = d.out.body_pose.pitch_rad + slope_pitch;
    d.step_once();
  }
  *roll_rad = d.out.body_pose.roll_rad + slope_roll;
  *pitch_rad = d.out.body_pose.pitch_rad + slope_pitch;
}

TEST(Attitude, LevelsTheBodyOnASlope) {
  float roll = 0, pitch = 0;
  run_on_slope(true, &roll, &pitch);
  EXPECT_NEAR(roll, 0.0f, 0.3f * kDeg);
  EXPECT_NEAR(pitch, 0.0f, 0.3f * kDeg);
  run_on_slope(false, &roll, &pitch);
  EXPECT_NEAR(roll, 10 * kDeg, 1e-6f);
  EXPECT_NEAR(pitch, -7 * kDeg, 1e-6f);
}

TEST(Attitude, HoldsWithoutValidImuAndIsBounded) {
  const FeedbackParams p;
  AttitudeState s;
  for (int i = 0; i < 10000; ++i) attitude_step(p, s, true, 1.0f, -1.0f, 0.0f, 0.0f, 0.001f);
  EXPECT_NEAR(s.roll_correction_rad, -p.attitude_max_correction_rad, 1e-6f);
  EXPECT_NEAR(s.pitch_correction_rad, p.attitude_max_correction_rad, 1e-6f);
  const AttitudeState held = s;
  attitude_step(p, s, false, 0.0f, 0.0f, 0.0f, 0.0f, 0.001f);
  EXPECT_EQ(s.roll_correction_rad, held.roll_correction_rad);
}

}  // namespace
}  // namespace hyperdog::controller
