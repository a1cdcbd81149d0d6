// Tests of safety_state_text (sim/run/protection_events.hpp), the video HUD's failsafe line:
// the failsafe state, each latched servo fault, an implausible IMU with its failed checks; and
// in two bundled scenarios, that the line names the injected fault once the controller finds it.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/model/loaded_model.hpp"
#include "sim/run/protection_events.hpp"
#include "sim/run/scenario_sim.hpp"
#include "sim/scenario/scenario.hpp"

namespace hyperdog::sim {
namespace {

TEST(SafetyStateText, NamesTheFailsafeEachServoFaultAndTheImuChecks) {
  controller::ControllerOutput o{};
  EXPECT_EQ(safety_state_text(o), "normal");
  o.failsafe = controller::FailsafeState::kLinkLost;
  EXPECT_EQ(safety_state_text(o), "link lost");
  o.failsafe = controller::FailsafeState::kServoFault;
  o.servo_fault[2] = controller::ServoFaultKind::kDead;   // FR knee
  o.servo_fault[9] = controller::ServoFaultKind::kStuck;  // BL hip
  o.servo_fault[10] = controller::ServoFaultKind::kWeak;  // BL upper
  EXPECT_EQ(safety_state_text(o), "servo fault FR_knee dead BL_hip stuck BL_upper weak");
  o = {};
  o.imu_plausible = false;
  o.imu_faults = controller::kImuFrozen | controller::kImuKinematicMismatch;
  EXPECT_EQ(safety_state_text(o), "normal IMU frozen paws-mismatch");
  o.imu_faults = controller::kImuSaturated | controller::kImuGyroMismatch | controller::kImuAccelMismatch;
  EXPECT_EQ(safety_state_text(o), "normal IMU saturated gyro-mismatch accel-mismatch");
  // Implausible with no check bit left (the hold after recovery starts): still said.
  o.imu_faults = 0;
  EXPECT_EQ(safety_state_text(o), "normal IMU implausible");
}

// The text the HUD would show at time t_s of a bundled scenario.
std::string text_at(const std::string& name, double t_s) {
  const Scenario s = load_scenario(std::string(HYPERDOG_SCENARIO_DIR) + "/" + name + ".yaml");
  ScenarioSim sim(s, load_model(s.model_path));
  const auto steps = static_cast<int64_t>(std::llround(t_s / s.timestep_s));
  while (sim.steps() < steps) sim.step();
  const controller::ControllerOutput* o = sim.controller_output();
  if (!o) return "(no controller)";
  return safety_state_text(*o);
}

TEST(SafetyStateText, TheFrozenImuOfTheBundledStandIsShown) {
  // Stuck from 2 s; the event expectation wants it found within 0.3 s.
  EXPECT_EQ(text_at("imu_stuck_stand_30s", 1.9), "normal");
  EXPECT_EQ(text_at("imu_stuck_stand_30s", 2.4), "normal IMU frozen");
}

TEST(SafetyStateText, TheDeadKneeOfTheBundledTrotIsShown) {
  // FR_lower_joint (channel 2, the FR knee) dead from 4 s, found within 0.3 s.
  EXPECT_EQ(text_at("servo_dead_knee_trot", 3.9), "normal");
  EXPECT_EQ(text_at("servo_dead_knee_trot", 4.4), "servo fault FR_knee dead");
}

}  // namespace
}  // namespace hyperdog::sim
