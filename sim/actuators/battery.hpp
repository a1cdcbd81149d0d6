#pragma once
// The 2S Li-ion pack feeding the servos and, through regulators, the electronics:
// open-circuit voltage from the state of charge, a series internal resistance, charge
// counting, the electronics' constant-power load, and the charge usable down to the cut-off.

namespace hyperdog::sim {

/// Constant battery parameters (from <battery>).
struct BatteryParams {
  double capacity_Ah = 0;              // charge from SOC 1 to SOC 0 [A·h]
  double full_V = 0;                   // open-circuit voltage at SOC 1 [V]
  double empty_V = 0;                  // open-circuit voltage at SOC 0 [V]
  double internal_resistance_ohm = 0;  // pack series resistance [ohm]
  double initial_soc = 1;              // state of charge at the start, 0..1
  double cutoff_V = 0;                 // terminal voltage at which the pack's protection cuts off [V]
};

/// The electronics the pack feeds besides the servos (from <electronics>): constant power at
/// the regulators' outputs, drawn from the pack through the regulators' efficiency.
struct ElectronicsParams {
  double computer_W = 0;            // onboard computer (Jetson Nano in a power mode) [W]
  double mcu_W = 0;                 // MCU board (STM32F4 Discovery) [W]
  double peripherals_W = 0;         // IMU, PWM driver, the 12 current sensors together [W]
  double regulator_efficiency = 1;  // buck converters to 5 V / 3.3 V, (0, 1]
};

/// Power the electronics take from the pack [W]: their loads over the regulators' efficiency.
double electronics_pack_W(const ElectronicsParams& e);

/// Current the electronics draw from the pack at terminal voltage `terminal_V` [A] (constant
/// power: more current as the voltage sags; 0 at 0 V, where nothing would run).
double electronics_current_A(const ElectronicsParams& e, double terminal_V);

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

/// The lowest state of charge the pack can be used to at a steady `current_A`: where the
/// terminal voltage OCV(soc) - I R falls to cutoff_V (0 when it never does above SOC 0).
double battery_cutoff_soc(const BatteryParams& p, double current_A);

/// Charge usable from state of charge `soc` down to the cut-off at a steady `current_A` [A·h].
double battery_usable_charge_Ah(const BatteryParams& p, double soc, double current_A);

/// Minutes a full pack (SOC initial_soc) lasts at a steady `current_A` down to the cut-off;
/// 0 for a current <= 0.
double battery_runtime_min(const BatteryParams& p, double current_A);

/// One step: returns the terminal voltage at `current_A` (from the SOC at the start of the
/// step), then draws current_A * dt_s from the charge. Allocates nothing.
double battery_step(const BatteryParams& p, BatteryState& s, double current_A, double dt_s);

}  // namespace hyperdog::sim
