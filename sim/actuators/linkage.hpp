#pragma once
// The knee linkage, the one place in sim/ that maps joint space <-> servo space.
//
// All three servos of a leg sit on the hip link; the knee servo drives the lower leg
// through a parallelogram linkage, so its angle is the upper-leg angle plus the knee angle:
//   servo = J * joint,  J = [[1 0 0], [0 1 0], [0 1 1]]   (per leg: hip, upper, knee)
// Torques map by virtual work, sum(tau_servo * w_servo) = sum(Q * q_dot), so Q = J^T tau:
//   Q_hip = tau_hip,  Q_upper = tau_upper + tau_knee_servo,  Q_knee = tau_knee_servo.
// The same convention as hyperdog::controller::servo_from_joint (controller/servo_map.hpp,
// float); this is the double-precision twin for the physics side (a test checks they agree).

#include <array>

#include "sim/model/twin_spec.hpp"  // kNumLegs, kServosPerLeg, kNumServos

namespace hyperdog::sim {

/// Per leg [hip, upper, knee] in joint space, or [hip, upper, upper + knee] in servo space.
using LegVec3d = std::array<double, kServosPerLeg>;
/// All 12, in channel order (FR, FL, BR, BL x hip, upper, knee).
using ServoVec12d = std::array<double, kNumServos>;

/// Joint angles (or velocities) of a leg -> servo angles (or velocities).
inline constexpr LegVec3d leg_servo_from_joint(const LegVec3d& joint) {
  return {joint[0], joint[1], joint[1] + joint[2]};
}

/// Servo angles (or velocities) of a leg -> joint angles (or velocities).
inline constexpr LegVec3d leg_joint_from_servo(const LegVec3d& servo) {
  return {servo[0], servo[1], servo[2] - servo[1]};
}

/// Servo output torques of a leg [N·m] -> joint generalized torques [N·m] (Q = J^T tau).
inline constexpr LegVec3d leg_joint_torque_from_servo(const LegVec3d& servo_torque_Nm) {
  return {servo_torque_Nm[0], servo_torque_Nm[1] + servo_torque_Nm[2], servo_torque_Nm[2]};
}

namespace detail {
// Applies a per-leg map to each leg's three channels.
template <typename LegMap>
constexpr ServoVec12d map_legs(const ServoVec12d& in, LegMap leg_map) {
  ServoVec12d out{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int i = kServosPerLeg * leg;
    const LegVec3d mapped = leg_map(LegVec3d{in[i], in[i + 1], in[i + 2]});
    for (int k = 0; k < kServosPerLeg; ++k) out[i + k] = mapped[k];
  }
  return out;
}
}  // namespace detail

/// The three leg maps above over all 12 channels.
inline constexpr ServoVec12d servo_from_joint(const ServoVec12d& joint) {
  return detail::map_legs(joint, leg_servo_from_joint);
}
inline constexpr ServoVec12d joint_from_servo(const ServoVec12d& servo) {
  return detail::map_legs(servo, leg_joint_from_servo);
}
inline constexpr ServoVec12d joint_torque_from_servo(const ServoVec12d& servo_torque_Nm) {
  return detail::map_legs(servo_torque_Nm, leg_joint_torque_from_servo);
}

}  // namespace hyperdog::sim
