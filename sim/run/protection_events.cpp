// Protection events: the external controller's protection counters and the controller's
// failsafe state, compared step by step.

#include "sim/run/protection_events.hpp"

#include <cstdio>

#include "sim/run/scenario_sim.hpp"

namespace hyperdog::sim {
namespace {

using controller::FailsafeState;

std::string at(double t_s) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "at t = %.3f s", t_s);
  return buf;
}

const char* failsafe_kind(FailsafeState s) {
  switch (s) {
    case FailsafeState::kNormal:
      return "failsafe_cleared";
    case FailsafeState::kLinkHold:
      return "link_hold";
    case FailsafeState::kLinkLost:
      return "link_lost";
    case FailsafeState::kFallen:
      return "fallen";
    case FailsafeState::kServoFault:
      return "servo_fault_failsafe";
  }
  return "failsafe_cleared";
}

const char* failsafe_detail(FailsafeState s) {
  switch (s) {
    case FailsafeState::kNormal:
      return "gamepad messages arrive and the robot is upright: normal operation";
    case FailsafeState::kLinkHold:
      return "no gamepad message for longer than the link-hold time: gait stopped, pose held";
    case FailsafeState::kLinkLost:
      return "no gamepad message for longer than the link-lost time: body lowered, teleop inactive";
    case FailsafeState::kFallen:
      return "tilt above the fall threshold for the fall time: outputs frozen, servos off";
    case FailsafeState::kServoFault:
      return "a servo fault latched: gait stopped, body lowered level to the link-lost height, pose held";
  }
  return "";
}

// The failed IMU checks (controller::ImuFaultBits) in words.
std::string imu_fault_detail(uint8_t bits) {
  std::string s;
  const auto put = [&](uint8_t bit, const char* what) {
    if (!(bits & bit)) return;
    if (!s.empty()) s += ", ";
    s += what;
  };
  put(controller::kImuFrozen, "frozen");
  put(controller::kImuSaturated, "saturated");
  put(controller::kImuGyroMismatch, "attitude disagrees with the gyro");
  put(controller::kImuAccelMismatch, "attitude disagrees with the accelerometer");
  put(controller::kImuKinematicMismatch, "attitude disagrees with the stance paws");
  return s + ": levelling and fall detection stop using it";
}

}  // namespace

const char* failsafe_name(controller::FailsafeState f) {
  switch (f) {
    case controller::FailsafeState::kNormal:
      return "normal";
    case controller::FailsafeState::kLinkHold:
      return "link hold";
    case controller::FailsafeState::kLinkLost:
      return "link lost";
    case controller::FailsafeState::kFallen:
      return "fallen";
    case controller::FailsafeState::kServoFault:
      return "servo fault";
  }
  return "?";
}

std::string safety_state_text(const controller::ControllerOutput& o) {
  std::string s = failsafe_name(o.failsafe);
  static constexpr const char* kJoint[controller::kJointsPerLeg] = {"hip", "upper", "knee"};
  for (int ch = 0; ch < controller::kNumJoints; ++ch)
    if (o.servo_fault[ch] != controller::ServoFaultKind::kNone)
      s += std::string(" ") + controller::kLegNames[ch / controller::kJointsPerLeg] + "_" +
           kJoint[ch % controller::kJointsPerLeg] + " " + servo_fault_name(o.servo_fault[ch]);
  if (!o.imu_plausible) {
    s += " IMU";
    const auto put = [&](uint8_t bit, const char* what) {
      if (o.imu_faults & bit) s += std::string(" ") + what;
    };
    put(controller::kImuFrozen, "frozen");
    put(controller::kImuSaturated, "saturated");
    put(controller::kImuGyroMismatch, "gyro-mismatch");
    put(controller::kImuAccelMismatch, "accel-mismatch");
    put(controller::kImuKinematicMismatch, "paws-mismatch");
    if (o.imu_faults == 0) s += " implausible";
  }
  return s;
}

const char* servo_fault_name(controller::ServoFaultKind k) {
  switch (k) {
    case controller::ServoFaultKind::kNone:
      return "none";
    case controller::ServoFaultKind::kDead:
      return "dead";
    case controller::ServoFaultKind::kStuck:
      return "stuck";
    case controller::ServoFaultKind::kWeak:
      return "weak";
  }
  return "none";
}

