// Every row of the spec's teleop table, plus debouncing from passed-in time.
#include "hyperdog/controller/teleop.hpp"

#include <gtest/gtest.h>

#include "test_driver.hpp"
#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

constexpr float kDeg = 0.017453292519943295f;
constexpr float kMm = 0.001f;

// Sends messages 20 ms apart with explicit times.
struct Pad {
  TeleopParams p{};
  TeleopState s{};
  Gamepad g{};
  uint64_t t_us = 1000000;
  Pad() { teleop_init(p, s); }
  void send() {
    teleop_message(p, s, g, t_us);
    t_us += 20000;
  }
  void tap(int b) {
    g.buttons[b] = 1;
    send();
    g.buttons[b] = 0;
    send();
    t_us += 400000;
  }
  void activate() {
    tap(kButtonStart);
    ASSERT_TRUE(s.cmd.active);
  }
};

TEST(Teleop, StartTogglesActiveDebounced) {
  Pad pad;
  EXPECT_FALSE(pad.s.cmd.active);
  // A bouncing press (press, release, press within 40 ms) toggles once.
  pad.g.buttons[kButtonStart] = 1;
  pad.send();
  pad.g.buttons[kButtonStart] = 0;
  pad.send();
  pad.g.buttons[kButtonStart] = 1;
  pad.send();
  EXPECT_TRUE(pad.s.cmd.active);
  // Holding does not toggle again.
  for (int i = 0; i < 50; ++i) pad.send();
  EXPECT_TRUE(pad.s.cmd.active);
  pad.g.buttons[kButtonStart] = 0;
  pad.send();
  // A new press after the debounce time toggles back.
  pad.t_us += 300000;
  pad.tap(kButtonStart);
  EXPECT_FALSE(pad.s.cmd.active);
}

TEST(Teleop, DebounceUsesPassedInTime) {
  Pad pad;
  const uint64_t t0 = pad.t_us;
  pad.g.buttons[kButtonStart] = 1;
  teleop_message(pad.p, pad.s, pad.g, t0);
  pad.g.buttons[kButtonStart] = 0;
  teleop_message(pad.p, pad.s, pad.g, t0 + 1000);
  pad.g.buttons[kButtonStart] = 1;
  teleop_message(pad.p, pad.s, pad.g, t0 + 299000);
  EXPECT_TRUE(pad.s.cmd.active);  // second press inside 300 ms: ignored
  pad.g.buttons[kButtonStart] = 0;
  teleop_message(pad.p, pad.s, pad.g, t0 + 299500);
  pad.g.buttons[kButtonStart] = 1;
  teleop_message(pad.p, pad.s, pad.g, t0 + 300000);
  EXPECT_FALSE(pad.s.cmd.active);  // 300 ms after the accepted one: toggles
}

TEST(Teleop, NothingElseIsReadWhileInactive) {
  Pad pad;
  pad.g.axes[kAxisLeftX] = 1.0f;
  pad.g.axes[kAxisRightY] = 1.0f;
  pad.g.axes[kAxisDpadY] = 1.0f;
  pad.g.buttons[kButtonX] = 1;
  pad.g.buttons[kButtonBack] = 1;
  for (int i = 0; i < 10; ++i) pad.send();
  const TeleopCommands c = pad.s.cmd;
  EXPECT_FALSE(c.walk);
  EXPECT_EQ(c.gait_type, GaitType::kTrot);
  EXPECT_FLOAT_EQ(c.height_m, kDefaultHeight_m);
  EXPECT_FLOAT_EQ(c.roll_rad, 0.0f);
  EXPECT_FLOAT_EQ(c.step_x_m, 0.0f);
  // Back held while inactive does not toggle walk on activation either.
  pad.g = Gamepad{};
  pad.g.buttons[kButtonBack] = 1;
  pad.g.buttons[kButtonStart] = 1;
  pad.send();
  EXPECT_TRUE(pad.s.cmd.active);
  EXPECT_FALSE(pad.s.cmd.walk);
}

TEST(Teleop, BackTogglesWalk) {
  Pad pad;
  pad.activate();
  pad.tap(kButtonBack);
  EXPECT_TRUE(pad.s.cmd.walk);
  pad.tap(kButtonBack);
  EXPECT_FALSE(pad.s.cmd.walk);
}

