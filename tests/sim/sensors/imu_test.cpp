// Tests of sim/sensors/imu: specific force and rates against hand-rotated vectors, Euler
// angles against the construction R = Rz Ry Rx, sample-and-hold timing, noise statistics.

#include "sim/sensors/imu.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/model/twin_spec.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kPi = std::numbers::pi;
const Eigen::Vector3d kGravity(0, 0, -9.81);

ImuParams noiseless(int steps_per_sample = 1) {
  ImuParams p;
  p.steps_per_sample = steps_per_sample;
  p.gravity_world_mps2 = kGravity;
  return p;
}

Eigen::Quaterniond from_rpy(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

TEST(Imu, LevelAtRestReadsPlusGravityUp) {
  ImuState s = imu_initial_state(1);
  const ImuReading r = imu_step(noiseless(), s, ImuTruth{});
  EXPECT_TRUE(r.fresh);
  EXPECT_NEAR((r.accel_body_mps2 - Eigen::Vector3d(0, 0, 9.81)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.roll_rad, 0.0, 1e-12);
}

// Rolled +90 deg about x: world up (0, 0, 1) is body +y (R^T = Rx(-90) maps z to y).
TEST(Imu, RolledBodySeesGravityOnItsYAxis) {
  ImuState s = imu_initial_state(1);
  ImuTruth truth;
  truth.orientation_world_body = Eigen::Quaterniond(std::cos(kPi / 4), std::sin(kPi / 4), 0, 0);  // (w, x, y, z)
  truth.angular_velocity_body_radps = Eigen::Vector3d(0.1, -0.2, 0.3);
  const ImuReading r = imu_step(noiseless(), s, truth);
  EXPECT_NEAR((r.accel_body_mps2 - Eigen::Vector3d(0, 9.81, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((r.gyro_body_radps - truth.angular_velocity_body_radps).norm(), 0.0, 1e-15);
  EXPECT_NEAR(r.roll_rad, kPi / 2, 1e-12);
}

TEST(Imu, FreeFallReadsZero) {
  ImuState s = imu_initial_state(1);
  ImuTruth truth;
  truth.orientation_world_body = from_rpy(0.3, -0.2, 1.0);
  truth.linear_acceleration_world_mps2 = kGravity;
  EXPECT_NEAR(imu_step(noiseless(), s, truth).accel_body_mps2.norm(), 0.0, 1e-12);
}

TEST(Imu, EulerAnglesRecoverTheConstruction) {
  const double cases[][3] = {{0.3, -0.4, 2.5}, {-1.2, 1.0, -3.0}, {0.0, 0.0, kPi - 1e-9}};
  for (const auto& c : cases) {
    ImuState s = imu_initial_state(1);
    ImuTruth truth;
    truth.orientation_world_body = from_rpy(c[0], c[1], c[2]);
    const ImuReading r = imu_step(noiseless(), s, truth);
    EXPECT_NEAR(r.roll_rad, c[0], 1e-9);
    EXPECT_NEAR(r.pitch_rad, c[1], 1e-9);
    EXPECT_NEAR(r.yaw_rad, c[2], 1e-9);
  }
}

TEST(Imu, SamplesAtItsRateAndHoldsInBetween) {
  const ImuParams p = noiseless(2);  // 500 Hz at 1 kHz physics
  ImuState s = imu_initial_state(1);
  ImuTruth truth;
  for (int step = 0; step < 10; ++step) {
    truth.angular_velocity_body_radps = Eigen::Vector3d(step, 0, 0);
    const ImuReading r = imu_step(p, s, truth);
    const int sampled_at = step - step % 2;
    EXPECT_EQ(r.fresh, step % 2 == 0) << step;
    EXPECT_DOUBLE_EQ(r.gyro_body_radps.x(), sampled_at) << step;
    EXPECT_EQ(r.sample_index, static_cast<uint64_t>(step / 2 + 1)) << step;
  }
}

TEST(Imu, NoiseHasTheConfiguredSigmaAndIsReproducible) {
  ImuParams p = noiseless();
  p.accel_noise_mps2 = 0.02;
  p.gyro_noise_radps = 0.002;
  p.orientation_noise_rad = 0.002;
  ImuState s = imu_initial_state(77);
  ImuState same = imu_initial_state(77);
  ImuState other = imu_initial_state(78);
  constexpr int kSamples = 100000;
  double sum = 0, sum_sq = 0, gyro_sq = 0, pitch_sq = 0;
  int same_as_other = 0;
  for (int i = 0; i < kSamples; ++i) {
    const ImuReading r = imu_step(p, s, ImuTruth{});
    ASSERT_EQ(r.accel_body_mps2, imu_step(p, same, ImuTruth{}).accel_body_mps2);
    same_as_other += r.accel_body_mps2.x() == imu_step(p, other, ImuTruth{}).accel_body_mps2.x();
    sum += r.accel_body_mps2.x();
    sum_sq += r.accel_body_mps2.x() * r.accel_body_mps2.x();
    gyro_sq += r.gyro_body_radps.z() * r.gyro_body_radps.z();
    pitch_sq += r.pitch_rad * r.pitch_rad;
  }
  EXPECT_EQ(same_as_other, 0);
  EXPECT_NEAR(sum / kSamples, 0.0, 4 * 0.02 / std::sqrt(kSamples));
  EXPECT_NEAR(std::sqrt(sum_sq / kSamples), 0.02, 0.015 * 0.02);
  EXPECT_NEAR(std::sqrt(gyro_sq / kSamples), 0.002, 0.015 * 0.002);
  EXPECT_NEAR(std::sqrt(pitch_sq / kSamples), 0.002, 0.015 * 0.002);
}

TEST(Imu, ParamsNeedAWholeNumberOfPhysicsSteps) {
  ImuSpec spec;
  spec.source = {"m.urdf", 12, "<imu link=\"base_link\">"};
  spec.link = "base_link";
  spec.rate_Hz = 500;
  spec.accel_noise_mps2 = 0.02;
  EXPECT_EQ(imu_params_from(spec, 1e-3, kGravity).steps_per_sample, 2);
  EXPECT_DOUBLE_EQ(imu_params_from(spec, 1e-3, kGravity).accel_noise_mps2, 0.02);
  spec.rate_Hz = 300;
  try {
    imu_params_from(spec, 1e-3, kGravity);
    ADD_FAILURE() << "no ModelError";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()).find("m.urdf:12: element <imu link=\"base_link\">: attribute 'rate_Hz'"), 0u);
  }
}

// Stuck: every value stays at the last sample before the fault while the truth moves;
// samples keep arriving.
TEST(ImuFault, StuckFreezesEveryOutput) {
  ImuParams p = noiseless(2);
  p.accel_noise_mps2 = 0.02;
  p.gyro_noise_radps = 0.002;
  p.orientation_noise_rad = 0.002;
  ImuState s = imu_initial_state(5);
  ImuTruth truth;
  truth.orientation_world_body = from_rpy(0.1, 0.2, 0.3);
  truth.angular_velocity_body_radps = Eigen::Vector3d(0.5, 0, 0);
  ImuReading before;
  for (int i = 0; i < 4; ++i) before = imu_step(p, s, truth);
  s.fault.mode = ImuFaultMode::kStuck;
  for (int i = 0; i < 20; ++i) {
    truth.orientation_world_body = from_rpy(0.1 + 0.05 * i, -0.2, 1.0);
    truth.angular_velocity_body_radps = Eigen::Vector3d(0.5, i, -i);
    truth.linear_acceleration_world_mps2 = Eigen::Vector3d(i, 0, 0);
    const ImuReading r = imu_step(p, s, truth);
    EXPECT_EQ(r.accel_body_mps2, before.accel_body_mps2) << i;
    EXPECT_EQ(r.gyro_body_radps, before.gyro_body_radps) << i;
    EXPECT_EQ(r.roll_rad, before.roll_rad) << i;
    EXPECT_EQ(r.pitch_rad, before.pitch_rad) << i;
    EXPECT_EQ(r.yaw_rad, before.yaw_rad) << i;
    EXPECT_EQ(r.fresh, i % 2 == 0) << i;
    EXPECT_EQ(r.sample_index, before.sample_index + static_cast<uint64_t>(i / 2 + 1)) << i;
  }
}

// Saturated: gyro and accelerometer read their full scale on every axis; the attitude estimate
// turns at the railed gyro rate from its last value, one sample period per sample.
TEST(ImuFault, SaturatedRailsTheReadingsAndRunsTheAttitudeAway) {
  ImuParams p = noiseless(1);
  p.sample_period_s = 0.001;
  ImuState s = imu_initial_state(5);
  ImuTruth truth;
  truth.orientation_world_body = from_rpy(0.1, 0.2, 0.3);
  const ImuReading before = imu_step(p, s, truth);
  s.fault.mode = ImuFaultMode::kSaturated;
  s.fault.gyro_full_scale_radps = 10.0;
  s.fault.accel_full_scale_mps2 = 80.0;
  ImuReading r;
  for (int i = 0; i < 5; ++i) r = imu_step(p, s, truth);
  EXPECT_EQ(r.gyro_body_radps, Eigen::Vector3d::Constant(10.0));
  EXPECT_EQ(r.accel_body_mps2, Eigen::Vector3d::Constant(80.0));
  EXPECT_NEAR(r.roll_rad, before.roll_rad + 5 * 10.0 * 0.001, 1e-12);
  EXPECT_NEAR(r.pitch_rad, before.pitch_rad + 5 * 10.0 * 0.001, 1e-12);
}

// Drift: roll and pitch move away from the truth at the given rates; gyro and accelerometer
// stay true.
TEST(ImuFault, DriftMovesTheAttitudeOnly) {
  ImuParams p = noiseless(2);
  p.sample_period_s = 0.002;
  ImuState s = imu_initial_state(5), healthy = imu_initial_state(5);
  s.fault.mode = ImuFaultMode::kDrift;
  s.fault.roll_drift_radps = 0.5;
  s.fault.pitch_drift_radps = -0.25;
  ImuTruth truth;
  truth.orientation_world_body = from_rpy(0.05, -0.1, 0.0);
  truth.angular_velocity_body_radps = Eigen::Vector3d(0.1, 0.2, 0.3);
  ImuReading r, h;
  for (int i = 0; i < 200; ++i) {  // 100 samples, 0.2 s
    r = imu_step(p, s, truth);
    h = imu_step(p, healthy, truth);
  }
  EXPECT_NEAR(r.roll_rad - h.roll_rad, 0.5 * 0.2, 1e-9);
  EXPECT_NEAR(r.pitch_rad - h.pitch_rad, -0.25 * 0.2, 1e-9);
  EXPECT_EQ(r.gyro_body_radps, h.gyro_body_radps);
  EXPECT_EQ(r.accel_body_mps2, h.accel_body_mps2);
}

// Noisy: the extra noise has the requested sigma on a noiseless IMU, comes from its own
// stream (the IMU's own noise is unchanged by it) and is the same for the same seed.
TEST(ImuFault, NoisyAddsTheRequestedSigmaReproducibly) {
  ImuParams p = noiseless();
  ImuFaultParams f;
  f.mode = ImuFaultMode::kNoisy;
  f.accel_noise_mps2 = 1.0;
  f.gyro_noise_radps = 5.0 * kPi / 180;
  f.orientation_noise_rad = 3.0 * kPi / 180;
  ImuState s = imu_initial_state(9), same = imu_initial_state(9), other = imu_initial_state(10);
  s.fault = same.fault = other.fault = f;
  constexpr int kSamples = 20000;
  double accel_sq = 0, gyro_sq = 0, roll_sq = 0, yaw_sq = 0;
  int same_as_other = 0;
  for (int i = 0; i < kSamples; ++i) {
    const ImuReading r = imu_step(p, s, ImuTruth{});
    const ImuReading q = imu_step(p, same, ImuTruth{});
    ASSERT_EQ(r.gyro_body_radps, q.gyro_body_radps);
    ASSERT_EQ(r.yaw_rad, q.yaw_rad);
    same_as_other += r.gyro_body_radps.x() == imu_step(p, other, ImuTruth{}).gyro_body_radps.x();
    accel_sq += (r.accel_body_mps2 - Eigen::Vector3d(0, 0, 9.81)).squaredNorm() / 3;
    gyro_sq += r.gyro_body_radps.squaredNorm() / 3;
    roll_sq += r.roll_rad * r.roll_rad;
    yaw_sq += r.yaw_rad * r.yaw_rad;
  }
  EXPECT_EQ(same_as_other, 0);
  EXPECT_NEAR(std::sqrt(accel_sq / kSamples), f.accel_noise_mps2, 0.05 * f.accel_noise_mps2);
  EXPECT_NEAR(std::sqrt(gyro_sq / kSamples), f.gyro_noise_radps, 0.05 * f.gyro_noise_radps);
  EXPECT_NEAR(std::sqrt(roll_sq / kSamples), f.orientation_noise_rad, 0.05 * f.orientation_noise_rad);
  EXPECT_NEAR(std::sqrt(yaw_sq / kSamples), f.orientation_noise_rad, 0.05 * f.orientation_noise_rad);

  // The IMU's own noise draws the same numbers with the fault on (its own stream untouched):
  // own + extra minus the extra alone is the own noise.
  ImuParams noisy = noiseless();
  noisy.gyro_noise_radps = 0.002;
  ImuState healthy = imu_initial_state(9), faulty = imu_initial_state(9), extra_only = imu_initial_state(9);
  faulty.fault = extra_only.fault = f;
  for (int i = 0; i < 100; ++i) {
    const double own = imu_step(noisy, healthy, ImuTruth{}).gyro_body_radps.y();
    const double both = imu_step(noisy, faulty, ImuTruth{}).gyro_body_radps.y();
    const double extra = imu_step(p, extra_only, ImuTruth{}).gyro_body_radps.y();
    ASSERT_NEAR(both - extra, own, 1e-15) << i;
  }
}

}  // namespace
}  // namespace hyperdog::sim
