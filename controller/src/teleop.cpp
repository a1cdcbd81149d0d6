// Teleop rows, in the order of the spec's table.
#include "hyperdog/controller/teleop.hpp"

#include <algorithm>

#include "hyperdog/controller/scalar.hpp"

namespace hyperdog::controller {
namespace {

enum Toggle { kToggleStart = 0, kToggleBack = 1, kToggleSide = 2 };

// +1 / -1 / 0 for an axis pushed past the threshold.
float axis_sign(float v, float threshold) {
  if (v > threshold) return 1.0f;
  if (v < -threshold) return -1.0f;
  return 0.0f;
}

// Rising edge, at least the debounce time after the previous accepted toggle.
bool toggled(const TeleopParams& p, TeleopState& s, int which, bool pressed, uint64_t time_us) {
  const bool rising = pressed && !s.prev_pressed[which];
  s.prev_pressed[which] = pressed ? 1 : 0;
  if (!rising) return false;
  if (s.toggled_once[which] && time_us - s.last_toggle_us[which] < p.toggle_debounce_us) {
    return false;
  }
  s.toggled_once[which] = true;
  s.last_toggle_us[which] = time_us;
  return true;
}

// Swing height within [min, height - clearance]; the minimum wins when they cross.
void clamp_heights(const TeleopParams& p, TeleopCommands& c) {
  c.height_m = clampf(c.height_m, p.height_min_m, p.height_max_m);
  c.swing_height_m = std::min(c.swing_height_m, c.height_m - p.swing_height_clearance_m);
  c.swing_height_m = std::max(c.swing_height_m, p.swing_height_min_m);
}

}  // namespace

void teleop_init(const TeleopParams& p, TeleopState& s) {
  s = TeleopState{};
  s.cmd.height_m = p.default_height_m;
  s.cmd.swing_height_m = p.default_swing_height_m;
  clamp_heights(p, s.cmd);
}

void teleop_message(const TeleopParams& p, TeleopState& s, const Gamepad& pad, uint64_t time_us) {
  TeleopCommands& c = s.cmd;
  const auto pressed = [&pad](int b) { return pad.buttons[b] != 0; };
  const auto axis = [&pad](int a) { return clampf(pad.axes[a], -1.0f, 1.0f); };

  // Start toggles activity; nothing else is read while inactive.
  if (toggled(p, s, kToggleStart, pressed(kButtonStart), time_us)) c.active = !c.active;
  if (!c.active) {
    s.prev_pressed[kToggleBack] = pressed(kButtonBack) ? 1 : 0;
    s.prev_pressed[kToggleSide] = pressed(kButtonRightStick) ? 1 : 0;
    return;
  }

  // Back: walk on/off. Right-stick click: side-walk mode.
  if (toggled(p, s, kToggleBack, pressed(kButtonBack), time_us)) c.walk = !c.walk;
  if (toggled(p, s, kToggleSide, pressed(kButtonRightStick), time_us)) {
    c.side_rotation = !c.side_rotation;
  }

  // A / B / X / Y select the gait type.
  if (pressed(kButtonA)) c.gait_type = GaitType::kGiveHand;
  if (pressed(kButtonB)) c.gait_type = GaitType::kTrot;
  if (pressed(kButtonX)) c.gait_type = GaitType::kWalk;
  if (pressed(kButtonY)) c.gait_type = GaitType::kShortTrot;

  // D-pad y: body height, or swing height with LB held.
  const float dpad = axis_sign(axis(kAxisDpadY), p.axis_threshold);
  if (pressed(kButtonLB)) {
    c.swing_height_m += dpad * p.height_step_m;
  } else {
    c.height_m += dpad * p.height_step_m;
  }

  // Walking with a low body raises body and swing height.
  if (c.walk && c.height_m < p.low_walk_height_m) {
    c.height_m += p.height_step_m;
    c.swing_height_m += p.height_step_m;
  }
  clamp_heights(p, c);

  // Left stick: roll and pitch, or the body slant with the left-stick click held.
  if (pressed(kButtonLeftStick)) {
    c.slant_x_m += axis_sign(axis(kAxisLeftY), p.axis_threshold) * p.slant_step_m;
    c.slant_y_m += axis_sign(axis(kAxisLeftX), p.axis_threshold) * p.slant_step_m;
    c.slant_x_m = clampf(c.slant_x_m, -p.max_slant_x_m, p.max_slant_x_m);
    c.slant_y_m = clampf(c.slant_y_m, -p.max_slant_y_m, p.max_slant_y_m);
  } else {
    c.roll_rad = -axis(kAxisLeftX) * p.max_roll_rad;
    c.pitch_rad = axis(kAxisLeftY) * p.max_pitch_rad;
  }

  // Triggers: yaw. Right stick: step lengths.
  c.yaw_rad = 0.5f * (axis(kAxisLT) - axis(kAxisRT)) * p.max_yaw_rad;
  c.step_x_m = axis(kAxisRightY) * p.max_step_x_m;
  c.step_y_m = -axis(kAxisRightX) * p.max_step_y_m;
}

void teleop_force_stop(const TeleopParams& p, TeleopState& s, float height_m) {
  TeleopCommands& c = s.cmd;
  c.active = false;
  c.walk = false;
  c.step_x_m = 0;
  c.step_y_m = 0;
  c.height_m = std::min(c.height_m, height_m);
  clamp_heights(p, c);
}

}  // namespace hyperdog::controller