TEST(Teleop, RightStickClickTogglesSideWalkMode) {
  Pad pad;
  pad.activate();
  EXPECT_FALSE(pad.s.cmd.side_rotation);
  pad.tap(kButtonRightStick);
  EXPECT_TRUE(pad.s.cmd.side_rotation);
  pad.tap(kButtonRightStick);
  EXPECT_FALSE(pad.s.cmd.side_rotation);
}

TEST(Teleop, AbxySelectGaitType) {
  Pad pad;
  pad.activate();
  const std::array<std::pair<int, GaitType>, 4> rows = {
      std::pair{kButtonA, GaitType::kGiveHand}, std::pair{kButtonB, GaitType::kTrot},
      std::pair{kButtonX, GaitType::kWalk}, std::pair{kButtonY, GaitType::kShortTrot}};
  for (const auto& [button, type] : rows) {
    pad.tap(button);
    EXPECT_EQ(pad.s.cmd.gait_type, type);
    EXPECT_EQ(static_cast<int>(type), button);  // type 0..3 = A, B, X, Y
  }
}

TEST(Teleop, DpadHeightFiveMmPerMessageClamped) {
  Pad pad;
  pad.activate();
  pad.g.axes[kAxisDpadY] = 1.0f;
  pad.send();
  EXPECT_NEAR(pad.s.cmd.height_m, kDefaultHeight_m + 5 * kMm, 1e-6f);
  for (int i = 0; i < 100; ++i) pad.send();
  EXPECT_NEAR(pad.s.cmd.height_m, 0.250f, 1e-6f);
  pad.g.axes[kAxisDpadY] = -1.0f;
  pad.send();
  EXPECT_NEAR(pad.s.cmd.height_m, 0.245f, 1e-6f);
  for (int i = 0; i < 100; ++i) pad.send();
  EXPECT_NEAR(pad.s.cmd.height_m, 0.090f, 1e-6f);
}

TEST(Teleop, DpadWithLbSwingHeightClamped) {
  Pad pad;
  pad.activate();
  const float h = pad.s.cmd.height_m;
  pad.g.buttons[kButtonLB] = 1;
  pad.g.axes[kAxisDpadY] = 1.0f;
  pad.send();
  EXPECT_NEAR(pad.s.cmd.swing_height_m, kDefaultSwingHeight_m + 5 * kMm, 1e-6f);
  EXPECT_FLOAT_EQ(pad.s.cmd.height_m, h);  // body height untouched with LB held
  for (int i = 0; i < 100; ++i) pad.send();
  EXPECT_NEAR(pad.s.cmd.swing_height_m, h - 0.090f, 1e-6f);  // at most height - 90 mm
  pad.g.axes[kAxisDpadY] = -1.0f;
  for (int i = 0; i < 100; ++i) pad.send();
  EXPECT_NEAR(pad.s.cmd.swing_height_m, 0.010f, 1e-6f);  // at least 10 mm
  // Lowering the body pulls the swing height down with it.
  pad.g.buttons[kButtonLB] = 1;
  pad.g.axes[kAxisDpadY] = 1.0f;
  for (int i = 0; i < 100; ++i) pad.send();
  pad.g.buttons[kButtonLB] = 0;
  pad.g.axes[kAxisDpadY] = -1.0f;
  for (int i = 0; i < 4; ++i) pad.send();
  EXPECT_NEAR(pad.s.cmd.swing_height_m, pad.s.cmd.height_m - 0.090f, 1e-6f);
}

TEST(Teleop, LeftStickRollAndPitch) {
  Pad pad;
  pad.activate();
  for (float a : {-1.0f, -0.3f, 0.0f, 0.5f, 1.0f}) {
    pad.g.axes[kAxisLeftX] = a;
    pad.g.axes[kAxisLeftY] = -a;
    pad.send();
    EXPECT_NEAR(pad.s.cmd.roll_rad, -a * 45.0f * kDeg, 1e-6f);
    EXPECT_NEAR(pad.s.cmd.pitch_rad, -a * 40.0f * kDeg, 1e-6f);
  }
  pad.g.axes[kAxisLeftX] = 3.0f;  // out-of-range axes clamp to [-1, 1]
  pad.send();
  EXPECT_NEAR(pad.s.cmd.roll_rad, -45.0f * kDeg, 1e-6f);
}

