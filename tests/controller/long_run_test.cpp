// Ten simulated minutes of the controller alone with changing inputs: no NaN, outputs in
// range, no drift (gait timing exact, the pose returns to the neutral stance).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_driver.hpp"

namespace hyperdog::controller {
namespace {

TEST(LongRun, TenMinutesNoNanNoDrift) {
  test::Driver d;
  const ControllerParams& p = d.params;
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> stick(-1.0f, 1.0f);
  std::uniform_int_distribution<int> event(0, 11);
  std::normal_distribution<float> noise(0.0f, 0.002f);
  long checked = 0;
  bool ok = true;
  const auto check = [&](const ControllerOutput& o) {
    for (int c = 0; c < kNumJoints; ++c) {
      const JointLimits& lim = p.joint_limit[c];
      ok = ok && std::isfinite(o.servo_angle_rad[c]) && std::isfinite(o.joint_angle_rad[c]) &&
           o.joint_angle_rad[c] >= lim.min_rad && o.joint_angle_rad[c] <= lim.max_rad &&
           o.pulse_us[c] >= p.servo[c].min_us && o.pulse_us[c] <= p.servo[c].max_us;
    }
    for (const Vec3f& paw : o.paw_target_body_m) {
      for (float v : paw) ok = ok && std::isfinite(v) && std::fabs(v) < 0.6f;
    }
    ok = ok && !o.fall_detected;
    ++checked;
  };

  d.tap(kButtonStart);
  const uint64_t end_us = 600ull * 1000000;
  while (d.t_us < end_us) {
    // A new input every 2 s: sticks, buttons, d-pad, link drop-outs.
    switch (event(rng)) {
      case 0:
      case 1:
      case 2:
        d.pad.axes[kAxisRightY] = stick(rng);
        d.pad.axes[kAxisRightX] = stick(rng);
        break;
      case 3:
        d.pad.axes[kAxisLeftX] = 0.5f * stick(rng);
        d.pad.axes[kAxisLeftY] = 0.5f * stick(rng);
        d.pad.axes[kAxisLT] = stick(rng);
        d.pad.axes[kAxisRT] = stick(rng);
        break;
      case 4:
        d.tap(kButtonBack);
        break;
      case 5:
        d.tap(std::array<int, 4>{kButtonA, kButtonB, kButtonX, kButtonY}[rng() % 4]);
        break;
      case 6:
        d.tap(kButtonRightStick);
        break;
      case 7:
        d.pad.axes[kAxisDpadY] = stick(rng) > 0 ? 1.0f : -1.0f;
        d.pad.buttons[kButtonLB] = rng() % 2;
        d.run_ms(200, check);
        d.pad.axes[kAxisDpadY] = 0.0f;
        d.pad.buttons[kButtonLB] = 0;
        break;
      case 8:
        d.pad.buttons[kButtonLeftStick] = 1;
        d.pad.axes[kAxisLeftX] = stick(rng);
        d.pad.axes[kAxisLeftY] = stick(rng);
        d.run_ms(300, check);
        d.pad.buttons[kButtonLeftStick] = 0;
        d.pad.axes[kAxisLeftX] = d.pad.axes[kAxisLeftY] = 0.0f;
        break;
      case 9: {  // link drop-out: 1 s (hold) or 3 s (lost, then Start again)
        const bool lost = rng() % 2;
        d.link = false;
        d.run_ms(lost ? 3000 : 1000, check);
        d.link = true;
        d.msg_origin_us = d.t_us;
        if (lost) d.tap(kButtonStart);
        break;
      }
      default:
        break;
    }
    for (int i = 0; i < 2000; ++i) {
      d.step_once();
      d.in.sensors.servo_angle_rad[i % kNumJoints] += noise(rng);
      check(d.out);
    }
  }
  EXPECT_TRUE(ok);
  EXPECT_GT(checked, 550000);  // taps run unchecked

  // Back to a plain stance: sticks centred, trot in place, stop.
  d.pad = Gamepad{};
  if (!d.out.active) d.tap(kButtonStart);
  if (d.out.command.walk) d.tap(kButtonBack);
  d.tap(kButtonB);
  d.tap(kButtonBack);
  d.run_ms(3000, check);
  // Gait timing is exact after ten minutes: the next swing lasts 400 ms to the microsecond.
  int swing_ms = 0;
  bool seen = false;
  while (d.out.in_swing[kLegFR]) d.step_once();
  for (int i = 0; i < 1600; ++i) {
    d.step_once();
    if (d.out.in_swing[kLegFR]) {
      ++swing_ms;
      seen = true;
    } else if (seen)
      break;
  }
  EXPECT_EQ(swing_ms, 400);
  d.run_ms(2000);
  d.tap(kButtonBack);
  d.run_ms(3000, check);
  EXPECT_TRUE(ok);
  ASSERT_FALSE(d.out.walking);
  for (int i = 0; i < kNumLegs; ++i) {
    const Vec3f n = neutral_paw_m(p, i, d.out.command.height_m);
    EXPECT_NEAR(d.out.paw_target_body_m[i][0], n[0] - d.out.command.slant_x_m, 5e-4f) << "leg " << i;
    EXPECT_NEAR(d.out.paw_target_body_m[i][1], n[1] - d.out.command.slant_y_m, 5e-4f) << "leg " << i;
    EXPECT_NEAR(d.out.paw_target_body_m[i][2], n[2], 5e-4f) << "leg " << i;
  }
  EXPECT_LT(std::fabs(d.out.roll_correction_rad), 0.01f);
  EXPECT_LT(std::fabs(d.out.pitch_correction_rad), 0.01f);
}

}  // namespace
}  // namespace hyperdog::controller
