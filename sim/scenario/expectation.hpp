#pragma once
// What a scenario expects of its run (scenarios/README.md, "expect"): each expectation is a
// metric computed over the run (or a time window of it) and a bound it must meet.
// Bounds are kept in the unit their key names (max_deg in degrees, max_m in metres, ...).

#include <array>
#include <cstdint>
#include <string>

namespace hyperdog::sim {

/// Expectation kinds; kExpectKindNames spells them as in the scenario file.
enum class ExpectKind : uint8_t {
  kNoFall,             // the base never touches anything and the tilt stays <= fall_tilt_deg
  kDistance,           // base displacement over the window (along a heading, or horizontal)
  kHeadingChange,      // unwrapped yaw change over the window [deg]
  kHeight,             // base height above the terrain under it, at every step [m]
  kMaxTilt,            // angle between body z and world z [deg]
  kMaxStanceSlip,      // contact-point slip of one paw in one stance phase [m]
  kMaxTrackingError,   // |servo target - servo angle| (PD models: |hold target - joint|) [deg]
  kMaxPawCompression,  // paw spring compression [m]
  kMaxServoCurrent,    // |supply current| of any single servo [A]
  kEvent,              // an event happens within within_s of a trigger
  kSignal,             // a statistic of a base/battery/command signal within bounds
};
// clang-format off
inline constexpr std::array<const char*, 11> kExpectKindNames = {
    "no_fall", "distance", "heading_change", "height", "max_tilt", "max_stance_slip",
    "max_tracking_error", "max_paw_compression", "max_servo_current", "event", "signal"};
// clang-format on

/// Events of `event` expectations (documented in scenarios/README.md, "expect").
enum class ExpectEvent : uint8_t {
  kFailsafe,      // controller failsafe state is not normal
  kLinkHold,      // controller failsafe link hold or link lost
  kLinkLost,      // controller failsafe link lost
  kFallDetected,  // the controller's fall detection (fall_detected or failsafe fallen)
  kServosOff,     // the controller's servo outputs are disabled
  kActive,        // teleop active (Start toggled on)
  kWalking,       // a cyclic gait is running
  kNotWalking,    // no cyclic gait is running
  kFallen,        // physical fall: the no_fall condition is violated
  kStopped,       // base at rest (speed, yaw rate, no swinging leg), held kStoppedHold_s
  kStanding,      // stopped, upright and every paw on the ground, held kStoppedHold_s
};
inline constexpr std::array<const char*, 11> kExpectEventNames = {
    "failsafe", "link_hold",   "link_lost", "fall_detected", "servos_off", "active",
    "walking",  "not_walking", "fallen",    "stopped",       "standing"};
/// Whether an event reads the controller's output (needs the controller drive).
constexpr bool event_needs_controller(ExpectEvent e) {
  return e <= ExpectEvent::kNotWalking;
}

/// `stopped`: horizontal base speed and |yaw rate| below these, no leg in swing, held this long.
inline constexpr double kStoppedSpeed_mps = 0.05;
inline constexpr double kStoppedYawRate_radps = 0.1;
inline constexpr double kStoppedHold_s = 0.3;
/// `standing`: stopped with tilt below this and every contact link loaded (> 1 N).
inline constexpr double kStandingTilt_deg = 15.0;
/// `no_fall` and `fallen`: default tilt that counts as a fall.
inline constexpr double kFallTilt_deg = 60.0;

/// What starts an event's clock.
enum class ExpectTrigger : uint8_t {
  kStart,     // the window's start (from_s)
  kLinkLoss,  // the first gamepad link-loss window starting at or after from_s
  kPush,      // the first push starting at or after from_s
  kTime,      // a time in seconds
};

/// Signals of `signal` expectations; the name's suffix is the unit.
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
constexpr bool signal_needs_twin(ExpectSignal s) {
  return s >= ExpectSignal::kBatteryV && s <= ExpectSignal::kEnergy;
}
constexpr bool signal_needs_controller(ExpectSignal s) {
  return s >= ExpectSignal::kCmdVx;
}

enum class ExpectStat : uint8_t { kMax, kMin, kMean, kFinal };
inline constexpr std::array<const char*, 4> kExpectStatNames = {"max", "min", "mean", "final"};

static_assert(kExpectKindNames.size() == static_cast<size_t>(ExpectKind::kSignal) + 1);
static_assert(kExpectEventNames.size() == static_cast<size_t>(ExpectEvent::kStanding) + 1);
static_assert(kExpectSignalNames.size() == static_cast<size_t>(ExpectSignal::kCmdYawRate) + 1);
static_assert(kExpectStatNames.size() == static_cast<size_t>(ExpectStat::kFinal) + 1);

struct Expectation {
  ExpectKind kind = ExpectKind::kNoFall;
  std::string name;      // unique in the scenario; defaults to kind (kind_N when repeated)
  double from_s = 0.0;   // window the metric covers [s]
  double to_s = 0.0;     // resolved: the run's end when not given
  bool has_min = false;  // bounds, in the unit of their key
  double min = 0.0;
  bool has_max = false;
  double max = 0.0;
  // distance: along this world heading (0 = +x, 90 = +y); without it the horizontal distance.
  bool has_direction = false;
  double direction_deg = 0.0;
  // no_fall: the tilt that counts as a fall.
  double fall_tilt_deg = kFallTilt_deg;
  // event: `event` within within_s of the trigger at trigger_s.
  ExpectEvent event = ExpectEvent::kStopped;
  double within_s = 0.0;
  ExpectTrigger after = ExpectTrigger::kStart;
  double trigger_s = 0.0;  // resolved trigger time [s]
  // signal: `stat` of `signal` over the window.
  ExpectSignal signal = ExpectSignal::kX;
  ExpectStat stat = ExpectStat::kMax;
  std::string link;      // signal link_z_m: the link's name
  int line = 0;  // 1-based line in the scenario file
};

inline const char* to_string(ExpectKind k) {
  return kExpectKindNames[static_cast<size_t>(k)];
}
inline const char* to_string(ExpectEvent e) {
  return kExpectEventNames[static_cast<size_t>(e)];
}
inline const char* to_string(ExpectSignal s) {
  return kExpectSignalNames[static_cast<size_t>(s)];
}
inline const char* to_string(ExpectStat s) {
  return kExpectStatNames[static_cast<size_t>(s)];
}

}  // namespace hyperdog::sim
