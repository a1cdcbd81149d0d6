// IMU plausibility: each check trips on its fault, a healthy noisy IMU passes, and the
// paws' forward kinematics and stance plane agree with an independent oracle (leg_ik).
#include "hyperdog/controller/imu_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "hyperdog/controller/controller.hpp"
#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

constexpr float kDeg = 0.017453292f;
constexpr uint32_t kDt_us = 1000;

// A deterministic noise source (xorshift) for a healthy IMU's readings.
struct Noise {
  uint32_t x = 2463534242u;
  float next(float sigma) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    return sigma * (static_cast<float>(x % 20001u) / 10000.0f - 1.0f);
  }
};

// A level robot at rest: gravity up in the accelerometer, small noise on every output.
Imu healthy(Noise& n, float roll = 0.0f, float pitch = 0.0f) {
  Imu imu;
  imu.valid = true;
  imu.roll_rad = roll + n.next(0.002f);
  imu.pitch_rad = pitch + n.next(0.002f);
  imu.yaw_rad = n.next(0.002f);
  for (int k = 0; k < 3; ++k) imu.gyro_radps[k] = n.next(0.002f);
  imu.accel_mps2 = {-std::sin(pitch) * kGravity_mps2 + n.next(0.02f),
                    std::sin(roll) * std::cos(pitch) * kGravity_mps2 + n.next(0.02f),
                    std::cos(roll) * std::cos(pitch) * kGravity_mps2 + n.next(0.02f)};
  return imu;
}

// Standing legs: four paws in a plane tilted by (roll, pitch) as seen from the body.
ImuCheckLegs standing_legs(float roll = 0.0f, float pitch = 0.0f) {
  ImuCheckLegs legs;
  const float xs[kNumLegs] = {0.165f, 0.165f, -0.245f, -0.245f}, ys[kNumLegs] = {-0.17f, 0.17f, -0.17f, 0.17f};
  // Ground normal in the body frame (-sin p, sin r cos p, cos r cos p); the paws lie in
  // the plane n . p = -0.22.
  const float nx = -std::sin(pitch), ny = std::sin(roll) * std::cos(pitch), nz = std::cos(roll) * std::cos(pitch);
  for (int i = 0; i < kNumLegs; ++i) {
    const float z = (-0.22f - nx * xs[i] - ny * ys[i]) / nz;
    legs.paw_body_m[i] = {xs[i], ys[i], z};
    legs.stance[i] = true;
  }
  legs.standing = true;
  return legs;
}

TEST(ImuCheck, HealthyNoisyImuPasses) {
  const ImuCheckParams p;
  ImuCheckState s;
  Noise n;
  const ImuCheckLegs legs = standing_legs();
  for (int i = 0; i < 20000; ++i) ASSERT_TRUE(imu_check_step(p, s, healthy(n), legs, kDt_us)) << i;
  EXPECT_EQ(s.faults, 0);
}

TEST(ImuCheck, HeldSamplesAreNotFrozenButAStuckImuIs) {
  const ImuCheckParams p;
  ImuCheckState s;
  Noise n;
  const ImuCheckLegs legs = standing_legs();
  // A 500 Hz IMU read at 1 kHz: each sample seen twice.
  Imu imu = healthy(n);
  for (int i = 0; i < 2001; ++i) {  // ends on a fresh sample
    if (i % 2 == 0) imu = healthy(n);
    ASSERT_TRUE(imu_check_step(p, s, imu, legs, kDt_us));
  }
  // Stuck: flagged once frozen_time_us has passed, not before.
  const int frozen_steps = static_cast<int>(p.frozen_time_us / kDt_us);
  for (int i = 0; i < frozen_steps - 1; ++i) ASSERT_TRUE(imu_check_step(p, s, imu, legs, kDt_us));
  EXPECT_FALSE(imu_check_step(p, s, imu, legs, kDt_us));
  EXPECT_TRUE(s.faults & kImuFrozen);
  // Live again: plausible after recover_time_us of passing checks.
  const int recover_steps = static_cast<int>(p.recover_time_us / kDt_us);
  for (int i = 0; i < recover_steps - 1; ++i) ASSERT_FALSE(imu_check_step(p, s, healthy(n), legs, kDt_us));
  EXPECT_TRUE(imu_check_step(p, s, healthy(n), legs, kDt_us));
}

