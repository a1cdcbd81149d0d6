// Controller parameter files (sim/scenario/params_yaml.*): the dump reads back as the same
// set with the same hash; every bad input is a ScenarioError naming file, line and key; the
// scenario's `controller: params:` (inline or a file) and the command line's file, in order.

#include "sim/scenario/params_yaml.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/model/loaded_model.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/twin/controller_params.hpp"
#include "tests/common/test_files.hpp"

#ifndef HYPERDOG_MODEL
#error "HYPERDOG_MODEL must name models/hyperdog.urdf"
#endif

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;
using controller::ControllerParams;

ControllerParams model_params() {
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  return controller_params_from(m.spec, *m.twin);
}

bool same(const ControllerParams& a, const ControllerParams& b) {
  for (const controller::ParamDesc& d : controller::kParamTable)
    if (controller::param_value(d, a) != controller::param_value(d, b)) return false;
  return true;
}

// The message parsing `yaml` (as the file /tmp/p.yaml) and applying it throws; "" if none.
std::string error_of(const std::string& yaml) {
  try {
    ControllerParams p = model_params();
    apply_params(parse_params_text(yaml, "/tmp/p.yaml"), p, "/tmp/p.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

fs::path temp_dir(const std::string& name) {
  return hyperdog::test::fresh_temp_dir("hyperdog_params_yaml_test_" + name);
}

TEST(ParamsYaml, DumpReadsBackAsTheSameSetWithTheSameHash) {
  const ControllerParams model = model_params();
  // The model's set, and one with every entry moved to the other end of its range.
  ControllerParams moved = model;
  for (const controller::ParamDesc& d : controller::kParamTable)
    controller::set_param_value(d, moved, controller::param_value(d, model) == d.min ? d.max : d.min);
  for (const ControllerParams& p : {model, moved}) {
    const std::string text = params_yaml(p, {"heading", ""});
    ControllerParams back = model;
    const ParamSettings s = parse_params_text(text, "dump.yaml");
    EXPECT_EQ(s.values.size(), static_cast<size_t>(controller::kNumParams));
    for (const ParamSetting& v : s.values) controller::set_param_value(controller::kParamTable[v.index], back, v.value);
    EXPECT_TRUE(same(back, p));
    EXPECT_EQ(params_sha256(back), params_sha256(p));
    EXPECT_EQ(params_canonical_text(back), params_canonical_text(p));
  }
  EXPECT_NE(params_sha256(model), params_sha256(moved));
  EXPECT_EQ(params_sha256(model).size(), 64u);
  // The dump's shape: nested maps, a comment with range and unit above each key.
  const std::string text = params_yaml(model, {});
  EXPECT_NE(text.find("gait:\n  # trot: cycle time; [100000, 10000000] us\n  trot_cycle_us: 800000\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("servo:\n  FR_hip:\n    # pulse at center_rad; [100, 3000] us\n    center_us: 1500\n"),
            std::string::npos);
  EXPECT_NE(text.find("  attitude_enabled: true\n"), std::string::npos);
}

TEST(ParamsYaml, AnySubsetOverridesTheModelsValues) {
  ControllerParams p = model_params();
  const ParamSettings s = parse_params_text(
      "gait: {trot_cycle_us: 900000}\nfeedback:\n  attitude_enabled: false\nservo.FR_knee.center_us: 1510\n", "f.yaml");
  ASSERT_EQ(s.values.size(), 3u);
  EXPECT_EQ(s.values[1].line, 3);
  apply_params(s, p, "f.yaml");
  EXPECT_EQ(p.gait.trot_cycle_us, 900000u);
  EXPECT_FALSE(p.feedback.attitude_enabled);
  EXPECT_EQ(p.servo[2].center_us, 1510.0f);
  const auto diff = param_differences(model_params(), p);
  ASSERT_EQ(diff.size(), 3u);
  EXPECT_EQ(diff[0], (std::pair<std::string, std::string>{"gait.trot_cycle_us", "900000"}));
  EXPECT_EQ(diff[2], (std::pair<std::string, std::string>{"servo.FR_knee.center_us", "1510"}));
  // An empty file changes nothing.
  EXPECT_TRUE(parse_params_text("", "e.yaml").values.empty());
}

TEST(ParamsYaml, BadInputNamesFileLineAndKey) {
  struct Case {
    const char* yaml;
    const char* message;
  };
  const Case cases[] = {
      {"gait:\n  trot_cycle: 800000\n",
       "/tmp/p.yaml:2: key 'gait.trot_cycle': no such controller parameter (closest: 'gait.trot_cycle_us'; "
       "hyperdog params --dump lists them all)"},
      {"giat: {trot_cycle_us: 1}\n", "/tmp/p.yaml:1: key 'giat': no such controller parameter (closest: 'gait'"},
      {"gait:\n  trot_cycle_us: 0.5\n",
       "/tmp/p.yaml:2: key 'gait.trot_cycle_us': must be a whole number, got '0.5' (in us)"},
      {"feedback: {attitude_enabled: 1}\n",
       "/tmp/p.yaml:1: key 'feedback.attitude_enabled': must be true or false, got '1'"},
      {"planner: {angle_rate_radps: fast}\n",
       "/tmp/p.yaml:1: key 'planner.angle_rate_radps': must be a finite number, got 'fast'"},
      {"planner: {angle_rate_radps: \"2\"}\n",
       "/tmp/p.yaml:1: key 'planner.angle_rate_radps': must be a number, not the quoted text \"2\""},
      {"planner: {angle_rate_radps: [1, 2]}\n",
       "/tmp/p.yaml:1: key 'planner.angle_rate_radps': must be a number, not a list"},
      {"gait: 5\n", "/tmp/p.yaml:1: key 'gait': must be a map of the 'gait.*' parameters"},
      {"gait:\n  trot_cycle_us: 99999\n",
       "/tmp/p.yaml:2: key 'gait.trot_cycle_us': 99999 us is outside [100000, 10000000] us"},
      {"teleop:\n  max_slant_y_m: 0.31\n", "/tmp/p.yaml:2: key 'teleop.max_slant_y_m': 0.31 m is outside [0, 0.3] m"},
      {"failsafe: {link_lost_us: 99999999999999999999999}\n",
       "/tmp/p.yaml:1: key 'failsafe.link_lost_us': 99999999999999999999999 is outside [10000, 60000000] us"},
      {"gait:\n  trot_swing_us: 500000\n",
       "/tmp/p.yaml:2: key 'gait.trot_swing_us': 500000 us must be at most half of gait.trot_cycle_us (800000 us)"},
      {"gait:\n  trot_swing_us: 300000\n  trot_cycle_us: 500000\n",
       "/tmp/p.yaml:3: key 'gait.trot_swing_us': 300000 us must be at most half of gait.trot_cycle_us (500000 us)"},
      {"servo:\n  BR_knee:\n    direction: 0.5\n",
       "/tmp/p.yaml:3: key 'servo.BR_knee.direction': 0.5 must be -1 or +1"},
      {"gait: {trot_cycle_us: 1}\ngait: {trot_cycle_us: 2}\n",
       "/tmp/p.yaml:2: key 'gait': given twice (first at line 1)"},
      {"gait: {trot_cycle_us: 900000}\ngait.trot_cycle_us: 900000\n",
       "/tmp/p.yaml:2: key 'gait.trot_cycle_us': given twice (first at line 1)"},
      {"- a\n- b\n", "/tmp/p.yaml:1: a parameter file is a map"},
      {"gait: {trot_cycle_us: [}\n", "/tmp/p.yaml:1: malformed YAML"},
  };
  for (const Case& c : cases) {
    const std::string e = error_of(c.yaml);
    EXPECT_EQ(e.substr(0, std::strlen(c.message)), c.message) << c.yaml;
  }
  EXPECT_EQ(error_of("gait: {trot_cycle_us: 100000, trot_swing_us: 50000, short_trot_cycle_us: 400000}\n"), "");
  try {
    load_params_file("/nonexistent/p.yaml");
    FAIL() << "a missing file must be an error";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/p.yaml: cannot open the parameter file");
  }
}

TEST(ParamsYaml, ScenarioParamsInlineOrAFileAndTheCommandLinesFileLast) {
  const fs::path d = temp_dir("scenario");
  const std::string head = std::string("model: ") + HYPERDOG_MODEL + "\nduration_s: 1\n";
  fs::create_directories(d / "sub");
  std::ofstream(d / "sub" / "slow.yaml") << "gait: {trot_cycle_us: 1000000, trot_swing_us: 500000}\n";
  std::ofstream(d / "cli.yaml") << "gait: {trot_cycle_us: 1200000}\n";
  std::ofstream(d / "inline.yaml") << head
                                   << "controller:\n  body_lean: false\n  params:\n    gait: {trot_cycle_us: 900000}\n";
  std::ofstream(d / "path.yaml") << head << "controller:\n  params: sub/slow.yaml\n";
  std::ofstream(d / "missing.yaml") << head << "controller:\n  params: sub/none.yaml\n";
  std::ofstream(d / "bad.yaml") << head << "controller:\n  params:\n    gait: {trot_cycle: 900000}\n";

  auto resolved = [](const Scenario& s) {
    ControllerParams p = model_params();
    apply_params(s.controller_params, p, s.path);
    return p;
  };
  const Scenario inl = load_scenario((d / "inline.yaml").string());
  EXPECT_FALSE(inl.body_lean);
  EXPECT_EQ(resolved(inl).gait.trot_cycle_us, 900000u);
  EXPECT_TRUE(inl.controller_params.files.empty());

  const Scenario path = load_scenario((d / "path.yaml").string());  // relative to the scenario's folder
  EXPECT_EQ(resolved(path).gait.trot_cycle_us, 1000000u);
  ASSERT_EQ(path.controller_params.files.size(), 1u);
  EXPECT_EQ(path.controller_params.files[0], (d / "sub" / "slow.yaml").string());

  // The command line's file wins over the scenario's.
  ScenarioOverrides o;
  o.params_file = (d / "cli.yaml").string();
  const Scenario both = load_scenario((d / "path.yaml").string(), o);
  EXPECT_EQ(resolved(both).gait.trot_cycle_us, 1200000u);
  EXPECT_EQ(resolved(both).gait.trot_swing_us, 500000u);
  EXPECT_EQ(both.controller_params.files.size(), 2u);

  for (const auto& [file, message] :
       {std::pair{"missing.yaml", ":4: key 'controller.params': cannot open the parameter file '"},
        std::pair{"bad.yaml",
                  ":5: key 'controller.params.gait.trot_cycle': no such controller parameter (closest: "
                  "'gait.trot_cycle_us'"}}) {
    try {
      load_scenario((d / file).string());
      ADD_FAILURE() << file << " must be an error";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(std::string(e.what()).rfind((d / file).string() + message, 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace hyperdog::sim