std::string ProtectionEvent::message() const {
  const std::string when = at(t_s);
  if (kind == "current_latch") return "firmware cut off " + channel + " (servo " + std::to_string(servo) + ") " + when;
  if (kind == "watchdog_reset") return "firmware watchdog expired " + when + " (a real MCU would have reset)";
  if (kind == "rejected_command") return "firmware rejected servo commands " + when + ": " + detail;
  if (kind == "link_hold") return "controller entered the link-hold failsafe " + when;
  if (kind == "link_lost") return "controller entered the link-lost failsafe " + when;
  if (kind == "fallen") return "controller detected a fall (servos off) " + when;
  if (kind == "failsafe_cleared") return "controller failsafe cleared " + when;
  if (kind == "imu_fault") return "controller found its IMU implausible " + when + " (" + detail + ")";
  if (kind == "imu_recovered") return "controller trusts its IMU again " + when;
  if (kind == "servo_fault")
    return "controller detected servo " + std::to_string(servo) + " (" + channel + ") " + detail + " " + when;
  if (kind == "servo_fault_failsafe") return "controller entered the servo-fault failsafe " + when;
  return kind + " " + when + ": " + detail;
}

ProtectionEvents::ProtectionEvents(const ScenarioSim& sim) {
  if (const ExternalController* ext = sim.external_controller()) last_ = ext->protection();
  if (const controller::ControllerOutput* o = sim.controller_output()) {
    last_failsafe_ = o->failsafe;
    last_imu_plausible_ = o->imu_plausible;
    last_servo_fault_ = o->servo_fault;
  }
}

void ProtectionEvents::add(ProtectionEvent e) {
  if (events_.size() < kMaxEvents)
    events_.push_back(std::move(e));
  else
    ++dropped_;
}

void ProtectionEvents::update(const ScenarioSim& sim) {
  const double t_s = sim.world().time_s();
  const int64_t step = sim.world().steps();
  if (const ExternalController* ext = sim.external_controller()) {
    const ProtectionStatus now = ext->protection();
    // Channels latched since the last step, in channel order.
    const uint16_t latched = static_cast<uint16_t>(now.latched_channels & ~last_.latched_channels);
    for (int ch = 0; ch < kNumServos; ++ch) {
      if (!(latched & (1u << ch))) continue;
      ProtectionEvent e{t_s, step, "current_latch", "servo" + std::to_string(ch), ch, ""};
      if (const HyperdogTwin* twin = sim.twin()) e.channel = sim.model().joints[twin->params().servo_joint[ch]].name;
      e.detail = now.cutoff_rule;
      add(std::move(e));
    }
    if (now.watchdog_resets > last_.watchdog_resets)
      add({t_s, step, "watchdog_reset", "", -1, "no watchdog refresh within its timeout"});
    if (now.rejected_commands > last_.rejected_commands) {
      const uint32_t n = now.rejected_commands - last_.rejected_commands;
      add({t_s, step, "rejected_command", "", -1,
           std::to_string(n) + " non-finite servo command" + (n == 1 ? "" : "s") + " rejected, previous pulse held (" +
               std::to_string(now.rejected_commands) + " so far)"});
    }
    last_ = now;
  }
  if (const controller::ControllerOutput* o = sim.controller_output()) {
    // Servo faults the controller's monitor latched since the last step, in channel order.
    for (int ch = 0; ch < kNumServos; ++ch) {
      const controller::ServoFaultKind k = o->servo_fault[ch];
      if (k != controller::ServoFaultKind::kNone && k != last_servo_fault_[ch]) {
        ProtectionEvent e{t_s, step, "servo_fault", "servo" + std::to_string(ch), ch, servo_fault_name(k)};
        if (const HyperdogTwin* twin = sim.twin()) e.channel = sim.model().joints[twin->params().servo_joint[ch]].name;
        add(std::move(e));
      }
      last_servo_fault_[ch] = k;
    }
    if (o->failsafe != last_failsafe_)
      add({t_s, step, failsafe_kind(o->failsafe), "", -1, failsafe_detail(o->failsafe)});
    last_failsafe_ = o->failsafe;
    // IMU plausibility: the checks that failed, levelling and fall detection stop using it.
    if (o->imu_plausible != last_imu_plausible_) {
      if (o->imu_plausible) {
        add({t_s, step, "imu_recovered", "", -1, "every IMU check passed for the recovery time: levelling resumes"});
      } else {
        add({t_s, step, "imu_fault", "", -1, imu_fault_detail(o->imu_faults)});
      }
    }
    last_imu_plausible_ = o->imu_plausible;
  }
}

}  // namespace hyperdog::sim
