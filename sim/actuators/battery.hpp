#pragma once
// The 2S Li-ion pack feeding all servos: open-circuit voltage from the state of charge,
// a series internal resistance, and charge counting.

namespace hyperdog::sim {

/// Constant battery parameters (from <battery>).
struct BatteryParams {
  double capacity_Ah = 0;              // charge from SOC 1 to SOC 0 [A·h]
  double full_V = 0;                   // open-circuit voltage at SOC 1 [V]
  double empty_V = 0;                  // open-circuit voltage at SOC 0 [V]
  double internal_resistance_ohm = 0;  // pack series resistance [ohm]
  double initial_soc = 1;              // state of charge at the start, 0..1
};

/// Mutable battery state.
struct BatteryState {
  double soc = 1;              // state of charge, 0..1 (clamped at 0: a BMS would cut off)
  double charge_drawn_Ah = 0;  // net charge drawn since the start [A·h]
};

/// The state at the start of a run.
BatteryState battery_initial_state(const BatteryParams& p);

/// Open-circuit voltage at a state of charge [V]: a typical Li-ion (NMC) rest-voltage curve,
/// scaled so that OCV(0) = empty_V and OCV(1) = full_V, piecewise linear in between.
double battery_ocv_V(const BatteryParams& p, double soc);

/// Terminal voltage while delivering `current_A` (> 0 discharging): OCV(soc) - I * R, >= 0.
double battery_terminal_V(const BatteryParams& p, const BatteryState& s, double current_A);

/// One step: returns the terminal voltage at `current_A` (from the SOC at the start of the
/// step), then draws current_A * dt_s from the charge. Allocates nothing.
double battery_step(const BatteryParams& p, BatteryState& s, double current_A, double dt_s);

}  // namespace hyperdog::sim
