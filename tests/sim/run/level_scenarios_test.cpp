// The IMU plausibility check and the reach-aware levelling, through their bundled scenarios:
// with the feature switched off (a controller parameter set to false), the expectation that
// watches it fails.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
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

// The bundled scenario with one boolean controller parameter set to false, run to the end.
RunResult run_with_param_off(const std::string& name, const std::string& param) {
  const std::string path = std::string(HYPERDOG_SCENARIO_DIR) + "/" + name + ".yaml";
  std::string text = text_of(path);
  EXPECT_EQ(text.find("\ncontroller:"), std::string::npos) << name << " already has a controller section";
  text += "\ncontroller:\n  params:\n    " + param + ": false\n";
  const Scenario s = parse_scenario(text, path);
  RunOptions o;
  o.out_dir = (fs::temp_directory_path() / ("hyperdog_level_" + name + "_" + param)).string();
  return run_scenario(s, load_model(s.model_path), o);
}

bool failed(const RunResult& r, const std::string& expectation) {
  for (const ExpectationResult& e : r.expectations)
    if (e.name == expectation) return !e.passed;
  ADD_FAILURE() << "no expectation " << expectation << " in " << r.scenario;
  return false;
}

TEST(LevelScenarios, WithoutThePlausibilityCheckAStuckImuTiltsTheBody) {
  const RunResult r = run_with_param_off("imu_stuck_stand_30s", "imu_check.enabled");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "max_tilt")) << "levelling on a frozen reading winds the body over";
  EXPECT_TRUE(failed(r, "frozen_imu_found"));
}

TEST(LevelScenarios, WithoutThePlausibilityCheckASaturatedImuDropsTheRobot) {
  const RunResult r = run_with_param_off("imu_saturated_stand", "imu_check.enabled");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "still_standing")) << "the railed attitude reads as a fall: servos off";
}

TEST(LevelScenarios, WithoutThePlausibilityCheckADriftingImuTiltsTheBody) {
  const RunResult r = run_with_param_off("imu_drift_stand", "imu_check.enabled");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "max_tilt"));
}

TEST(LevelScenarios, WithoutTheReachLimitTheLevelledClimbIsSlow) {
  const RunResult r = run_with_param_off("slope_level_15_up", "feedback.level_reach_enabled");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "speed"));
}

TEST(LevelScenarios, WithoutTheReachLimitLinkLossLeavesTheBodyPitched) {
  const RunResult r = run_with_param_off("link_loss_slope_10", "feedback.level_reach_enabled");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "level_to_gravity"));
}

}  // namespace
}  // namespace hyperdog::sim
