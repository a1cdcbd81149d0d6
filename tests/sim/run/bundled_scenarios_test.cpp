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

// The scenario with controller parameters appended (`controller: params:`), run to the end.
RunResult run_with_params(const std::string& name, const std::string& tag, const std::string& params) {
  const std::string path = std::string(HYPERDOG_SCENARIO_DIR) + "/" + name + ".yaml";
  std::string text = text_of(path);
  EXPECT_EQ(text.find("\ncontroller:"), std::string::npos) << name << " already has a controller section";
  text += "\ncontroller:\n  params: " + params + "\n";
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
  // Without levelling the body pitches with the ramp (24 deg); with the linear swings of
  // gait.touchdown_matching: false it also pitches over.
  EXPECT_TRUE(failed(down, "body_kept_level"));
}

TEST(BundledScenarios, WithoutTheBodyLeanTheWalkFails) {
  const RunResult r = run_without("walk_forward", "body_lean");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "max_tilt"));
  EXPECT_TRUE(failed(r, "max_stance_slip"));
}

// Touchdown matching: the slip scenarios pass with it and their slip bounds fail without it
// (linear swings that land moving forward, stances not tied to the body command).
TEST(BundledScenarios, WithoutTouchdownMatchingThePawsSlip) {
  for (const char* name : {"slip_short_trot_forward", "slip_trot_backward", "slip_walk_forward"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_with_params(name, "no_matching", "{gait: {touchdown_matching: false}}");
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(failed(r, "mean_stance_slip"));
  }
}

}  // namespace
}  // namespace hyperdog::sim
