#include "sim/actuators/servo.hpp"

#include <algorithm>
#include <cmath>

namespace hyperdog::sim {

MotorConstants derive_motor_constants(double stall_torque_Nm, double no_load_speed_radps, double voltage_V) {
  MotorConstants m;
  m.torque_constant_Nm_per_A = voltage_V / no_load_speed_radps;
  m.winding_resistance_ohm = voltage_V * voltage_V / (stall_torque_Nm * no_load_speed_radps);
  return m;
}

void servo_set_pulse(const ServoParams& p, ServoState& s, float pulse_us) {
  // PCA9685 quantization: what leaves the chip
  s.pulse_counts = pwm_counts_from_us(p.pwm, pulse_us);
  s.pulse_us = pwm_us_from_counts(p.pwm, s.pulse_counts);
  s.has_signal = s.pulse_counts > 0;
  if (!s.has_signal) return;

  // Servo input stage: clamp to the accepted range, then calibration to a servo angle
  const double seen_us = std::clamp(static_cast<double>(s.pulse_us), p.min_us, p.max_us);
  s.target_rad = p.center_rad + p.direction * (seen_us - p.center_us) / p.us_per_rad;
}

void servo_set_fault(ServoState& s, ServoFaultMode mode, double angle_rad, double torque_scale) {
  s.fault = mode;
  s.fault_torque_scale = mode == ServoFaultMode::kWeak ? torque_scale : 1.0;
  s.stuck_angle_rad = angle_rad;
}

ServoOutput servo_step(const ServoParams& p, ServoState& s, double angle_rad, double velocity_radps, double supply_V,
                       double dt_s) {
  ServoOutput out;
  out.target_rad = s.target_rad;
  const double kt = p.torque_constant_Nm_per_A;
  // Faults: a weak servo's higher winding path resistance; a stuck one's motor stalled behind the jam
  const double r =
      s.fault == ServoFaultMode::kWeak ? p.winding_resistance_ohm / s.fault_torque_scale : p.winding_resistance_ohm;
  const double motor_velocity_radps = s.fault == ServoFaultMode::kStuck ? 0.0 : velocity_radps;
  const double supply = std::max(supply_V, 0.0);

  if (s.has_signal && s.fault != ServoFaultMode::kDead) {
    // Position loop: deadband, then proportional drive saturating at full supply voltage
    const double error = s.target_rad - angle_rad;
    const double excess = std::abs(error) - p.deadband_rad;
    if (excess > 0.0) {
      const double span = p.full_drive_error_rad - p.deadband_rad;
      out.drive = std::copysign(std::min(excess / span, 1.0), error);
    }

    // DC motor: terminal voltage drive * V against back-EMF ke * w, through R
    const double back_emf_V = kt * motor_velocity_radps;
    double terminal_V = out.drive * supply;
    out.motor_current_A = (terminal_V - back_emf_V) / r;
    out.damping_Nms_per_rad = kt * kt / r;

    // Optional current limit: the driver lowers the terminal voltage to hold the limit
    if (p.current_limit_enabled && std::abs(out.motor_current_A) > p.current_limit_A) {
      out.motor_current_A = std::copysign(p.current_limit_A, out.motor_current_A);
      terminal_V = std::clamp(r * out.motor_current_A + back_emf_V, -supply, supply);
      out.damping_Nms_per_rad = 0.0;
    }
    out.torque_Nm = kt * out.motor_current_A;

    // Supply side of the H-bridge: power balance, V_supply * I = V_terminal * I_motor
    if (supply > 0.0) out.current_A = terminal_V * out.motor_current_A / supply;
  }

  if (s.fault == ServoFaultMode::kStuck) {
    // The jam carries the output (the motor's torque goes into it): a stiff spring-damper at
    // the jam angle, damped like the motor's back-EMF (kt^2 / R = stall / w0), bounded
    const double stiffness = p.stall_torque_Nm / kStuckDeflectionAtStall_rad;
    const double damping = p.stall_torque_Nm / p.no_load_speed_radps;
    const double limit = kStuckTorqueLimitStalls * p.stall_torque_Nm;
    const double hold = -stiffness * (angle_rad - s.stuck_angle_rad) - damping * velocity_radps;
    out.torque_Nm = std::clamp(hold, -limit, limit);
    out.damping_Nms_per_rad = std::abs(hold) < limit ? damping : 0.0;
  } else {
    // Gear friction, Coulomb smoothed around zero speed
    const double speed_scale = std::abs(velocity_radps) + p.friction_smoothing_radps;
    out.torque_Nm -= p.gear_friction_Nm * velocity_radps / speed_scale;
    out.damping_Nms_per_rad += p.gear_friction_Nm * p.friction_smoothing_radps / (speed_scale * speed_scale);
  }

  // Idle current (none when unpowered) and the energy account
  if (s.fault != ServoFaultMode::kDead) out.current_A += p.idle_current_A;
  s.energy_J += supply * out.current_A * dt_s;
  return out;
}

}  // namespace hyperdog::sim
