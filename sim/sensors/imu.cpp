#include "sim/sensors/imu.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "sim/model/twin_spec.hpp"

namespace hyperdog::sim {

namespace {

// Wraps an angle to (-pi, pi].
double wrap_angle(double a) {
  const double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a + std::numbers::pi, two_pi);
  if (a <= 0.0) a += two_pi;
  return a - std::numbers::pi;
}

}  // namespace

Eigen::Vector3d roll_pitch_yaw_from(const Eigen::Quaterniond& orientation_world_body) {
  const Eigen::Matrix3d r = orientation_world_body.normalized().toRotationMatrix();
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return {roll, pitch, yaw};
}

ImuState imu_initial_state(uint64_t seed) {
  ImuState s;
  s.rng = make_rng_stream(seed, component_id("imu"));
  s.fault_rng = make_rng_stream(seed, component_id("imu_fault"));
  return s;
}

ImuReading imu_step(const ImuParams& p, ImuState& s, const ImuTruth& truth) {
  // Hold between samples
  if (s.steps_to_sample > 0) {
    --s.steps_to_sample;
    s.held.fresh = false;
    return s.held;
  }
  s.steps_to_sample = p.steps_per_sample - 1;
  ImuReading& r = s.held;

  // A stuck IMU: the sample arrives with every value as it was
  if (s.fault.mode == ImuFaultMode::kStuck) {
    ++r.sample_index;
    r.fresh = true;
    return r;
  }

  // A saturated IMU: railed readings; the attitude estimate integrates the railed gyro
  if (s.fault.mode == ImuFaultMode::kSaturated) {
    const double fs = s.fault.gyro_full_scale_radps;
    r.accel_body_mps2.setConstant(s.fault.accel_full_scale_mps2);
    r.gyro_body_radps.setConstant(fs);
    r.roll_rad = wrap_angle(r.roll_rad + fs * p.sample_period_s);
    r.pitch_rad = std::clamp(r.pitch_rad + fs * p.sample_period_s, -std::numbers::pi / 2, std::numbers::pi / 2);
    r.yaw_rad = wrap_angle(r.yaw_rad + fs * p.sample_period_s);
    ++r.sample_index;
    r.fresh = true;
    return r;
  }

  // Accelerometer: specific force in the body frame; gyroscope: body rates
  const Eigen::Matrix3d world_from_body = truth.orientation_world_body.normalized().toRotationMatrix();
  r.accel_body_mps2 = world_from_body.transpose() * (truth.linear_acceleration_world_mps2 - p.gravity_world_mps2);
  r.gyro_body_radps = truth.angular_velocity_body_radps;
  for (int i = 0; i < 3; ++i) r.accel_body_mps2[i] += p.accel_noise_mps2 * rng_normal(s.rng);
  for (int i = 0; i < 3; ++i) r.gyro_body_radps[i] += p.gyro_noise_radps * rng_normal(s.rng);

  // Orientation estimate of the board: true Euler angles plus noise
  const Eigen::Vector3d rpy = roll_pitch_yaw_from(truth.orientation_world_body);
  double roll = rpy[0] + p.orientation_noise_rad * rng_normal(s.rng);
  double pitch = rpy[1] + p.orientation_noise_rad * rng_normal(s.rng);
  double yaw = rpy[2] + p.orientation_noise_rad * rng_normal(s.rng);

  // A noisy IMU: extra white noise from the fault's stream
  if (s.fault.mode == ImuFaultMode::kNoisy) {
    const ImuFaultParams& f = s.fault;
    for (int i = 0; i < 3; ++i) r.accel_body_mps2[i] += f.accel_noise_mps2 * rng_normal(s.fault_rng);
    for (int i = 0; i < 3; ++i) r.gyro_body_radps[i] += f.gyro_noise_radps * rng_normal(s.fault_rng);
    roll += f.orientation_noise_rad * rng_normal(s.fault_rng);
    pitch += f.orientation_noise_rad * rng_normal(s.fault_rng);
    yaw += f.orientation_noise_rad * rng_normal(s.fault_rng);
  }
  // A drifting attitude estimate
  if (s.fault.mode == ImuFaultMode::kDrift) {
    s.drift_rad += Eigen::Vector2d(s.fault.roll_drift_radps, s.fault.pitch_drift_radps) * p.sample_period_s;
    roll += s.drift_rad[0];
    pitch += s.drift_rad[1];
  }
  r.roll_rad = wrap_angle(roll);
  r.pitch_rad = std::clamp(pitch, -std::numbers::pi / 2, std::numbers::pi / 2);
  r.yaw_rad = wrap_angle(yaw);

  ++r.sample_index;
  r.fresh = true;
  return r;
}

ImuParams imu_params_from(const ImuSpec& spec, double physics_dt_s, const Eigen::Vector3d& gravity_world_mps2) {
  constexpr double kRatioTolerance = 1e-6;  // relative slack on "integer number of steps"
  const double ratio = 1.0 / (spec.rate_Hz * physics_dt_s);
  const double steps = std::round(ratio);
  if (steps < 1.0 || std::abs(ratio - steps) > kRatioTolerance * ratio) {
    throw_model_error(spec.source, "attribute 'rate_Hz' = " + std::to_string(spec.rate_Hz) +
                                       ": the IMU period must be a whole number of physics steps of " +
                                       std::to_string(physics_dt_s) + " s");
  }
  ImuParams p;
  p.steps_per_sample = static_cast<int>(steps);
  p.accel_noise_mps2 = spec.accel_noise_mps2;
  p.gyro_noise_radps = spec.gyro_noise_radps;
  p.orientation_noise_rad = spec.orientation_noise_rad;
  p.gravity_world_mps2 = gravity_world_mps2;
  p.sample_period_s = steps * physics_dt_s;
  return p;
}

}  // namespace hyperdog::sim
