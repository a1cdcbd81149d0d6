// IMU plausibility: a frozen, saturated or implausible IMU is detected and reported, so the
// controller stops levelling (and detecting falls) on it. Checks, each with named limits
// (ImuCheckParams):
//   frozen     every output bit-identical for frozen_time_us (real readings carry noise)
//   saturated  a gyro or accelerometer axis at its full scale for saturation_time_us
//   gyro       attitude change against the integrated gyro (leaky sum, consistency_time_us)
//   accel      attitude against the accelerometer's gravity direction (low-passed), and
//              |accel| against g while standing
//   kinematic  attitude against the plane through the stance paws (legs' forward kinematics)
//              beyond the steepest ground the robot stands on, while standing
#pragma once

#include <array>
#include <cstdint>

#include "hyperdog/controller/params.hpp"

namespace hyperdog::controller {

struct Imu;

/// Which check failed (bits of ImuCheckState::faults, ControllerOutput::imu_faults).
enum ImuFaultBits : uint8_t {
  kImuFrozen = 1u << 0,             // no variation over frozen_time_us
  kImuSaturated = 1u << 1,          // an axis at full scale
  kImuGyroMismatch = 1u << 2,       // attitude change disagrees with the integrated gyro
  kImuAccelMismatch = 1u << 3,      // attitude or |accel| disagrees with gravity
  kImuKinematicMismatch = 1u << 4,  // attitude disagrees with the stance paws' plane
};

/// What the legs say (the caller fills it from the measured servo angles and the gait).
struct ImuCheckLegs {
  std::array<Vec3f, kNumLegs> paw_body_m{};  // measured paw positions, body frame [m]
  std::array<bool, kNumLegs> stance{};       // paw on the ground and not swinging
  bool standing = false;                     // no gait running, every paw in stance
};

/// Plausibility check memory.
struct ImuCheckState {
  bool have_prev = false;       // `prev` holds a reading
  std::array<float, 9> prev{};  // previous reading: roll, pitch, yaw, gyro, accel
  uint32_t frozen_us = 0;       // time the reading has not changed [us]
  uint32_t saturated_us = 0;    // time an axis has been at full scale [us]
  float gyro_err_roll_rad = 0;  // leaky sum: attitude change minus gyro integral [rad]
  float gyro_err_pitch_rad = 0;
  float accel_err_roll_rad = 0;  // low-passed accelerometer direction minus low-passed attitude [rad]
  float accel_err_pitch_rad = 0;
  float accel_norm_mps2 = 0;                // low-passed |accel| [m/s^2] (0: not started)
  bool gravity_started = false;             // gravity_lp1/2 hold readings
  std::array<float, 5> gravity_lp1{};       // accel xyz, roll, pitch: first low-pass stage
  std::array<float, 5> gravity_lp2{};       // second stage (the compared values)
  uint8_t failing = 0;                      // checks failing at this step (ImuFaultBits)
  uint8_t faults = 0;                       // reported: every check failed since the last recovery
  uint32_t good_us = 0;                     // time every check has passed since a fault [us]
  std::array<float, 2> kinematic_rp_rad{};  // last roll, pitch from the stance paws [rad]
  bool kinematic_valid = false;             // standing, and the stance paws gave a plane
};

/// Paw positions in the body frame from measured servo angles (forward kinematics of each leg).
void paw_positions_from_servos(const ControllerParams& p, const std::array<float, kNumJoints>& servo_rad,
                               std::array<Vec3f, kNumLegs>& paw_body_m);

/// Roll and pitch of the ground under the stance paws, seen from the body (the plane's normal
/// n in the body frame: roll = atan2(n_y, n_z), pitch = asin(-n_x), the IMU's convention).
/// False with fewer than three stance paws.
bool stance_plane_roll_pitch(const ImuCheckLegs& legs, float& roll_rad, float& pitch_rad);

/// One check step over `dt_us` with a finite reading `imu`. Returns true while the IMU is
/// plausible: no check has failed, or every check has passed for recover_time_us since.
/// With the check disabled it always returns true and reports nothing.
bool imu_check_step(const ImuCheckParams& p, ImuCheckState& s, const Imu& imu, const ImuCheckLegs& legs,
                    uint32_t dt_us);

}  // namespace hyperdog::controller