TEST(ImuCheck, SaturatedAxisIsFlagged) {
  const ImuCheckParams p;
  ImuCheckState s;
  Noise n;
  const ImuCheckLegs legs = standing_legs();
  for (int i = 0; i < 100; ++i) imu_check_step(p, s, healthy(n), legs, kDt_us);
  const int saturation_steps = static_cast<int>(p.saturation_time_us / kDt_us);
  for (int i = 0; i < saturation_steps + 1; ++i) {
    Imu imu = healthy(n);
    imu.gyro_radps[1] = p.gyro_full_scale_radps;  // the attitude does not follow: the gyro check trips too
    EXPECT_FALSE((s.faults & kImuSaturated) && i < saturation_steps - 1) << i;
    imu_check_step(p, s, imu, legs, kDt_us);
  }
  EXPECT_TRUE(s.faults & kImuSaturated);
}

TEST(ImuCheck, AttitudeJumpWithoutGyroIsFlagged) {
  const ImuCheckParams p;
  ImuCheckState s;
  Noise n;
  const ImuCheckLegs legs = standing_legs();
  for (int i = 0; i < 100; ++i) imu_check_step(p, s, healthy(n), legs, kDt_us);
  // The attitude jumps by twice the tolerance while the gyro says nothing turned.
  Imu imu = healthy(n, 0.0f, 2.0f * p.gyro_tol_rad);
  imu.accel_mps2 = healthy(n).accel_mps2;
  EXPECT_FALSE(imu_check_step(p, s, imu, legs, kDt_us));
  EXPECT_TRUE(s.faults & kImuGyroMismatch);
}

TEST(ImuCheck, DriftingAttitudeDisagreesWithTheAccelerometer) {
  const ImuCheckParams p;
  ImuCheckState s;
  Noise n;
  // The legs move with the drift (levelling on the IMU), so only the accelerometer tells.
  float drift = 0.0f;
  int steps = 0;
  for (; steps < 20000; ++steps) {
    drift += 2.0f * kDeg * 1e-3f;  // 2 deg/s
    Imu imu = healthy(n, 0.0f, drift);
    imu.accel_mps2 = healthy(n).accel_mps2;            // gravity still straight down
    imu.gyro_radps[1] = 2.0f * kDeg + n.next(0.002f);  // a gyro that agrees with the drift
    if (!imu_check_step(p, s, imu, standing_legs(0.0f, drift), kDt_us)) break;
  }
  EXPECT_LT(steps, 20000);
  EXPECT_TRUE(s.faults & kImuAccelMismatch);
  EXPECT_LT(drift, p.accel_tol_rad + 2.5f * kDeg);  // found within the low-pass's lag
}

TEST(ImuCheck, TrotAccelerationsDoNotTripTheAccelerometer) {
  const ImuCheckParams p;
  ImuCheckState s;
  Noise n;
  // A level trot on a 0.8 s cycle: each stance's forward push (0.4 g) comes with the body's
  // lift (|accel| up to 1.27 g, inside the 30 % gate). Averaging the angle -ax / az would
  // give a 2 deg bias plus a 3 deg ripple; the averaged vector points at gravity.
  ImuCheckLegs legs = standing_legs();
  legs.standing = false;  // a gait runs
  const float w = 2.0f * 3.14159265f / 0.8f;
  for (int i = 0; i < 10000; ++i) {
    const float c = std::sin(w * static_cast<float>(i) * 1e-3f);
    Imu imu = healthy(n);
    imu.accel_mps2[0] += 0.4f * kGravity_mps2 * c;
    imu.accel_mps2[2] += 0.2f * kGravity_mps2 * c;
    imu_check_step(p, s, imu, legs, kDt_us);
    ASSERT_FALSE(s.faults & kImuAccelMismatch) << i;
  }
}

