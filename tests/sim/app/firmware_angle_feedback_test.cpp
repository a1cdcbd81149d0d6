// Firmware-in-the-loop with the servos' potentiometers on the firmware's ADCs: in the bundled
// servo fault scenarios (dead, stuck, weak) the controller in the firmware finds the fault
// within the scenario's 0.3 s, its thermal protection on and cutting nothing off; with the
// potentiometer ADCs removed from the board (the last command as the angle feedback) the
// fault monitor sees no tracking error, the fault is not found and the runs fail.

#include <gtest/gtest.h>

#include <cmath>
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

// Angles in the loop: the firmware's controller input is the twin's potentiometer reading
// through the ADC (within a code and the 4-tick refresh), not its own command.
TEST(FirmwareInLoop, TheControllerReadsThePotentiometersThroughTheAdcs) {
  Scenario s = load_scenario(std::string(HYPERDOG_SCENARIO_DIR) + "/trot_forward.yaml");
  s.duration_s = 3.0;
  const LoadedModel model = load_model(s.model_path);
  ScenarioSim sim(s, model, firmware_in_loop());
  const FirmwareInLoop* fw = firmware_of(sim);
  ASSERT_NE(fw, nullptr);
  ASSERT_TRUE(fw->status().angle_sense);
  double max_err_rad = 0, max_cmd_diff_rad = 0;
  const int64_t steps = std::llround(s.duration_s / s.timestep_s);
  const int64_t from = std::llround(2.0 / s.timestep_s);
  for (int64_t k = 0; k < steps; ++k) {
    sim.step();
    if (k < from) continue;
    const auto& in = fw->firmware().input().sensors.servo_angle_rad;
    const auto& pot = sim.twin()->sensors().servo_angle_rad;
    const auto& cmd = fw->output().servo_angle_rad;
    for (int ch = 0; ch < kNumServos; ++ch) {
      max_err_rad = std::max(max_err_rad, static_cast<double>(std::fabs(in[ch] - pot[ch])));
      max_cmd_diff_rad = std::max(max_cmd_diff_rad, static_cast<double>(std::fabs(in[ch] - cmd[ch])));
    }
  }
  // A trotting servo turns at most ~5 rad/s: 8 ms between reads of a channel is 0.04 rad.
  EXPECT_LT(max_err_rad, 0.05);
  // ... and the measured angles are not the commands (the servos lag them while trotting).
  EXPECT_GT(max_cmd_diff_rad, 0.05);
}

class ServoFaultScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(ServoFaultScenario, FoundWithThePotentiometersAndNotWithout) {
  const std::string name = GetParam();
  FirmwareLoopOptions pots;
  const RunResult on = test::run_bundled_in_firmware(name, pots, "angle_feedback_pots");
  EXPECT_FALSE(test::failed(on, "fault_detected")) << name << ": the fault was not found with the potentiometers";
  bool found = false;
  for (const ProtectionEvent& e : on.events) {
    EXPECT_NE(e.kind, "current_latch") << e.message();
    found = found || e.kind == "servo_fault";
  }
  EXPECT_TRUE(found) << name << ": no servo_fault event with the firmware in the loop";

  FirmwareLoopOptions no_pots;
  no_pots.angle_feedback = false;
  const RunResult off = test::run_bundled_in_firmware(name, no_pots, "angle_feedback_no_pots");
  EXPECT_FALSE(off.passed) << name << " passed with the last command as the angle feedback";
  EXPECT_TRUE(test::failed(off, "fault_detected")) << name << ": the fault was found without the potentiometers";
}

INSTANTIATE_TEST_SUITE_P(FirmwareInLoop, ServoFaultScenario,
                         ::testing::Values("servo_dead_hip_trot", "servo_dead_knee_trot", "servo_stuck_knee_trot",
                                           "servo_weak_knee_trot"));

}  // namespace
}  // namespace hyperdog::sim
