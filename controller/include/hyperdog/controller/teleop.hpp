// Teleop: raw gamepad state (Linux joystick layout, /joy message convention) -> commands,
// one update per received gamepad message (spec teleop table).
#pragma once

#include <array>
#include <cstdint>

#include "hyperdog/controller/params.hpp"

namespace hyperdog::controller {

// Gamepad layout (spec): buttons and axes of an Xbox-style pad.
inline constexpr int kButtonA = 0, kButtonB = 1, kButtonX = 2, kButtonY = 3;
inline constexpr int kButtonLB = 4, kButtonRB = 5, kButtonBack = 6, kButtonStart = 7;
inline constexpr int kButtonGuide = 8, kButtonLeftStick = 9, kButtonRightStick = 10;
inline constexpr int kAxisLeftX = 0, kAxisLeftY = 1, kAxisLT = 2, kAxisRightX = 3;
inline constexpr int kAxisRightY = 4, kAxisRT = 5, kAxisDpadX = 6, kAxisDpadY = 7;

/// One gamepad message: axes in [-1, 1], buttons 0 (up) or nonzero (pressed).
struct Gamepad {
  std::array<float, 8> axes{};
  std::array<uint8_t, 11> buttons{};
};

/// Gait types (buttons A, B, X, Y).
enum class GaitType : uint8_t { kGiveHand = 0, kTrot = 1, kWalk = 2, kShortTrot = 3 };

/// What the teleop asks of the robot (the spec table's "commands").
struct TeleopCommands {
  bool active = false;         // Start toggle
  bool walk = false;           // Back toggle
  bool side_rotation = false;  // right-stick click toggle: false sideways, true turn
  GaitType gait_type = GaitType::kTrot;
  float height_m = kDefaultHeight_m;               // body height above the paws [m]
  float swing_height_m = kDefaultSwingHeight_m;    // paw lift in swing [m]
  float roll_rad = 0, pitch_rad = 0, yaw_rad = 0;  // body attitude, paws fixed [rad]
  float step_x_m = 0, step_y_m = 0;                // step length per stride [m]
  float slant_x_m = 0, slant_y_m = 0;              // body shift over the paws [m]
};

/// Teleop memory: commands plus toggle edge/debounce state.
struct TeleopState {
  TeleopCommands cmd{};
  std::array<uint8_t, 3> prev_pressed{};     // Start, Back, right-stick click
  std::array<uint64_t, 3> last_toggle_us{};  // time of the last accepted toggle [us]
  std::array<bool, 3> toggled_once{};        // a toggle was ever accepted
};

/// Reset to start-up commands (inactive, default height and swing height).
void teleop_init(const TeleopParams& p, TeleopState& s);

/// Apply one gamepad message received at `time_us`. Axes must be finite (the caller
/// rejects others).
void teleop_message(const TeleopParams& p, TeleopState& s, const Gamepad& pad, uint64_t time_us);

/// Failsafe after link loss: inactive, not walking, body lowered to at most `height_m`.
void teleop_force_stop(const TeleopParams& p, TeleopState& s, float height_m);

}  // namespace hyperdog::controller
