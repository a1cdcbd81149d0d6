#include "sim/actuators/battery.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace hyperdog::sim {

namespace {

constexpr double kSecondsPerHour = 3600.0;

// Rest voltage of a Li-ion NMC cell vs SOC (typical 18650 discharge curve at low rate,
// 3.20 V empty .. 4.20 V full), as the fraction (V - 3.20) / (4.20 - 3.20); SOC steps of 0.1
// with an extra point at 0.05 for the knee near empty.
constexpr std::array<double, 12> kOcvSoc = {0.0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
constexpr std::array<double, 12> kOcvFraction = {0.00, 0.25, 0.35, 0.43, 0.48, 0.53,
                                                 0.58, 0.64, 0.71, 0.79, 0.88, 1.00};

}  // namespace

BatteryState battery_initial_state(const BatteryParams& p) {
  BatteryState s;
  s.soc = p.initial_soc;
  return s;
}

double battery_ocv_V(const BatteryParams& p, double soc) {
  // Piecewise-linear lookup of the normalised curve
  const double x = std::clamp(soc, 0.0, 1.0);
  size_t i = 1;
  while (i + 1 < kOcvSoc.size() && kOcvSoc[i] < x) ++i;
  const double t = (x - kOcvSoc[i - 1]) / (kOcvSoc[i] - kOcvSoc[i - 1]);
  const double fraction = kOcvFraction[i - 1] + t * (kOcvFraction[i] - kOcvFraction[i - 1]);
  return p.empty_V + fraction * (p.full_V - p.empty_V);
}

double battery_terminal_V(const BatteryParams& p, const BatteryState& s, double current_A) {
  return std::max(battery_ocv_V(p, s.soc) - current_A * p.internal_resistance_ohm, 0.0);
}

double electronics_pack_W(const ElectronicsParams& e) {
  return (e.computer_W + e.mcu_W + e.peripherals_W) / e.regulator_efficiency;
}

double electronics_current_A(const ElectronicsParams& e, double terminal_V) {
  return terminal_V > 0.0 ? electronics_pack_W(e) / terminal_V : 0.0;
}

double battery_cutoff_soc(const BatteryParams& p, double current_A) {
  // The terminal voltage rises with the SOC (the OCV curve is monotonic): bisect for the SOC
  // where it equals the cut-off voltage.
  const double drop_V = std::max(current_A, 0.0) * p.internal_resistance_ohm;
  if (battery_ocv_V(p, 0.0) - drop_V >= p.cutoff_V) return 0.0;
  if (battery_ocv_V(p, 1.0) - drop_V <= p.cutoff_V) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (battery_ocv_V(p, mid) - drop_V < p.cutoff_V ? lo : hi) = mid;
  }
  return hi;
}

double battery_usable_charge_Ah(const BatteryParams& p, double soc, double current_A) {
  return std::max(soc - battery_cutoff_soc(p, current_A), 0.0) * p.capacity_Ah;
}

double battery_runtime_min(const BatteryParams& p, double current_A) {
  if (!(current_A > 0.0)) return 0.0;
  return battery_usable_charge_Ah(p, p.initial_soc, current_A) / current_A * 60.0;
}

double battery_step(const BatteryParams& p, BatteryState& s, double current_A, double dt_s) {
  const double voltage_V = battery_terminal_V(p, s, current_A);
  const double drawn_Ah = current_A * dt_s / kSecondsPerHour;
  s.charge_drawn_Ah += drawn_Ah;
  s.soc = std::clamp(s.soc - drawn_Ah / p.capacity_Ah, 0.0, 1.0);
  return voltage_V;
}

}  // namespace hyperdog::sim
