// Servo fault monitor on synthetic channels: each fault kind found within its hold time and
// classified, a healthy servo's gait peaks (stall current for a few hundred ms, large swing
// errors at speed) never flagged, and the controller's servo-fault failsafe and its latch.
#include <gtest/gtest.h>

#include <cmath>

#include "hyperdog/controller/servo_faults.hpp"
#include "test_driver.hpp"

namespace hyperdog::controller {
namespace {

constexpr float kDeg = 0.017453292f;
constexpr int kCh = 2;  // the channel under test (FR knee); the others track perfectly

// One channel driven by a synthetic command, angle and current at 1 kHz; the other channels
// echo their command with the idle current.
struct Bench {
  ServoFaultParams p{};
  ServoFaultState s{};
  std::array<float, kNumJoints> cmd{}, q{}, i{};
  uint64_t t_us = 0;
  uint64_t found_us = 0;  // first step a fault was reported (0: none)

  Bench() {
    cmd.fill(1.0f);
    q.fill(1.0f);
    i.fill(0.15f);
  }
  void step(bool driven = true) {
    if (servo_faults_step(p, s, driven, cmd, q, i, t_us, 0.001f) && found_us == 0) found_us = t_us;
    t_us += 1000;
  }
  ServoFaultKind kind() const { return s.channel[kCh].kind; }
};

TEST(ServoFaults, DeadChannelFoundWithinItsHoldTime) {
  // The command moves away at 2 rad/s; the unpowered servo neither moves nor draws current.
  Bench b;
  for (int k = 0; k < 100; ++k) b.step();
  const uint64_t onset_us = b.t_us;
  b.i[kCh] = 0.0f;
  for (int k = 0; k < 400 && b.kind() == ServoFaultKind::kNone; ++k) {
    b.cmd[kCh] -= 0.002f;
    b.step();
  }
  EXPECT_EQ(b.kind(), ServoFaultKind::kDead);
  // The error passes 1.5 deg once the window has moved on (~35 ms), then the 100 ms hold.
  EXPECT_GE(b.found_us - onset_us, b.p.dead_time_us);
  EXPECT_LT(b.found_us - onset_us, 300000u);
  for (int c = 0; c < kNumJoints; ++c) {
    if (c != kCh) {
      EXPECT_EQ(b.s.channel[c].kind, ServoFaultKind::kNone) << c;
    }
  }
}

// A dead servo whose joint the other legs carry along its command: no tracking error, no
// current. The quiet rule (dead_quiet_time_us at 150 ms) finds it once the filtered current has
// stayed below 0.05 A that long; with the rule off (0, the default) nothing is found.
TEST(ServoFaults, DeadChannelThatFollowsItsCommandFoundByItsMissingCurrent) {
  for (const bool quiet_rule : {true, false}) {
    SCOPED_TRACE(quiet_rule);
    Bench b;
    ASSERT_EQ(b.p.dead_quiet_time_us, 0u);
    if (quiet_rule) b.p.dead_quiet_time_us = 150000;
    for (int k = 0; k < 100; ++k) b.step();
    const uint64_t onset_us = b.t_us;
    b.i[kCh] = 0.0f;
    for (int k = 0; k < 400 && b.kind() == ServoFaultKind::kNone; ++k) {
      b.cmd[kCh] -= 0.002f;
      b.q[kCh] = b.cmd[kCh];
      b.step();
    }
    if (quiet_rule) {
      EXPECT_EQ(b.kind(), ServoFaultKind::kDead);
      EXPECT_GE(b.found_us - onset_us, b.p.dead_quiet_time_us);
      EXPECT_LT(b.found_us - onset_us, b.p.dead_quiet_time_us + 100000u);
    } else {
      EXPECT_EQ(b.kind(), ServoFaultKind::kNone);
    }
  }
}

TEST(ServoFaults, StuckChannelFoundAndNotTakenForDead) {
  // Jammed: the angle stays while the command moves away; the stalled motor draws 5.6 A.
  Bench b;
  for (int k = 0; k < 100; ++k) b.step();
  const uint64_t onset_us = b.t_us;
  for (int k = 0; k < 500 && b.kind() == ServoFaultKind::kNone; ++k) {
    b.cmd[kCh] += 0.003f;
    b.i[kCh] = 5.6f;
    b.step();
  }
  EXPECT_EQ(b.kind(), ServoFaultKind::kStuck);
  EXPECT_GE(b.found_us - onset_us, b.p.stuck_time_us);
  EXPECT_LT(b.found_us - onset_us, 300000u);
}

TEST(ServoFaults, WeakChannelFoundFromTheMissingCurrent) {
  // A 15 deg step the servo cannot follow under load: full drive, at rest, 2 A where a
  // healthy servo draws 5.8 A.
  Bench b;
  for (int k = 0; k < 100; ++k) b.step();
  const uint64_t onset_us = b.t_us;
  b.cmd[kCh] += 15.0f * kDeg;
  b.i[kCh] = 2.0f;
  for (int k = 0; k < 400 && b.kind() == ServoFaultKind::kNone; ++k) b.step();
  EXPECT_EQ(b.kind(), ServoFaultKind::kWeak);
  EXPECT_GE(b.found_us - onset_us, b.p.weak_time_us);
  EXPECT_LT(b.found_us - onset_us, 300000u);
}

TEST(ServoFaults, NoAlarmOnHealthyGaitPeaks) {
  // A healthy servo over many strides: a swing where the command runs ahead by 25 deg while
  // the servo moves toward it near its no-load speed (back-EMF: little current), then a
  // stance where it stalls at 5.8 A for 280 ms with an 8 deg error under the load, then tracks.
  Bench b;
  for (int k = 0; k < 100; ++k) b.step();
  for (int stride = 0; stride < 20; ++stride) {
    for (int k = 0; k < 200; ++k) {  // swing: command ahead, servo following at 6 rad/s
      b.cmd[kCh] = 1.0f + 25.0f * kDeg;
      b.q[kCh] = std::min(b.q[kCh] + 0.006f, b.cmd[kCh]);
      b.i[kCh] = b.q[kCh] < b.cmd[kCh] ? 5.82f * (1.0f - 6.0f / 6.98f) : 0.15f;
      b.step();
    }
    for (int k = 0; k < 280; ++k) {  // loaded stance: stalled 8 deg short
      b.cmd[kCh] = 1.0f;
      b.q[kCh] = 1.0f + 8.0f * kDeg;
      b.i[kCh] = 5.8f;
      b.step();
    }
    for (int k = 0; k < 120; ++k) {  // a short overload: 15 deg behind, stalled, for 100 ms
      b.q[kCh] = 1.0f + (k < 100 ? 15.0f * kDeg : 0.0f);
      b.i[kCh] = k < 100 ? 5.8f : 0.2f;
      b.step();
    }
  }
  EXPECT_EQ(b.found_us, 0u);
  EXPECT_FALSE(servo_faults_any(b.s));
}

TEST(ServoFaults, NoiseAndDeadbandAloneNeverTrip) {
  // A servo resting in its deadband with current-sensor noise (0.02 A, 1 sigma) and pot
  // quantization (0.2 deg steps) for 10 s.
  Bench b;
  uint32_t x = 12345;
  for (int k = 0; k < 10000; ++k) {
    x = x * 1664525u + 1013904223u;
    const float u = static_cast<float>(x >> 8) / 16777216.0f - 0.5f;
    b.i[kCh] = 0.15f + 0.07f * u;
    b.q[kCh] = 1.0f + std::round(0.3f * u / 0.2f) * 0.2f * kDeg;
    b.step();
  }
  EXPECT_EQ(b.found_us, 0u);
}

TEST(ServoFaults, OffOrLimpFindsNothing) {
  // A dead channel's signature, but with the monitor off, or with the servos limp.
  for (bool enabled : {false, true}) {
    Bench b;
    b.p.enabled = enabled;
    b.i[kCh] = 0.0f;
    b.cmd[kCh] = 1.5f;
    for (int k = 0; k < 1000; ++k) b.step(/*driven=*/!enabled);
    EXPECT_EQ(b.kind(), ServoFaultKind::kNone) << enabled;
  }
}

TEST(ServoFaults, ClearPossibleOnlyOnceTheChannelTracksAgain) {
  Bench b;
  b.i[kCh] = 0.0f;
  b.cmd[kCh] = 1.5f;
  for (int k = 0; k < 300; ++k) b.step();
  ASSERT_EQ(b.kind(), ServoFaultKind::kDead);
  EXPECT_FALSE(servo_faults_clear_possible(b.p, b.s));
  b.q[kCh] = 1.5f;  // repaired: tracks with its idle current
  b.i[kCh] = 0.15f;
  for (int k = 0; k < 100; ++k) b.step();
  EXPECT_TRUE(servo_faults_clear_possible(b.p, b.s));
  servo_faults_clear(b.s);
  EXPECT_FALSE(servo_faults_any(b.s));
}

// The controller with a dead FR knee: sensors echo the command but for channel 2, frozen
// with no current.
void step_with_dead_knee(test::Driver& d, float frozen_rad) {
  d.in.sensors.servo_angle_rad = d.out.servo_angle_rad;
  d.in.sensors.servo_angle_rad[kCh] = frozen_rad;
  d.in.sensors.servo_current_A.fill(0.3f);
  d.in.sensors.servo_current_A[kCh] = 0.0f;
  d.step_once();
}

TEST(ServoFaults, ControllerStopsLowersAndLatchesUntilStartWithTheFaultGone) {
  test::Driver d;
  d.in.sensors.imu.valid = true;
  d.pad.axes[kAxisRightY] = 0.4f;
  d.start_walking(kButtonY);
  d.run_ms(1000);
  ASSERT_TRUE(d.out.walking);
  d.echo_sensors = false;
  const float frozen = d.out.servo_angle_rad[kCh] + 20.0f * kDeg;  // the dead knee sagged
  for (int k = 0; k < 300; ++k) step_with_dead_knee(d, frozen);
  EXPECT_EQ(d.out.servo_fault[kCh], ServoFaultKind::kDead);
  EXPECT_EQ(d.out.failsafe, FailsafeState::kServoFault);
  EXPECT_TRUE(d.out.servos_enabled) << "the policy holds the lowered pose";
  for (int k = 0; k < 2000; ++k) step_with_dead_knee(d, frozen);
  EXPECT_FALSE(d.out.walking);
  EXPECT_FALSE(d.out.active);
  EXPECT_NEAR(d.out.body_pose.height_m, d.params.failsafe.link_lost_height_m, 1e-4f);
  EXPECT_NEAR(d.out.body_pose.roll_rad, 0.0f, 1e-4f);
  EXPECT_NEAR(d.out.body_pose.pitch_rad, 0.0f, 1e-4f);

  // Start with the knee still dead: latched.
  d.pad.buttons[kButtonStart] = 1;
  for (int k = 0; k < 40; ++k) step_with_dead_knee(d, frozen);
  d.pad.buttons[kButtonStart] = 0;
  for (int k = 0; k < 400; ++k) step_with_dead_knee(d, frozen);
  EXPECT_EQ(d.out.failsafe, FailsafeState::kServoFault);

  // Repaired (tracks again with current), then Start: cleared, inactive, standing.
  d.echo_sensors = true;
  d.in.sensors.servo_current_A.fill(0.3f);
  d.run_ms(200);
  d.tap(kButtonStart);
  EXPECT_EQ(d.out.failsafe, FailsafeState::kNormal);
  EXPECT_EQ(d.out.servo_fault[kCh], ServoFaultKind::kNone);
  EXPECT_FALSE(d.out.active);
}

TEST(ServoFaults, ControllerWithTheMonitorOffKeepsWalking) {
  ControllerParams p = test::model_params();
  p.faults.enabled = false;
  test::Driver d(p);
  d.in.sensors.imu.valid = true;
  d.pad.axes[kAxisRightY] = 0.4f;
  d.start_walking(kButtonY);
  d.run_ms(1000);
  d.echo_sensors = false;
  const float frozen = d.out.servo_angle_rad[kCh] + 20.0f * kDeg;
  for (int k = 0; k < 1000; ++k) step_with_dead_knee(d, frozen);
  EXPECT_EQ(d.out.failsafe, FailsafeState::kNormal);
  EXPECT_TRUE(d.out.walking);
}

// ---- The stuck rule: a jam against a loaded or blocked healthy servo ----
// With the error beyond the full-drive error the drive is saturated, so a jammed motor (no
// back-EMF) draws supply voltage / winding resistance: its filtered current moves only with
// the battery. A healthy servo under a varying load turns a little, and its current swings
// with its speed.

// One synthetic stuck episode: from `onset_us` the command runs 20 deg ahead at 1 rad/s; the
// angle and current come from `angle_deg(t_s)` (offset from the start) and `current(t_s)`.
template <typename Angle, typename Current>
Bench run_stuck_episode(ServoFaultParams p, Angle angle_deg, Current current, int steps = 600) {
  Bench b;
  b.p = p;
  for (int k = 0; k < 100; ++k) b.step();
  const float start = b.q[kCh];
  for (int k = 0; k < steps; ++k) {
    const float t_s = 0.001f * static_cast<float>(k);
    b.cmd[kCh] = start - 20.0f * kDeg - std::min(1.0f * t_s, 0.2f);
    b.q[kCh] = start + angle_deg(t_s) * kDeg;
    b.i[kCh] = current(t_s);
    b.step();
  }
  return b;
}

TEST(ServoFaultsStuck, JamRockingInItsComplianceWithAFlatCurrentIsFound) {
  // Rocking by +-2 deg at touchdowns (8 Hz), the current 5.5 A with a 0.1 A battery ripple.
  const Bench b = run_stuck_episode(
      ServoFaultParams{}, [](float t) { return 2.0f * std::sin(50.0f * t); },
      [](float t) { return 5.5f + 0.05f * std::sin(20.0f * t); });
  EXPECT_EQ(b.kind(), ServoFaultKind::kStuck);
  EXPECT_GE(b.found_us, 100000u + b.p.stuck_time_us);
  EXPECT_LT(b.found_us, 100000u + 300000u);
}

TEST(ServoFaultsStuck, LoadedKneeWithASwingingCurrentIsNotStuck) {
  // A healthy knee near stall under a 2 kg load: the error stays above 12 deg, the angle
  // within 3 deg, the current swings between 3.6 and 6.5 A as the load moves (2.5 Hz).
  auto angle = [](float t) { return 1.5f * std::sin(15.7f * t); };
  auto current = [](float t) { return 5.05f + 1.45f * std::sin(15.7f * t + 1.0f); };
  const Bench on = run_stuck_episode(ServoFaultParams{}, angle, current, 2000);
  EXPECT_EQ(on.found_us, 0u);
  EXPECT_FALSE(servo_faults_any(on.s));
  // The angle band alone takes it for jammed.
  ServoFaultParams band_only{};
  band_only.stuck_flat_current = false;
  const Bench off = run_stuck_episode(band_only, angle, current, 2000);
  EXPECT_EQ(off.kind(), ServoFaultKind::kStuck);
}

TEST(ServoFaultsStuck, LoadedKneeClosingOnTheCommandIsNotStuck) {
  // The knee closes on the command by 3.5 deg (inside the band) while its current falls
  // from 6.2 to 4.4 A as the load shifts.
  auto angle = [](float t) { return -3.5f * std::min(t / 0.35f, 1.0f); };
  auto current = [](float t) { return 6.2f - 1.8f * std::min(t / 0.35f, 1.0f); };
  const Bench b = run_stuck_episode(ServoFaultParams{}, angle, current, 350);
  EXPECT_EQ(b.found_us, 0u);
  ServoFaultParams band_only{};
  band_only.stuck_flat_current = false;
  EXPECT_EQ(run_stuck_episode(band_only, angle, current, 350).kind(), ServoFaultKind::kStuck);
}

TEST(ServoFaultsStuck, PawPushedAgainstARiserForASwingIsNotStuck) {
  // An upper leg whose paw meets a step riser mid-swing: stalled 20 deg short while the body
  // moves on; the load rises and falls (4.9 -> 5.5 -> 4.3 A over 200 ms) and the leg gives
  // by 1 deg, then the paw rides up and the leg tracks again.
  auto angle = [](float t) { return t < 0.1f ? 10.0f * t : 1.0f; };
  auto current = [](float t) { return t < 0.1f ? 4.9f + 6.0f * t : 5.5f - 12.0f * std::min(t - 0.1f, 0.1f); };
  for (bool flat_current : {true, false}) {
    ServoFaultParams p{};
    p.stuck_flat_current = flat_current;
    Bench b = run_stuck_episode(p, angle, current, 200);
    b.q[kCh] = b.cmd[kCh];
    b.i[kCh] = 0.3f;
    for (int k = 0; k < 200; ++k) b.step();
    // The angle band alone takes the pushing leg for jammed.
    EXPECT_EQ(b.kind(), flat_current ? ServoFaultKind::kNone : ServoFaultKind::kStuck) << flat_current;
  }
}

TEST(ServoFaultsStuck, KnownLimitABlockThatHoldsStillAtStallIsTakenForAJam) {
  // A block that holds a healthy servo motionless at a flat stall current for longer than
  // the hold shows the jam's signature exactly: angle and current cannot tell them apart.
  const Bench b = run_stuck_episode(
      ServoFaultParams{}, [](float) { return 0.0f; }, [](float) { return 5.4f; });
  EXPECT_EQ(b.kind(), ServoFaultKind::kStuck);
}

}  // namespace
}  // namespace hyperdog::controller
