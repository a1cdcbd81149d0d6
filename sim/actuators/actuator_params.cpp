#include "sim/actuators/actuator_params.hpp"

namespace hyperdog::sim {

namespace {
constexpr double kSixtyDeg_rad = 60.0 * kRadPerDeg;
}  // namespace

PwmParams pwm_params_from(const PwmSpec& spec) {
  return make_pwm_params(spec.oscillator_Hz, spec.frequency_Hz, spec.resolution_counts);
}

ServoParams servo_params_from(const ServoTypeSpec& type, const ServoSpec& servo, const PwmSpec& pwm) {
  ServoParams p;
  // Command path
  p.pwm = pwm_params_from(pwm);
  p.center_us = servo.center_us;
  p.us_per_rad = servo.us_per_deg / kRadPerDeg;
  p.center_rad = servo.center_deg * kRadPerDeg;
  p.direction = servo.direction;
  p.min_us = servo.min_us;
  p.max_us = servo.max_us;
  // Position loop
  p.deadband_rad = type.deadband_deg * kRadPerDeg;
  p.full_drive_error_rad = type.full_drive_error_deg * kRadPerDeg;
  // Motor: keep stall torque and no-load speed, derive kt = ke and R
  p.nominal_voltage_V = type.nominal_voltage_V;
  p.stall_torque_Nm = type.stall_torque_Nm;
  p.no_load_speed_radps = kSixtyDeg_rad / type.no_load_speed_s_per_60deg;
  const MotorConstants motor = derive_motor_constants(p.stall_torque_Nm, p.no_load_speed_radps, p.nominal_voltage_V);
  p.torque_constant_Nm_per_A = motor.torque_constant_Nm_per_A;
  p.winding_resistance_ohm = motor.winding_resistance_ohm;
  // Current and friction
  p.idle_current_A = type.idle_current_A;
  p.current_limit_enabled = type.current_limit_enabled;
  p.current_limit_A = type.current_limit_A;
  p.gear_friction_Nm = type.gear_friction_Nm;
  return p;
}

std::array<ServoParams, kNumServos> servo_params_from(const TwinSpec& spec) {
  std::array<ServoParams, kNumServos> params{};
  for (const ServoSpec& servo : spec.servos) {
    params[servo.channel] = servo_params_from(spec.type_of(servo), servo, spec.pwm);
  }
  return params;
}

BatteryParams battery_params_from(const BatterySpec& spec) {
  BatteryParams p;
  p.capacity_Ah = spec.capacity_Ah;
  p.full_V = spec.full_V;
  p.empty_V = spec.empty_V;
  p.internal_resistance_ohm = spec.internal_resistance_ohm;
  p.initial_soc = spec.initial_soc;
  p.cutoff_V = spec.cutoff_V;
  return p;
}

ElectronicsParams electronics_params_from(const ElectronicsSpec& spec) {
  ElectronicsParams p;
  p.computer_W = spec.computer_W;
  p.mcu_W = spec.mcu_W;
  p.peripherals_W = spec.peripherals_W;
  p.regulator_efficiency = spec.regulator_efficiency;
  return p;
}

}  // namespace hyperdog::sim
