// Feedback beyond upstream: paw contact from servo currents and leg compression, and IMU
// levelling (keeps the body at the commanded roll/pitch on a slope).
#pragma once

#include <array>

#include "hyperdog/controller/params.hpp"

namespace hyperdog::controller {

/// Contact estimator memory.
struct ContactState {
  std::array<bool, kNumLegs> contact{};  // current estimate
  std::array<float, kNumLegs> score{};   // last score (1 = on threshold with defaults)
};

/// Update the contact estimate. Score per leg = load current (upper + knee servo, above
/// idle) / current_ref + leg compression (commanded minus measured hip-to-paw length) /
/// compression_ref; on above contact_on_score, off below contact_off_score. A leg with a
/// non-finite reading keeps its previous estimate; returns false if any reading was rejected.
bool contact_step(const ControllerParams& p, ContactState& s, const std::array<float, kNumJoints>& servo_measured_rad,
                  const std::array<float, kNumJoints>& servo_current_A,
                  const std::array<float, kNumJoints>& servo_commanded_rad);

/// IMU levelling memory: roll/pitch added to the commanded attitude (relative to the paws).
struct AttitudeState {
  float roll_correction_rad = 0;
  float pitch_correction_rad = 0;
};

/// Integrate the levelling correction: c -= (gain * (imu - target) + leak * c) * dt, clamped.
/// With `run` false the correction holds; with the feature disabled it is zero.
void attitude_step(const FeedbackParams& p, AttitudeState& s, bool run, float imu_roll_rad, float imu_pitch_rad,
                   float target_roll_rad, float target_pitch_rad, float dt_s);

/// Let the correction decay toward 0 at `rate_per_s` (an IMU not to be trusted).
void attitude_leak(AttitudeState& s, float rate_per_s, float dt_s);

}  // namespace hyperdog::controller
