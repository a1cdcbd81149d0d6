#pragma once
// `event`: an event happens within within_s of a trigger (scenarios/README.md, "expect").

#include <algorithm>
#include <array>
#include <cstdint>

#include "hyperdog/controller/servo_faults.hpp"
#include "sim/expect/expectation.hpp"

namespace hyperdog::sim {

enum class ExpectEvent : uint8_t {
  kFailsafe,      // controller failsafe state is not normal
  kLinkHold,      // controller failsafe link hold or link lost
  kLinkLost,      // controller failsafe link lost
  kFallDetected,  // the controller's fall detection (fall_detected or failsafe fallen)
  kServosOff,     // the controller's servo outputs are disabled
  kActive,        // teleop active (Start toggled on)
  kWalking,       // a cyclic gait is running
  kNotWalking,    // no cyclic gait is running
  kImuFault,      // the controller reports its IMU implausible (imu_plausible false)
  kServoFault,    // the controller's servo fault monitor latched a fault (optionally: that servo, that kind)
  kFallen,        // physical fall: the no_fall condition is violated
  kStopped,       // base at rest (speed, yaw rate, no swinging leg), held kStoppedHold_s
  kStanding,      // stopped, upright and every paw on the ground, held kStoppedHold_s
};
inline constexpr std::array<const char*, 13> kExpectEventNames = {
    "failsafe",    "link_hold", "link_lost",   "fall_detected", "servos_off", "active",  "walking",
    "not_walking", "imu_fault", "servo_fault", "fallen",        "stopped",    "standing"};
static_assert(kExpectEventNames.size() == static_cast<size_t>(ExpectEvent::kStanding) + 1);
inline const char* to_string(ExpectEvent e) {
  return kExpectEventNames[static_cast<size_t>(e)];
}
/// Whether an event reads the controller's output (needs the controller drive).
constexpr bool event_needs_controller(ExpectEvent e) {
  return e <= ExpectEvent::kServoFault;
}

/// `stopped`: horizontal base speed and |yaw rate| below these, no leg in swing, held this long.
inline constexpr double kStoppedSpeed_mps = 0.05;
inline constexpr double kStoppedYawRate_radps = 0.1;
inline constexpr double kStoppedHold_s = 0.3;
/// `standing`: stopped with tilt below this and every contact link loaded (> kPawLoaded_N).
inline constexpr double kStandingTilt_deg = 15.0;
inline constexpr double kPawLoaded_N = 1.0;

/// What starts an event's clock.
enum class ExpectTrigger : uint8_t {
  kStart,     // the window's start (from_s)
  kLinkLoss,  // the first gamepad link-loss window starting at or after from_s
  kPush,      // the first push starting at or after from_s
  kTime,      // a time in seconds
};

/// How long the event's condition must hold to count [s]: kStoppedHold_s for stopped and
/// standing, 0 for the others.
constexpr double event_hold_s(ExpectEvent e) {
  return e == ExpectEvent::kStopped || e == ExpectEvent::kStanding ? kStoppedHold_s : 0.0;
}

struct EventParams final : ExpectationParams {
  ExpectEvent event = ExpectEvent::kStopped;
  double within_s = 0.0;  // the deadline after the trigger [s]
  ExpectTrigger after = ExpectTrigger::kStart;
  double trigger_s = 0.0;  // resolved trigger time [s]
  // servo_fault only: the channel (0..11, -1 any) and the kind (kNone: any) it must name.
  int servo = -1;
  controller::ServoFaultKind fault = controller::ServoFaultKind::kNone;
};

/// The event's deadline [s]: the trigger plus within_s, or the window's end `window_to_s`
/// when that comes first.
inline double event_deadline_s(const EventParams& p, double window_to_s) {
  return std::min(p.trigger_s + p.within_s, window_to_s);
}

}  // namespace hyperdog::sim
