// Firmware-in-the-loop with the servos' potentiometers on the firmware's ADCs: in the bundled
// servo fault scenarios (dead, stuck, weak) the controller in the firmware finds the fault
// within the scenario's 0.3 s, its thermal protection on and cutting nothing off; with the
// potentiometer ADCs removed from the board (the last command as the angle feedback) the
// fault monitor sees no tracking error, the fault is not found and the runs fail.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "sim/app/firmware_loop.hpp"
#include "sim/run/runner.hpp"
#include "sim/run/scenario_sim.hpp"

#ifndef HYPERDOG_SCENARIO_DIR
#error "HYPERDOG_SCENARIO_DIR must name scenarios/"
#endif

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

// A bundled scenario through the run loop with the firmware in the loop, into a fresh folder.
RunResult firmware_run(const std::string& name, bool angle_feedback) {
  const Scenario s = load_scenario(std::string(HYPERDOG_SCENARIO_DIR) + "/" + name + ".yaml");
  const LoadedModel model = load_model(s.model_path);
  RunOptions o;
  o.out_dir = (fs::temp_directory_path() /
               ("hyperdog_firmware_angle_feedback_" + name + (angle_feedback ? "_pots" : "_no_pots")))
                  .string();
  fs::remove_all(o.out_dir);
  o.telemetry_rate_Hz = 50.0;
  FirmwareLoopOptions f;
  f.angle_feedback = angle_feedback;
  o.external_controller = firmware_in_loop(f);
  return run_scenario(s, model, o);
}

const ExpectationResult* find(const RunResult& r, const std::string& name) {
  for (const ExpectationResult& e : r.expectations)
    if (e.name == name) return &e;
  return nullptr;
}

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
  const RunResult on = firmware_run(name, true);
  const ExpectationResult* found_on = find(on, "fault_detected");
  ASSERT_NE(found_on, nullptr) << name << ": no fault_detected expectation";
  EXPECT_TRUE(found_on->passed) << name << ": " << found_on->reason;
  bool found = false;
  for (const ProtectionEvent& e : on.events) {
    EXPECT_NE(e.kind, "current_latch") << e.message();
    found = found || e.kind == "servo_fault";
  }
  EXPECT_TRUE(found) << name << ": no servo_fault event with the firmware in the loop";

  const RunResult off = firmware_run(name, false);
  EXPECT_FALSE(off.passed) << name << " passed with the last command as the angle feedback";
  const ExpectationResult* fault = find(off, "fault_detected");
  ASSERT_NE(fault, nullptr) << name << ": no fault_detected expectation";
  EXPECT_FALSE(fault->passed) << name << ": the fault was found without the potentiometers";
}

INSTANTIATE_TEST_SUITE_P(FirmwareInLoop, ServoFaultScenario,
                         ::testing::Values("servo_dead_hip_trot", "servo_dead_knee_trot", "servo_stuck_knee_trot",
                                           "servo_weak_knee_trot"));

}  // namespace
}  // namespace hyperdog::sim
