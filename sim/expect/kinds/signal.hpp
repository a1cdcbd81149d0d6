#pragma once
// `signal`: a statistic of a base, battery or command signal over the window, within bounds
// (scenarios/README.md, "expect").

#include <array>
#include <cstdint>
#include <string>

#include "sim/expect/expectation.hpp"

namespace hyperdog::sim {

/// The name's suffix is the unit.
enum class ExpectSignal : uint8_t {
  kX,  // base origin, world [m]
  kY,
  kZ,
  kHeight,  // base origin above the terrain under it [m]
  kRoll,    // base attitude, R = Rz·Ry·Rx [deg]
  kPitch,
  kYaw,
  kTilt,  // body z from world z [deg]
  kVx,    // base origin velocity, world frame [m/s]
  kVy,
  kVz,
  kSpeed,           // horizontal speed [m/s]
  kYawRate,         // world z angular rate [deg/s]
  kLinkZ,           // a named link's origin above the terrain under it [m] (`link:`)
  kBatteryV,        // twin battery: terminal voltage [V]
  kBatterySoc,      // state of charge, 0..1
  kBatteryCurrent,  // total servo current [A]
  kEnergy,          // drawn since the start [J]
  kCmdVx,           // controller's body velocity command [m/s]
  kCmdVy,
  kCmdYawRate,  // [deg/s]
};
// clang-format off
inline constexpr std::array<const char*, 21> kExpectSignalNames = {
    "x_m", "y_m", "z_m", "height_m", "roll_deg", "pitch_deg", "yaw_deg", "tilt_deg",
    "vx_mps", "vy_mps", "vz_mps", "speed_mps", "yaw_rate_dps", "link_z_m",
    "battery_V", "battery_soc", "battery_current_A", "energy_J",
    "cmd_vx_mps", "cmd_vy_mps", "cmd_yaw_rate_dps"};
inline constexpr std::array<const char*, 21> kExpectSignalUnits = {
    "m", "m", "m", "m", "deg", "deg", "deg", "deg",
    "m/s", "m/s", "m/s", "m/s", "deg/s", "m",
    "V", "", "A", "J",
    "m/s", "m/s", "deg/s"};
// clang-format on
static_assert(kExpectSignalNames.size() == static_cast<size_t>(ExpectSignal::kCmdYawRate) + 1);
inline const char* to_string(ExpectSignal s) {
  return kExpectSignalNames[static_cast<size_t>(s)];
}
constexpr bool signal_needs_twin(ExpectSignal s) {
  return s >= ExpectSignal::kBatteryV && s <= ExpectSignal::kEnergy;
}
constexpr bool signal_needs_controller(ExpectSignal s) {
  return s >= ExpectSignal::kCmdVx;
}

enum class ExpectStat : uint8_t { kMax, kMin, kMean, kFinal };
inline constexpr std::array<const char*, 4> kExpectStatNames = {"max", "min", "mean", "final"};
static_assert(kExpectStatNames.size() == static_cast<size_t>(ExpectStat::kFinal) + 1);
inline const char* to_string(ExpectStat s) {
  return kExpectStatNames[static_cast<size_t>(s)];
}

struct SignalParams final : ExpectationParams {
  ExpectSignal signal = ExpectSignal::kX;
  ExpectStat stat = ExpectStat::kMax;
  Bounds bounds;     // min, max, in the signal's unit
  std::string link;  // link_z_m: the link's name
};

}  // namespace hyperdog::sim
