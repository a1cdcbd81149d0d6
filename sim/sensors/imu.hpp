#pragma once
// The body IMU (10-DoF board: accelerometer, gyroscope, and the board's orientation
// estimate). Sampled every `steps_per_sample` physics steps, held in between; white
// Gaussian noise per sample from the IMU's own random stream.

#include <Eigen/Geometry>
#include <cstdint>

#include "sim/sensors/rng.hpp"

namespace hyperdog::sim {

struct ImuSpec;

/// Constant IMU parameters (built by imu_params_from).
struct ImuParams {
  int steps_per_sample = 1;                         // physics steps per IMU sample (rate = 1 / (this * dt))
  double accel_noise_mps2 = 0;                      // 1 sigma per axis [m/s^2]
  double gyro_noise_radps = 0;                      // 1 sigma per axis [rad/s]
  double orientation_noise_rad = 0;                 // 1 sigma per Euler angle [rad]
  Eigen::Vector3d gravity_world_mps2{0, 0, -9.81};  // the physics world's gravity [m/s^2]
  double sample_period_s = 0.002;                   // steps_per_sample x physics dt [s]
};

/// The true state the IMU sees (the physics fills it every step).
struct ImuTruth {
  Eigen::Quaterniond orientation_world_body = Eigen::Quaterniond::Identity();  // (w, x, y, z), world <- body
  Eigen::Vector3d angular_velocity_body_radps = Eigen::Vector3d::Zero();       // body frame [rad/s]
  Eigen::Vector3d linear_acceleration_world_mps2 = Eigen::Vector3d::Zero();    // of the IMU point, world [m/s^2]
};

/// One IMU reading.
struct ImuReading {
  Eigen::Vector3d accel_body_mps2 = Eigen::Vector3d::Zero();  // specific force R^T (a - g), body [m/s^2]
  Eigen::Vector3d gyro_body_radps = Eigen::Vector3d::Zero();  // angular velocity, body [rad/s]
  double roll_rad = 0;                                        // R = Rz(yaw) Ry(pitch) Rx(roll), world <- body
  double pitch_rad = 0;                                       // in [-pi/2, pi/2]
  double yaw_rad = 0;                                         // in (-pi, pi]
  uint64_t sample_index = 0;                                  // samples taken so far, this one included
  bool fresh = false;                                         // true on the step that took this sample
};

/// IMU faults (scenario `imu_fault`). kNone is the healthy IMU, bit-identical to one that
/// never had a fault.
enum class ImuFaultMode {
  kNone,
  kStuck,      // every output keeps its last value (samples still arrive, unchanged)
  kNoisy,      // extra white noise on top of the IMU's own, from the fault's own stream
  kSaturated,  // gyro and accelerometer railed at +full scale on every axis; the board's
               // attitude estimate integrates the railed gyro
  kDrift,      // the board's roll and pitch drift at constant rates; gyro and accel stay true
};

struct ImuFaultParams {
  ImuFaultMode mode = ImuFaultMode::kNone;
  double accel_noise_mps2 = 0;       // kNoisy: extra 1 sigma per axis [m/s^2]
  double gyro_noise_radps = 0;       // kNoisy: [rad/s]
  double orientation_noise_rad = 0;  // kNoisy: per Euler angle [rad]
  double gyro_full_scale_radps = 0;  // kSaturated: the railed gyro reading [rad/s]
  double accel_full_scale_mps2 = 0;  // kSaturated: the railed accelerometer reading [m/s^2]
  double roll_drift_radps = 0;       // kDrift: roll estimate drift [rad/s]
  double pitch_drift_radps = 0;      // kDrift: pitch estimate drift [rad/s]
};

/// Mutable IMU state.
struct ImuState {
  RngStream rng;                                        // the IMU's stream
  int steps_to_sample = 0;                              // physics steps until the next sample (0: sample now)
  ImuReading held;                                      // the last sample
  ImuFaultParams fault;                                 // a fault in effect (set by the scenario)
  RngStream fault_rng;                                  // the fault noise's stream, apart from the IMU's own
  Eigen::Vector2d drift_rad = Eigen::Vector2d::Zero();  // kDrift: roll, pitch offset so far [rad]
};

/// The state at the start of a run: stream component_id("imu") of `seed`, first sample on
/// the first step; the fault noise draws from stream component_id("imu_fault").
ImuState imu_initial_state(uint64_t seed);

/// Call once per physics step. Returns the held reading (fresh on sampling steps).
/// Allocates nothing.
ImuReading imu_step(const ImuParams& p, ImuState& s, const ImuTruth& truth);

/// Roll, pitch, yaw (R = Rz(yaw) Ry(pitch) Rx(roll)) of a world <- body rotation [rad].
Eigen::Vector3d roll_pitch_yaw_from(const Eigen::Quaterniond& orientation_world_body);

/// IMU parameters from <imu> for a physics step dt_s; the IMU period must be an integer
/// number of physics steps (else ModelError).
ImuParams imu_params_from(const ImuSpec& spec, double physics_dt_s, const Eigen::Vector3d& gravity_world_mps2);

}  // namespace hyperdog::sim