TEST(ImuCheck, AccelerometerMagnitudeWhileStanding) {
  const ImuCheckParams p;
  ImuCheckState s;
  Noise n;
  const ImuCheckLegs legs = standing_legs();
  bool flagged = false;
  for (int i = 0; i < 5000 && !flagged; ++i) {
    Imu imu = healthy(n);
    for (float& a : imu.accel_mps2) a *= 0.5f;  // half of g: a wrong scale
    flagged = !imu_check_step(p, s, imu, legs, kDt_us);
  }
  EXPECT_TRUE(flagged);
  EXPECT_TRUE(s.faults & kImuAccelMismatch);
}

TEST(ImuCheck, AttitudeAgainstTheStancePaws) {
  const ImuCheckParams p;
  ImuCheckState s;
  Noise n;
  // The body tilted 10 deg on a 10 deg slope (paws' plane level in the body): within the
  // steepest ground; 40 deg off the paws' plane is not.
  EXPECT_TRUE(imu_check_step(p, s, healthy(n, 0.0f, 10 * kDeg), standing_legs(0.0f, 0.0f), kDt_us));
  ImuCheckState s2;
  EXPECT_FALSE(imu_check_step(p, s2, healthy(n, 0.0f, 40 * kDeg), standing_legs(0.0f, 0.0f), kDt_us));
  EXPECT_TRUE(s2.faults & kImuKinematicMismatch);
}

TEST(ImuCheck, StancePlaneGivesTheImuConvention) {
  for (float roll : {-0.2f, 0.0f, 0.15f}) {
    for (float pitch : {-0.25f, 0.0f, 0.1f}) {
      float r = 0, q = 0;
      ImuCheckLegs legs = standing_legs(roll, pitch);
      ASSERT_TRUE(stance_plane_roll_pitch(legs, r, q));
      EXPECT_NEAR(r, roll, 1e-4f);
      EXPECT_NEAR(q, pitch, 1e-4f);
      legs.stance[kLegFL] = false;  // three paws give the same plane
      ASSERT_TRUE(stance_plane_roll_pitch(legs, r, q));
      EXPECT_NEAR(r, roll, 1e-4f);
      EXPECT_NEAR(q, pitch, 1e-4f);
      legs.stance[kLegBR] = false;
      EXPECT_FALSE(stance_plane_roll_pitch(legs, r, q));
    }
  }
}

TEST(ImuCheck, ForwardKinematicsInvertsTheIk) {
  const ControllerParams p = test::model_params();
  std::array<Vec3f, kNumLegs> targets{};
  std::array<float, kNumJoints> joint{};
  for (int i = 0; i < kNumLegs; ++i) {
    const Vec3f& h = p.leg[i].hip_pos_body_m;
    targets[i] = {h[0] + 0.03f * static_cast<float>(i) - 0.04f, h[1] + p.leg[i].hip_link_m + 0.01f, h[2] - 0.2f};
    const LegIkResult ik = leg_ik(p.leg[i], &p.joint_limit[3 * i], targets[i]);
    ASSERT_FALSE(ik.clamped);
    for (int k = 0; k < 3; ++k) joint[3 * i + k] = ik.joint_rad[k];
  }
  std::array<Vec3f, kNumLegs> fk{};
  paw_positions_from_servos(p, servo_from_joint(joint), fk);
  for (int i = 0; i < kNumLegs; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(fk[i][k], targets[i][k], 1e-5f) << i << " " << k;
}

TEST(ImuCheck, DisabledTrustsEverything) {
  ImuCheckParams p;
  p.enabled = false;
  ImuCheckState s;
  Noise n;
  const Imu imu = healthy(n);
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(imu_check_step(p, s, imu, standing_legs(), kDt_us));
  EXPECT_EQ(s.faults, 0);
}

}  // namespace
}  // namespace hyperdog::controller
