#pragma once
// Test fixtures: the README schema's RDS5160 / PCA9685 / paw / battery numbers as spec
// structs, so the actuator tests exercise the same builders as the run.

#include "sim/actuators/actuator_params.hpp"
#include "sim/model/twin_spec.hpp"

namespace hyperdog::sim::test {

inline ServoTypeSpec rds5160_type(bool current_limit_enabled = false) {
  ServoTypeSpec t;
  t.name = "RDS5160";
  t.stall_torque_Nm = 7.0;
  t.no_load_speed_s_per_60deg = 0.15;
  t.nominal_voltage_V = 8.4;
  t.idle_current_A = 0.15;
  t.current_limit_A = 2.5;
  t.current_limit_enabled = current_limit_enabled;
  t.deadband_deg = 0.3;
  t.full_drive_error_deg = 4.0;
  t.gear_friction_Nm = 0.05;
  t.pot_resolution_deg = 0.25;
  t.mass_kg = 0.150;
  return t;
}

inline PwmSpec pca9685_50Hz() {
  PwmSpec p;
  p.chip = "PCA9685";
  p.oscillator_Hz = 25e6;
  p.frequency_Hz = 50;
  p.resolution_counts = 4096;
  return p;
}

inline ServoSpec hip_servo(int direction = 1) {
  ServoSpec s;
  s.joint = "FR_hip_joint";
  s.type = "RDS5160";
  s.channel = 0;
  s.center_us = 1500;
  s.us_per_deg = 7.4074;
  s.center_deg = 0;
  s.direction = direction;
  s.min_us = 500;
  s.max_us = 2500;
  return s;
}

inline ServoParams rds5160_params(bool current_limit_enabled = false) {
  return servo_params_from(rds5160_type(current_limit_enabled), hip_servo(), pca9685_50Hz());
}

inline PawSpec paper_paw(double damping_Ns_per_m = 150, double stop_stiffness_N_per_m = 2e6) {
  PawSpec p;
  p.joint = "FR_paw_joint";
  p.preload_N = 148;
  p.stiffness_N_per_m = 10000;
  p.travel_m = 0.010;
  p.damping_Ns_per_m = damping_Ns_per_m;
  p.stop_stiffness_N_per_m = stop_stiffness_N_per_m;
  return p;
}

inline BatteryParams paper_battery() {
  BatterySpec b;
  b.capacity_Ah = 8.8;
  b.full_V = 8.4;
  b.empty_V = 6.4;
  b.internal_resistance_ohm = 0.06;
  b.initial_soc = 1.0;
  b.cutoff_V = 6.4;
  return battery_params_from(b);
}

// The model file's <electronics>: Jetson Nano 5 W mode, MCU board 0.4 W, peripherals 0.2 W,
// regulators 87 % efficient.
inline ElectronicsParams typical_electronics() {
  ElectronicsSpec e;
  e.computer_W = 5.0;
  e.mcu_W = 0.4;
  e.peripherals_W = 0.2;
  e.regulator_efficiency = 0.87;
  return electronics_params_from(e);
}

}  // namespace hyperdog::sim::test
