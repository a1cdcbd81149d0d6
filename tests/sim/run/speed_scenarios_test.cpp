// The bundled speed scenarios: on friction 0.5 (scenarios/speed_trot_*_mu05.yaml) the
// velocity loop switched off (`velocity.enabled: false`) does not hold the speed, and on
// friction 1.0 the heading loop's gains at zero do not hold the heading.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/run/runner.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

// The bundled scenario `name` with its `controller: params:` map `{velocity.enabled: true}`
// replaced by `{<params>}`, run to the end.
RunResult run_with_params(const std::string& name, const std::string& params, const std::string& tag) {
  const std::string path = std::string(HYPERDOG_SCENARIO_DIR) + "/" + name + ".yaml";
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string on = "params: {velocity.enabled: true}";
  const size_t at = text.find(on);
  EXPECT_NE(at, std::string::npos) << name << " does not switch the velocity loop on";
  if (at != std::string::npos) text.replace(at, on.size(), "params: {" + params + "}");
  const Scenario s = parse_scenario(text, path);
  RunOptions o;
  o.out_dir = (fs::temp_directory_path() / ("hyperdog_speed_" + name + "_" + tag)).string();
  return run_scenario(s, load_model(s.model_path), o);
}

const ExpectationResult* find(const RunResult& r, const std::string& name) {
  for (const ExpectationResult& e : r.expectations)
    if (e.name == name) return &e;
  ADD_FAILURE() << "no expectation " << name << " in " << r.scenario;
  return nullptr;
}

TEST(SpeedScenarios, WithTheLoopOnTheyPass) {
  for (const char* name : {"speed_trot_backward_mu05", "speed_trot_classic_mu05"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_with_params(name, "velocity.enabled: true", "on");
    EXPECT_TRUE(r.passed);
  }
}

TEST(SpeedScenarios, WithoutTheVelocityLoopTheSpeedIsLost) {
  for (const char* name : {"speed_trot_backward_mu05", "speed_trot_classic_mu05"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_with_params(name, "velocity.enabled: false", "off");
    EXPECT_FALSE(r.passed);
    const ExpectationResult* e = find(r, "speed_ratio");
    if (e) {
      EXPECT_FALSE(e->passed) << e->reason;
    }
  }
}

// On friction 1.0 the diagonal pairs yaw the body: with the heading gains at 0 the classic,
// the backward and the sideways trot lose their heading (31, 29 and 64 deg at their seeds).
TEST(SpeedScenarios, WithoutTheHeadingGainsTheTrotsYawAway) {
  for (const char* name : {"speed_trot_classic", "speed_trot_backward", "speed_trot_sideways"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_with_params(
        name, "velocity.enabled: true, velocity.heading_kp_per_stride: 0, velocity.heading_ki_per_stride2: 0",
        "no_heading");
    EXPECT_FALSE(r.passed);
    const ExpectationResult* e = find(r, "heading_drift");
    if (e) {
      EXPECT_FALSE(e->passed) << e->reason;
    }
  }
}

}  // namespace
}  // namespace hyperdog::sim
