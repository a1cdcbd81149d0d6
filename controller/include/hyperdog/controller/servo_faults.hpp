// Servo fault monitor: per channel, the commanded servo angle (the previous output), the
// measured one (potentiometer) and the servo's current classify a channel as dead, stuck or
// weak (controller/README.md, "Servo fault monitor").
#pragma once

#include <array>
#include <cstdint>

#include "hyperdog/controller/params.hpp"

namespace hyperdog::controller {

/// What the monitor found on one channel (latched until cleared).
enum class ServoFaultKind : uint8_t {
  kNone = 0,
  kDead = 1,   // no current while the angle is far from the command: no drive at all
  kStuck = 2,  // the angle does not move while a flat current is near stall: jammed
  kWeak = 3,   // full drive, a persistent error, but the current well below what full drive draws
};

/// Slots of the command history one channel keeps (the window the servo may lag by).
inline constexpr int kServoFaultHistorySlots = 8;

/// Monitor memory of one channel.
struct ServoChannelMonitor {
  std::array<float, kServoFaultHistorySlots> command_rad{};   // commanded angle per history slot [rad]
  std::array<float, kServoFaultHistorySlots> measured_rad{};  // measured angle per history slot [rad]
  float speed_radps = 0;  // measured angle rate over the window (the oldest slot to now) [rad/s]
  float current_A = 0;    // filtered servo current [A]
  float error_rad = 0;    // tracking error: distance of the measured angle outside the window's commands [rad]
  uint64_t dead_since_us = 0, stuck_since_us = 0, weak_since_us = 0;  // each condition holds since [us]
  bool dead_on = false, stuck_on = false, weak_on = false;            // each condition holds now
  uint64_t quiet_since_us = 0;                           // the current is below dead_current_max_A since [us] ...
  bool quiet_on = false;                                 // ... and is now
  float stuck_anchor_rad = 0;                            // measured angle when the stuck condition began [rad]
  float stuck_current_lo_A = 0, stuck_current_hi_A = 0;  // filtered current's extremes since then [A]
  ServoFaultKind kind = ServoFaultKind::kNone;           // latched classification
};

/// Monitor memory of all channels.
struct ServoFaultState {
  bool primed = false;        // the history holds real commands (filled at the first driven step)
  uint64_t last_slot_us = 0;  // time the newest history slot was started [us]
  std::array<uint64_t, kServoFaultHistorySlots> slot_time_us{};  // time each slot was last written [us]
  int newest_slot = 0;                                           // index of the newest history slot
  std::array<ServoChannelMonitor, kNumJoints> channel{};
};

/// One monitor step at `t_us` (`dt_s` since the last). `driven`: the servos were enabled by the
/// previous output (a limp servo draws no current by design: nothing is checked and the
/// history restarts). A non-finite reading leaves its channel unchanged. Returns true
/// when a channel got a new fault in this step. With `p.enabled` false nothing is detected.
bool servo_faults_step(const ServoFaultParams& p, ServoFaultState& s, bool driven,
                       const std::array<float, kNumJoints>& commanded_rad,
                       const std::array<float, kNumJoints>& measured_rad,
                       const std::array<float, kNumJoints>& current_A, uint64_t t_us, float dt_s);

/// Whether any channel holds a latched fault.
bool servo_faults_any(const ServoFaultState& s);

/// Whether every latched fault's condition has gone (the channel tracks again with a plausible
/// current): the latch may be cleared.
bool servo_faults_clear_possible(const ServoFaultParams& p, const ServoFaultState& s);

/// Forget the latched faults (the conditions' timers keep running).
void servo_faults_clear(ServoFaultState& s);

}  // namespace hyperdog::controller
