// Gamepad timeline evaluation.

#include "sim/scenario/gamepad.hpp"

#include <algorithm>

namespace hyperdog::sim {
namespace {

constexpr const char* kButtonNames[kGamepadButtons] = {"a",    "b",     "x",     "y",          "lb",         "rb",
                                                       "back", "start", "guide", "left_stick", "right_stick"};
constexpr const char* kAxisNames[kGamepadAxes] = {"left_x",  "left_y", "lt",     "right_x",
                                                  "right_y", "rt",     "dpad_x", "dpad_y"};

}  // namespace

int button_index(const std::string& name) {
  for (int i = 0; i < kGamepadButtons; ++i)
    if (name == kButtonNames[i]) return i;
  return -1;
}

int axis_index(const std::string& name) {
  for (int i = 0; i < kGamepadAxes; ++i)
    if (name == kAxisNames[i]) return i;
  return -1;
}

controller::Gamepad GamepadTimeline::state_at(double t) const {
  controller::Gamepad g;
  // Each axis follows a segment: from `from` at t0, linearly to `to` over `duration` (0: a jump).
  struct Segment {
    double t0 = 0, from = 0, to = 0, duration = 0;
    double at(double time) const {
      return duration > 0 ? from + std::min(1.0, (time - t0) / duration) * (to - from) : to;
    }
  };
  std::array<Segment, kGamepadAxes> axis{};
  for (int i = 0; i < kGamepadAxes; ++i) axis[i].to = kAxesAtRest[i];
  // Events in time order; later events override earlier ones on the same input.
  for (const GamepadEvent& e : events) {
    if (e.t_s > t) break;
    switch (e.kind) {
      case GamepadEvent::Kind::kTap:
        g.buttons[e.index] = t < e.t_s + kTapDuration_s;
        break;
      case GamepadEvent::Kind::kHold:
        g.buttons[e.index] = t < e.t_s + e.duration_s;
        break;
      case GamepadEvent::Kind::kPress:
        g.buttons[e.index] = 1;
        break;
      case GamepadEvent::Kind::kRelease:
        g.buttons[e.index] = 0;
        break;
      case GamepadEvent::Kind::kSet:
        axis[e.index] = Segment{e.t_s, e.value, e.value, 0};
        break;
      case GamepadEvent::Kind::kRamp:
        axis[e.index] = Segment{e.t_s, axis[e.index].at(e.t_s), e.value, e.duration_s};
        break;
    }
  }
  for (int i = 0; i < kGamepadAxes; ++i) g.axes[i] = static_cast<float>(axis[i].at(t));
  return g;
}

bool GamepadTimeline::link_down(double t) const {
  return std::any_of(link_loss.begin(), link_loss.end(),
                     [t](const LinkLoss& l) { return t >= l.from_s && t < l.to_s; });
}

}  // namespace hyperdog::sim
