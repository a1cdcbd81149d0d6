// Firmware-in-the-loop: the firmware writes its 20 ms PWM frame one leg per tick (ticks 0..3),
// all four legs from the controller output of the frame's first tick. With each leg's burst
// carrying the output of its own tick (FirmwareConfig::pwm_frame_snapshot false), one frame
// mixes four controller steps, the front legs' commands 3 and 2 ms older than the rear
// left's, and the levelled climbs the in-process controller makes fall short of their bounds.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sim/app/firmware_loop.hpp"
#include "sim/run/runner.hpp"
#include "sim/run/scenario_sim.hpp"
#include "tests/common/firmware_run.hpp"

#ifndef HYPERDOG_SCENARIO_DIR
#error "HYPERDOG_SCENARIO_DIR must name scenarios/"
#endif

namespace hyperdog::sim {
namespace {

FirmwareLoopOptions with_snapshot(bool on) {
  FirmwareLoopOptions f;
  f.pwm_frame_snapshot = on;
  return f;
}

// Trotting over [1, 4] s: the PWM frames (checked once their four bursts are written, after
// the frame's tick 3) whose 12 counts are not those of the output at the frame's tick 0.
struct FrameCheck {
  int frames = 0, mixed = 0;
};
FrameCheck check_frames(bool snapshot) {
  Scenario s = load_scenario(std::string(HYPERDOG_SCENARIO_DIR) + "/trot_forward.yaml");
  s.duration_s = 4.0;
  const LoadedModel model = load_model(s.model_path);
  ScenarioSim sim(s, model, firmware_in_loop(with_snapshot(snapshot)));
  const FirmwareInLoop* fw = firmware_of(sim);
  EXPECT_NE(fw, nullptr);
  if (fw == nullptr) return {};
  const uint32_t frame_ticks = fw->firmware().config().pwm_refresh_ticks;
  std::array<float, kNumServos> first_tick{};
  FrameCheck c;
  uint32_t ticks = 0;
  const int64_t steps = std::llround(s.duration_s / s.timestep_s);
  for (int64_t k = 0; k < steps; ++k) {
    sim.step();
    const firmware::Firmware& f = fw->firmware();
    if (f.status().ticks == ticks) continue;  // no firmware tick in this physics step
    ticks = f.status().ticks;
    const uint32_t slot = (ticks - 1) % frame_ticks;
    if (slot == 0) first_tick = f.output().servo_angle_rad;
    if (slot != 3 || k * s.timestep_s < 1.0 || !f.status().outputs_on) continue;
    firmware::ServoOutput expect = f.servo_output();  // a copy: counts_for counts rejections
    bool mixed = false;
    for (int ch = 0; ch < kNumServos; ++ch)
      mixed = mixed || f.pwm_counts()[ch] != expect.counts_for(ch, first_tick[ch]);
    ++c.frames;
    c.mixed += mixed ? 1 : 0;
  }
  std::printf("snapshot %s: %d of %d frames mix controller steps\n", snapshot ? "on" : "off", c.mixed, c.frames);
  return c;
}

TEST(FirmwarePwmFrame, OneFrameCarriesOneControllerStep) {
  const FrameCheck on = check_frames(true);
  EXPECT_GT(on.frames, 100);
  EXPECT_EQ(on.mixed, 0);
  // Without the snapshot about half of the trotting frames mix steps (a leg that moves less
  // than one PWM count, 4.9 us, in 3 ms gets the same counts either way).
  const FrameCheck off = check_frames(false);
  EXPECT_GT(off.mixed, off.frames / 4);
}

struct Case {
  const char* scenario;
  const char* expectation;  // the one the mixed frames fail
};

class PwmFrameScenario : public ::testing::TestWithParam<Case> {};

// With the climbing touchdowns (matched landings above a 12 deg climb) or the climbing swings
// (eased above 4 deg) these climbs keep their bounds even with mixed frames; the linear landings
// are the ones the frames' timing matters to.
TEST_P(PwmFrameScenario, PassesWithOneStepPerFrameAndNotWithMixedFrames) {
  const Case c = GetParam();
  test::expect_firmware_feature_needed(c.scenario, c.expectation, with_snapshot(true), with_snapshot(false),
                                       "mixed frames", "pwm_frame", "gait: {climb_matching: false, climb_ease: 0}\n");
}

INSTANTIATE_TEST_SUITE_P(FirmwarePwmFrame, PwmFrameScenario,
                         ::testing::Values(Case{"slope_level_15_up", "speed"}, Case{"slope_20_up", "distance"}),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.scenario); });

}  // namespace
}  // namespace hyperdog::sim
