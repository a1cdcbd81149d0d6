#pragma once
// Protection events: the moments a protection acts during a run, found by comparing the state
// after every step with the one before. With an external controller (the firmware in the
// loop): a channel's over-current latch, a watchdog that expired, rejected servo commands. With
// any controller drive: the controller's failsafe entering link hold, link lost or fallen, and
// returning to normal.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hyperdog/controller/controller.hpp"
#include "sim/run/external_controller.hpp"

namespace hyperdog::sim {

class ScenarioSim;

/// "dead", "stuck", "weak" ("none" for kNone): a servo fault's name in events and telemetry docs.
const char* servo_fault_name(controller::ServoFaultKind k);

/// "normal", "link hold", "link lost", "fallen", "servo fault": a failsafe state's name.
const char* failsafe_name(controller::FailsafeState f);

/// The controller's safety state in a few words, as the video HUD shows it: the failsafe
/// state, then each latched servo fault ("FR_knee dead") and an implausible IMU with its
/// failed checks ("IMU frozen"), e.g. "servo fault FR_knee dead" or "normal IMU frozen".
std::string safety_state_text(const controller::ControllerOutput& o);

/// One protection that acted.
struct ProtectionEvent {
  double t_s = 0.0;     // simulated time of the step it was seen after [s]
  int64_t step = 0;     // that step
  std::string kind;     // "current_latch", "watchdog_reset", "rejected_command", "servo_fault", "link_hold",
                        // "link_lost", "fallen", "servo_fault_failsafe", "failsafe_cleared"
  std::string channel;  // current_latch, servo_fault: the servo channel's joint name; else empty
  int servo = -1;       // current_latch, servo_fault: the servo channel (0..11); else -1
  std::string detail;   // what the protection did, one line (servo_fault: "dead", "stuck" or "weak")
  /// One line naming who acted, what and when, e.g. "firmware latched FR_lower_joint (servo 2)
  /// over-current at t = 1.230 s".
  std::string message() const;
};

/// Follows a simulation's protections step by step and keeps the events (the first
/// kMaxEvents; later ones are only counted).
class ProtectionEvents {
 public:
  static constexpr size_t kMaxEvents = 200;

  /// `sim`: the simulation before its first step (the state events are compared with).
  explicit ProtectionEvents(const ScenarioSim& sim);
  /// After every step: records what changed since the last call.
  void update(const ScenarioSim& sim);

  const std::vector<ProtectionEvent>& events() const { return events_; }
  /// Events seen after the first kMaxEvents (not kept).
  size_t dropped() const { return dropped_; }

 private:
  void add(ProtectionEvent e);

  std::vector<ProtectionEvent> events_;
  size_t dropped_ = 0;
  ProtectionStatus last_{};
  controller::FailsafeState last_failsafe_ = controller::FailsafeState::kNormal;
  bool last_imu_plausible_ = true;
  std::array<controller::ServoFaultKind, controller::kNumJoints> last_servo_fault_{};
};

}  // namespace hyperdog::sim