TEST(Teleop, TriggersYaw) {
  Pad pad;
  pad.activate();
  const std::array<std::pair<float, float>, 4> rows = {std::pair{1.0f, 1.0f}, std::pair{-1.0f, 1.0f},
                                                       std::pair{1.0f, -1.0f}, std::pair{0.2f, -0.6f}};
  for (const auto& [lt, rt] : rows) {
    pad.g.axes[kAxisLT] = lt;
    pad.g.axes[kAxisRT] = rt;
    pad.send();
    EXPECT_NEAR(pad.s.cmd.yaw_rad, (lt - rt) / 2 * 50.0f * kDeg, 1e-6f);
  }
}

TEST(Teleop, RightStickStepLengths) {
  Pad pad;
  pad.activate();
  for (float a : {-1.0f, -0.25f, 0.0f, 0.7f, 1.0f}) {
    pad.g.axes[kAxisRightY] = a;
    pad.g.axes[kAxisRightX] = 0.5f * a;
    pad.send();
    EXPECT_NEAR(pad.s.cmd.step_x_m, a * 0.250f, 1e-6f);
    EXPECT_NEAR(pad.s.cmd.step_y_m, -0.5f * a * 0.150f, 1e-6f);
  }
}

TEST(Teleop, LeftStickClickMovesSlant) {
  Pad pad;
  pad.activate();
  pad.g.axes[kAxisLeftX] = 0.4f;
  pad.send();
  const float roll = pad.s.cmd.roll_rad, pitch = pad.s.cmd.pitch_rad;
  pad.g.buttons[kButtonLeftStick] = 1;
  pad.g.axes[kAxisLeftY] = 1.0f;
  pad.g.axes[kAxisLeftX] = -1.0f;
  pad.send();
  EXPECT_NEAR(pad.s.cmd.slant_x_m, 5 * kMm, 1e-6f);
  EXPECT_NEAR(pad.s.cmd.slant_y_m, -5 * kMm, 1e-6f);
  EXPECT_FLOAT_EQ(pad.s.cmd.roll_rad, roll);  // the stick moves the slant instead
  EXPECT_FLOAT_EQ(pad.s.cmd.pitch_rad, pitch);
  for (int i = 0; i < 100; ++i) pad.send();
  EXPECT_NEAR(pad.s.cmd.slant_x_m, 0.150f, 1e-6f);
  EXPECT_NEAR(pad.s.cmd.slant_y_m, -0.100f, 1e-6f);
  pad.g.axes[kAxisLeftY] = -1.0f;
  pad.g.axes[kAxisLeftX] = 1.0f;
  for (int i = 0; i < 100; ++i) pad.send();
  EXPECT_NEAR(pad.s.cmd.slant_x_m, -0.150f, 1e-6f);
  EXPECT_NEAR(pad.s.cmd.slant_y_m, 0.100f, 1e-6f);
}

TEST(Teleop, WalkingLowRaisesHeightAndSwingHeight) {
  Pad pad;
  pad.activate();
  pad.g.axes[kAxisDpadY] = -1.0f;
  for (int i = 0; i < 100; ++i) pad.send();
  pad.g.axes[kAxisDpadY] = 0.0f;
  ASSERT_NEAR(pad.s.cmd.height_m, 0.090f, 1e-6f);
  ASSERT_NEAR(pad.s.cmd.swing_height_m, 0.010f, 1e-6f);
  pad.tap(kButtonBack);  // walk on: each message raises body and swing by 5 mm
  EXPECT_TRUE(pad.s.cmd.walk);
  EXPECT_NEAR(pad.s.cmd.height_m, 0.100f, 1e-6f);        // two messages in tap(): 90 -> 100
  EXPECT_NEAR(pad.s.cmd.swing_height_m, 0.010f, 1e-6f);  // clamped: min 10, max height - 90
  pad.send();
  EXPECT_NEAR(pad.s.cmd.height_m, 0.100f, 1e-6f);  // not below 100 any more: no rise
}

// Per-message increments happen once per received message, not once per controller step.
TEST(Teleop, IncrementsPerMessageNotPerStep) {
  test::Driver d;
  d.tap(kButtonStart);
  const float h0 = d.out.command.height_m;
  d.pad.axes[kAxisDpadY] = 1.0f;
  int messages = 0;
  for (int i = 0; i < 100; ++i) {  // 100 steps of 1 ms = 5 messages at 50 Hz
    d.step_once();
    messages += d.in.gamepad_message ? 1 : 0;
  }
  EXPECT_EQ(messages, 5);
  EXPECT_NEAR(d.out.command.height_m, h0 + 5 * 5 * kMm, 1e-6f);
}

}  // namespace
}  // namespace hyperdog::controller
