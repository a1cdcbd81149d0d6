// The one place that maps joint space <-> servo space (knee linkage) and servo angle <->
// RC pulse width. The controller, the simulator's servo models and the firmware all call it.
#pragma once

#include <array>
#include <cmath>

#include "hyperdog/controller/params.hpp"

namespace hyperdog::controller {

/// Joint angles [hip, upper, knee] of one leg -> servo angles [hip, upper, upper + knee].
inline constexpr Vec3f servo_from_joint(const Vec3f& joint_rad) {
  return {joint_rad[0], joint_rad[1], joint_rad[1] + joint_rad[2]};
}

/// Servo angles [hip, upper, upper + knee] of one leg -> joint angles [hip, upper, knee].
inline constexpr Vec3f joint_from_servo(const Vec3f& servo_rad) {
  return {servo_rad[0], servo_rad[1], servo_rad[2] - servo_rad[1]};
}

/// All 12 joints -> all 12 servo channels (order FR, FL, BR, BL x [hip, upper, knee]).
inline constexpr std::array<float, kNumJoints> servo_from_joint(const std::array<float, kNumJoints>& joint_rad) {
  std::array<float, kNumJoints> servo_rad{};
  for (int i = 0; i < kNumJoints; i += 3) {
    servo_rad[i] = joint_rad[i];
    servo_rad[i + 1] = joint_rad[i + 1];
    servo_rad[i + 2] = joint_rad[i + 1] + joint_rad[i + 2];
  }
  return servo_rad;
}

/// All 12 servo channels -> all 12 joints.
inline constexpr std::array<float, kNumJoints> joint_from_servo(const std::array<float, kNumJoints>& servo_rad) {
  std::array<float, kNumJoints> joint_rad{};
  for (int i = 0; i < kNumJoints; i += 3) {
    joint_rad[i] = servo_rad[i];
    joint_rad[i + 1] = servo_rad[i + 1];
    joint_rad[i + 2] = servo_rad[i + 2] - servo_rad[i + 1];
  }
  return joint_rad;
}

/// Servo angle [rad] -> pulse width [us], clamped to [min_us, max_us]; a non-finite angle
/// gives center_us (never a NaN pulse).
inline float pulse_us_from_servo_angle(const ServoCalibration& cal, float servo_rad) {
  if (!std::isfinite(servo_rad)) return cal.center_us;
  const float pulse_us = cal.center_us + cal.direction * cal.us_per_rad * (servo_rad - cal.center_rad);
  if (pulse_us < cal.min_us) return cal.min_us;
  if (pulse_us > cal.max_us) return cal.max_us;
  return pulse_us;
}

/// Pulse width [us] -> servo angle [rad] (the inverse of the unclamped map).
inline float servo_angle_from_pulse_us(const ServoCalibration& cal, float pulse_us) {
  return cal.center_rad + (pulse_us - cal.center_us) / (cal.direction * cal.us_per_rad);
}

}  // namespace hyperdog::controller
