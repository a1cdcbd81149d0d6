// Servo map: knee linkage and pulse calibration against hand computations.
#include "hyperdog/controller/servo_map.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

constexpr float kDeg = 0.017453292519943295f;

// Knee servo = upper + lower; the inverse gives the joints back.
TEST(ServoMap, KneeLinkage) {
  const Vec3f joint = {0.1f, -0.7f, 1.6f};
  const Vec3f servo = servo_from_joint(joint);
  EXPECT_FLOAT_EQ(servo[0], 0.1f);
  EXPECT_FLOAT_EQ(servo[1], -0.7f);
  EXPECT_FLOAT_EQ(servo[2], 0.9f);
  const Vec3f back = joint_from_servo(servo);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], joint[k], 1e-6f);

  std::array<float, kNumJoints> j12{};
  for (int c = 0; c < kNumJoints; ++c) j12[c] = 0.1f * static_cast<float>(c) - 0.5f;
  const auto s12 = servo_from_joint(j12);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_FLOAT_EQ(s12[3 * leg + 2], j12[3 * leg + 1] + j12[3 * leg + 2]);
  const auto b12 = joint_from_servo(s12);
  for (int c = 0; c < kNumJoints; ++c) EXPECT_NEAR(b12[c], j12[c], 1e-6f);
}

// Pulses: 1500 us at the centre, 7.4074 us per degree, clamped, direction flips the slope.
TEST(ServoMap, PulseCalibration) {
  const ControllerParams p = test::model_params();
  const ServoCalibration& hip = p.servo[0];
  const ServoCalibration& knee = p.servo[2];
  EXPECT_NEAR(pulse_us_from_servo_angle(hip, 0.0f), 1500.0f, 1e-3f);
  EXPECT_NEAR(pulse_us_from_servo_angle(hip, 30.0f * kDeg), 1500.0f + 30.0f * 7.4074f, 0.01f);
  EXPECT_NEAR(pulse_us_from_servo_angle(knee, 45.0f * kDeg), 1500.0f - 45.0f * 7.4074f, 0.01f);
  EXPECT_FLOAT_EQ(pulse_us_from_servo_angle(hip, 3.0f), 2500.0f);
  EXPECT_FLOAT_EQ(pulse_us_from_servo_angle(hip, -3.0f), 500.0f);
  EXPECT_FLOAT_EQ(pulse_us_from_servo_angle(hip, NAN), 1500.0f);
  ServoCalibration flipped = hip;
  flipped.direction = -1.0f;
  EXPECT_NEAR(pulse_us_from_servo_angle(flipped, 30.0f * kDeg), 1500.0f - 30.0f * 7.4074f, 0.01f);
  for (float a = -2.0f; a <= 2.0f; a += 0.1f) {
    EXPECT_NEAR(servo_angle_from_pulse_us(flipped, pulse_us_from_servo_angle(flipped, a)), a, 1e-4f);
    const float k = knee.center_rad + a;  // within the knee's +-135 deg travel
    EXPECT_NEAR(servo_angle_from_pulse_us(knee, pulse_us_from_servo_angle(knee, k)), k, 1e-4f);
  }
}

}  // namespace
}  // namespace hyperdog::controller
