// The bundled suite (scenarios/): every file loads, states what it expects, and the
// expectations test the behaviour they are about: switching a controller feature off makes
// the scenarios that depend on it fail, on the expectation that watches it.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/run/runner.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> bundled() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(HYPERDOG_SCENARIO_DIR))
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(BundledScenarios, AtLeastFifteenEachLoadsAndExpectsSomething) {
  const std::vector<std::string> files = bundled();
  EXPECT_GE(files.size(), 15u);
  std::set<std::string> names;
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    const Scenario s = load_scenario(f);
    EXPECT_TRUE(names.insert(s.name).second) << "duplicate scenario name " << s.name;
    EXPECT_FALSE(s.description.empty());
    EXPECT_GE(s.expectations.size(), 3u);
    const bool no_fall = std::any_of(s.expectations.begin(), s.expectations.end(),
                                     [](const Expectation& e) { return e.kind_name() == "no_fall"; });
    EXPECT_TRUE(no_fall) << "every bundled scenario checks that the robot does not fall";
  }
}

// The scenario with a controller switch appended (the bundled files have no `controller`
// section of their own), run to the end.
RunResult run_without(const std::string& name, const std::string& controller_key) {
  const std::string path = std::string(HYPERDOG_SCENARIO_DIR) + "/" + name + ".yaml";
  std::string text = text_of(path);
  EXPECT_EQ(text.find("\ncontroller:"), std::string::npos) << name << " already has a controller section";
  text += "\ncontroller:\n  " + controller_key + ": false\n";
  const Scenario s = parse_scenario(text, path);
  RunOptions o;
  o.out_dir = (fs::temp_directory_path() / ("hyperdog_bundled_" + name + "_" + controller_key)).string();
  return run_scenario(s, load_model(s.model_path), o);
}

// The scenario with `on` in its text replaced by `off` (a switch of its own controller
// section), run to the end.
RunResult run_switched(const std::string& name, const std::string& on, const std::string& off, const std::string& tag) {
  const std::string path = std::string(HYPERDOG_SCENARIO_DIR) + "/" + name + ".yaml";
  std::string text = text_of(path);
  const size_t at = text.find(on);
  EXPECT_NE(at, std::string::npos) << name << " has no '" << on << "'";
  if (at != std::string::npos) text.replace(at, on.size(), off);
  const Scenario s = parse_scenario(text, path);
  RunOptions o;
  o.out_dir = (fs::temp_directory_path() / ("hyperdog_bundled_" + name + "_" + tag)).string();
  return run_scenario(s, load_model(s.model_path), o);
}

bool failed(const RunResult& r, const std::string& expectation) {
  for (const ExpectationResult& e : r.expectations)
    if (e.name == expectation) return !e.passed;
  ADD_FAILURE() << "no expectation " << expectation << " in " << r.scenario;
  return false;
}

TEST(BundledScenarios, WithoutTheAttitudeFeedbackTheSlopesFail) {
  const RunResult up = run_without("slope_10_up", "attitude_feedback");
  EXPECT_FALSE(up.passed);
  EXPECT_TRUE(failed(up, "body_kept_level"));
  const RunResult down = run_without("slope_20_down", "attitude_feedback");
  EXPECT_FALSE(down.passed);
  // Without levelling the descent fails: the robot pitches over, stalls short of the bottom,
  // or the FR knee stalls under the load, the servo fault monitor takes it for stuck and the
  // robot sits down short of the bottom (which one depends on small differences).
  EXPECT_TRUE(failed(down, "no_fall") || failed(down, "distance") || failed(down, "reached_the_bottom"))
      << "without levelling the descent fails";
}

TEST(BundledScenarios, WithoutTheBodyLeanTheWalkFails) {
  const RunResult r = run_without("walk_forward", "body_lean");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "max_tilt"));
  EXPECT_TRUE(failed(r, "max_stance_slip"));
}

// Touchdown matching: the slip scenarios (their controller section switches it on) pass with
// it and their slip bounds fail without it (linear swings that land moving forward, stances
// not tied to the body command).
TEST(BundledScenarios, WithoutTouchdownMatchingThePawsSlip) {
  for (const char* name : {"slip_short_trot_forward", "slip_trot_backward", "slip_walk_forward"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_switched(name, "touchdown_matching: true", "touchdown_matching: false", "no_matching");
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(failed(r, "mean_stance_slip"));
  }
}

// A `speed_*` scenario (its controller section switches the velocity loop on) with the loop
// switched off instead, run to the end.
RunResult run_without_velocity_loop(const std::string& name) {
  const std::string path = std::string(HYPERDOG_SCENARIO_DIR) + "/" + name + ".yaml";
  std::string text = text_of(path);
  const std::string on = "velocity.enabled: true";
  const size_t at = text.find(on);
  EXPECT_NE(at, std::string::npos) << name << " does not switch the velocity loop on";
  if (at != std::string::npos) text.replace(at, on.size(), "velocity.enabled: false");
  const Scenario s = parse_scenario(text, path);
  RunOptions o;
  o.out_dir = (fs::temp_directory_path() / ("hyperdog_bundled_" + name + "_params")).string();
  return run_scenario(s, load_model(s.model_path), o);
}

TEST(BundledScenarios, WithoutTheVelocityLoopSpeedAndHeadingAreLost) {
  // Full stick, the classic trot, sideways and backward: too slow without the loop; full
  // stick and sideways also yaw away.
  for (const char* name :
       {"speed_trot_full_stick", "speed_trot_sideways", "speed_trot_backward", "speed_trot_classic"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_without_velocity_loop(name);
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(failed(r, "speed_ratio"));
    const std::string n = name;
    if (n == "speed_trot_full_stick" || n == "speed_trot_sideways") {
      EXPECT_TRUE(failed(r, "heading_drift"));
    }
  }
}

// The scenario with a controller parameter file appended (`controller: params:` inline).
RunResult run_with_param(const std::string& name, const std::string& group, const std::string& key,
                         const std::string& value) {
  const std::string path = std::string(HYPERDOG_SCENARIO_DIR) + "/" + name + ".yaml";
  std::string text = text_of(path);
  EXPECT_EQ(text.find("\ncontroller:"), std::string::npos) << name << " already has a controller section";
  text += "\ncontroller:\n  params:\n    " + group + ":\n      " + key + ": " + value + "\n";
  const Scenario s = parse_scenario(text, path);
  RunOptions o;
  o.out_dir = (fs::temp_directory_path() / ("hyperdog_bundled_" + name + "_" + group + "_" + key)).string();
  return run_scenario(s, load_model(s.model_path), o);
}

TEST(BundledScenarios, WithoutTheServoFaultMonitorTheFaultsGoUnnoticed) {
  for (const char* name :
       {"servo_dead_knee_trot", "servo_dead_hip_trot", "servo_stuck_knee_trot", "servo_weak_knee_trot"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_with_param(name, "faults", "enabled", "false");
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(failed(r, "fault_detected"));
    EXPECT_TRUE(failed(r, "lowered"));
  }
}

TEST(BundledScenarios, WithTheStuckRulesAngleBandAloneTheLoadedDescentsSitDown) {
  // Without the flat-current test the healthy front knee, loaded near stall on the levelled
  // 2 kg descents, is taken for jammed: the robot sits down short of the commanded speed.
  for (const char* name : {"slope_level_10_down_2kg", "slope_level_15_down_2kg"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_with_param(name, "faults", "stuck_flat_current", "false");
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(failed(r, "speed"));
  }
}

}  // namespace
}  // namespace hyperdog::sim
