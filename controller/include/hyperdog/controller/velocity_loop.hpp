// Velocity loop: leg odometry (body velocity from the stance paws' motion in the body frame,
// through forward kinematics of the measured joint angles) plus the IMU's yaw and gyro close
// the loop on the commanded body velocity and yaw rate by trimming the stride commands the
// gait receives, and hold the heading while no turn is commanded.
#pragma once

#include <array>
#include <cstdint>

#include "hyperdog/controller/gait.hpp"
#include "hyperdog/controller/params.hpp"

namespace hyperdog::controller {

/// Paw centre of leg `geom` in the body frame for joint angles [hip, upper, knee] [m].
Vec3f leg_fk(const LegGeometry& geom, const Vec3f& joint_rad);

/// Leg odometry estimate, body frame at the body origin (level ground frame of the body).
struct OdometryState {
  std::array<Vec3f, kNumLegs> paw_prev_m{};      // measured paw positions at the previous step [m]
  std::array<float, kNumLegs> lower_prev_rad{};  // measured lower-leg angles (servo space) at the previous step [rad]
  std::array<float, kNumLegs> hip_prev_rad{};    // measured hip (abduction) joint angles at the previous step [rad]
  std::array<bool, kNumLegs> stance_prev{};      // the leg was a stance leg at the previous step
  bool have_prev = false;                        // paw_prev_m holds a measurement
  // Samples: a leg's reading is a new sample when it was read at a new time (angle_read_us).
  struct Sample {
    Vec3f paw_m{};         // paw position [m]
    float lower_rad = 0;   // lower-leg angle (servo space) [rad]
    float hip_rad = 0;     // hip (abduction) joint angle [rad]
    uint64_t time_us = 0;  // when the leg was read [us]
  };
  std::array<Sample, kNumLegs> sample{};         // each leg's last sample
  std::array<Sample, kNumLegs> sample_prev{};    // ... and the one before
  std::array<uint8_t, kNumLegs> sample_count{};  // samples held (0, 1 or 2)
  float vx_mps = 0, vy_mps = 0;                  // filtered body velocity [m/s]
  float yaw_rate_radps = 0;                      // filtered yaw rate from the legs [rad/s]
  float yaw_rad = 0;                             // heading: the IMU's, or integrated when it is invalid [rad]
  bool yaw_valid = false;                        // yaw_rad has been set
};

/// Loop memory.
struct VelocityState {
  OdometryState odom{};
  bool running = false;                  // the loop acts (walking, link normal, enabled)
  uint64_t running_since_us = 0;         // when it started acting [us]
  float trim_x_mps = 0, trim_y_mps = 0;  // integral parts of the velocity correction [m/s]
  float ref_x_mps = 0, ref_y_mps = 0;    // commanded velocity through the odometry's low-pass [m/s]
  float ref_yaw_rate_radps = 0;          // commanded yaw rate through the same low-pass [rad/s]
  float turn_i_radps = 0;                // integral part of the heading correction [rad/s]
  float heading_ref_rad = 0;             // heading held or tracked [rad]
  bool turning = false;                  // a yaw rate was commanded at the previous step
};

/// What the loop reads besides its parameters.
struct VelocityInput {
  std::array<float, kNumJoints> servo_measured_rad{};  // servo space (potentiometers)
  std::array<uint64_t, kNumLegs> angle_read_us{};      // when each leg's angles were read (0: this step) [us]
  std::array<bool, kNumLegs> contact{};                // contact estimate
  std::array<bool, kNumLegs> in_swing{};               // gait's swing flags at the previous step
  bool imu_ok = false;                                 // IMU valid and finite
  float imu_yaw_rad = 0;                               // IMU heading [rad]
  std::array<float, 3> gyro_radps{};                   // IMU body rates [rad/s]
  bool walking = false;                                // the gait runs a cyclic gait
  bool normal = false;                                 // link normal (no failsafe)
  GaitType gait_type = GaitType::kTrot;                // gait in use
  bool reach_limited = false;                          // the levelling was cut at the legs' reach (previous step)
  float ground_pitch_rad = 0;                          // fore-aft slope under the stance paws (0 if unknown) [rad]
  float dt_s = 0;                                      // time since the previous step [s]
  uint64_t time_us = 0;
};

/// Commanded body velocity: the stride command over the gait's stance time (walk strides
/// clamped as the walk gait clamps them), the turn from the side-rotation stride.
struct VelocityCommand {
  float vx_mps = 0, vy_mps = 0, yaw_rate_radps = 0;
};

/// The commanded velocity of gait command `gc` for gait `type` (zero when not walking).
VelocityCommand commanded_velocity(const GaitParams& p, GaitType type, bool walking, const GaitCommand& gc,
                                   const std::array<std::array<float, 2>, kNumLegs>& neutral_xy_m);

/// Reset: nothing measured, no correction.
void velocity_init(VelocityState& s);

/// Update the odometry and, when running, trim `gc` (step_x_m, step_y_m, turn_rad) toward
/// the commanded velocity `ref`. With the loop disabled `gc` is left as it is.
void velocity_step(const ControllerParams& p, VelocityState& s, const VelocityInput& in, const VelocityCommand& ref,
                   GaitCommand& gc);

}  // namespace hyperdog::controller
