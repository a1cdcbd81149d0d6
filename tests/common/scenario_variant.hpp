// Feature-off tests: a bundled scenario (scenarios/NAME.yaml) run with settings of its
// `controller:` section changed (which of its expectations failed: `failed()`,
// expectation_lookup.hpp).
#pragma once

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/run/runner.hpp"
#include "tests/common/expectation_lookup.hpp"

namespace hyperdog::test {

/// One controller setting: KEY = VALUE (YAML). KEY is a switch of the section itself
/// (`attitude_feedback`, `body_lean`) or, after `params.`, a controller parameter by its
/// dotted name (`params.faults.enabled`).
using ControllerSetting = std::pair<std::string, std::string>;

/// The classic trot on its linear touchdowns: its default matched touchdowns at short strides
/// off (controller/README.md, "Classic-trot touchdowns"). For the tests of features that act on
/// the linear classic trot (the velocity loop, the yaw hold, the roll placement, ...).
inline const ControllerSetting kLinearClassicTrot{"params.gait.trot_matching", "false"};

/// The short-swing trot on its linear touchdowns: its default matched touchdowns off
/// (controller/README.md, "Short-swing-trot touchdowns"). For the tests of features that act on
/// the linear short-swing trot.
inline const ControllerSetting kLinearShortTrot{"params.gait.short_trot_matching", "false"};

/// The output folder of one variant run: the scenario, the tag and the running test's name, so
/// two tests that run the same scenario under the same tag at once (ctest -j) never share it.
inline std::string variant_folder_name(const std::string& name, const std::string& tag) {
  std::string test = "no_test";
  if (const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info())
    test = std::string(info->test_suite_name()) + "." + info->name();
  std::string folder = "hyperdog_variant_" + name + "_" + tag + "_" + test;
  for (char& c : folder)
    if (c == '/') c = '_';
  return folder;
}

/// The bundled scenario `name` (or `open/NAME`) with `settings` applied, run to the end (outputs
/// in a temporary folder, `variant_folder_name`). A parameter the file already sets (as a dotted
/// key or in its group's map) is replaced in place; one it does not set is added to the group's
/// map when the file has one, else as a dotted key. `seed`, when given, replaces the file's seed.
inline sim::RunResult run_bundled_with(const std::string& name, const std::vector<ControllerSetting>& settings,
                                       const std::string& tag, std::optional<uint64_t> seed = std::nullopt) {
  const std::string path = std::string(HYPERDOG_SCENARIO_DIR) + "/" + name + ".yaml";
  YAML::Node root = YAML::LoadFile(path);
  if (seed) root["seed"] = *seed;
  if (!root["controller"]) root["controller"] = YAML::Node(YAML::NodeType::Map);
  YAML::Node controller = root["controller"];
  for (const auto& [key, value] : settings) {
    const YAML::Node v = YAML::Load(value);
    const std::string prefix = "params.";
    if (key.rfind(prefix, 0) != 0) {
      controller[key] = v;
      continue;
    }
    if (!controller["params"]) controller["params"] = YAML::Node(YAML::NodeType::Map);
    YAML::Node params = controller["params"];
    const std::string param = key.substr(prefix.size());
    const size_t dot = param.find('.');
    const std::string group = param.substr(0, dot), field = dot == std::string::npos ? "" : param.substr(dot + 1);
    if (!params[param] && !field.empty() && params[group] && params[group].IsMap())
      params[group][field] = v;
    else
      params[param] = v;
  }
  YAML::Emitter out;
  out << root;
  const sim::Scenario s = sim::parse_scenario(out.c_str(), path);
  sim::RunOptions o;
  o.out_dir = (std::filesystem::temp_directory_path() / variant_folder_name(name, tag)).string();
  return sim::run_scenario(s, sim::load_model(s.model_path), o);
}

}  // namespace hyperdog::test
