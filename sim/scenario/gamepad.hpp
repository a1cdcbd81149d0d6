#pragma once
// The scripted gamepad: a timeline of button and axis events in the Linux joystick layout
// of an Xbox-style pad (spec: buttons 0 A .. 10 right-stick click, axes 0 left-x .. 7 d-pad y),
// sampled into gamepad messages at a fixed rate, with optional link-loss windows.

#include <array>
#include <string>
#include <vector>

#include "hyperdog/controller/teleop.hpp"

namespace hyperdog::sim {

inline constexpr int kGamepadButtons = 11;
inline constexpr int kGamepadAxes = 8;
/// Axis values of a pad at rest: triggers (LT 2, RT 5) rest at +1 in the Linux layout.
inline constexpr std::array<float, kGamepadAxes> kAxesAtRest = {0, 0, 1, 0, 0, 1, 0, 0};
/// How long a `tap` holds the button down [s].
inline constexpr double kTapDuration_s = 0.1;

struct GamepadEvent {
  enum class Kind {
    kTap,      // button down for kTapDuration_s
    kHold,     // button down for duration_s
    kPress,    // button down until a kRelease
    kRelease,  // button up
    kSet,      // axis jumps to value
    kRamp,     // axis moves linearly from its value at t_s to value over duration_s
  };
  double t_s = 0;
  Kind kind = Kind::kTap;
  int index = 0;          // button or axis index
  double value = 0;       // axis target, -1..1
  double duration_s = 0;  // kHold, kRamp
  int line = 0;           // in the scenario file
};

/// A window with no gamepad messages (the radio link is down).
struct LinkLoss {
  double from_s = 0;
  double to_s = 0;
};

struct GamepadTimeline {
  double rate_Hz = 20.0;             // gamepad messages per second (ROS joy's autorepeat rate)
  std::vector<GamepadEvent> events;  // ordered by t_s
  std::vector<LinkLoss> link_loss;

  /// The pad's state at time t_s (events at exactly t_s already applied).
  controller::Gamepad state_at(double t_s) const;
  /// Whether the link is down at t_s.
  bool link_down(double t_s) const;
};

/// Button and axis names: a, b, x, y, lb, rb, back, start, guide, left_stick, right_stick;
/// left_x, left_y, lt, right_x, right_y, rt, dpad_x, dpad_y. -1 if unknown.
int button_index(const std::string& name);
int axis_index(const std::string& name);

}  // namespace hyperdog::sim
