// Scenario YAML -> Scenario.

#include "sim/scenario/scenario.hpp"

#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "sim/scenario/yaml_reader.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;
constexpr double kDegToRad = std::numbers::pi / 180.0;

// A map of joint-name patterns to values: `{ "*_upper_joint": -45 }`.
void read_joint_values(YamlMap& parent, const std::string& key, bool angular, std::vector<JointValue>& out) {
  if (!parent.has(key)) return;
  YamlMap m = parent.map(key);
  for (const std::string& pattern : m.keys()) {
    const YAML::Node n = m.take(pattern);
    JointValue v;
    v.pattern = pattern;
    v.angular = angular;
    v.value = m.as_number(n, pattern) * (angular ? kDegToRad : 1.0);
    v.line = n.Mark().line + 1;
    out.push_back(v);
  }
  m.finish();
}

}  // namespace

bool matches(const std::string& pattern, const std::string& name) {
  // Iterative glob with '*' only.
  size_t p = 0, n = 0, star = std::string::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && pattern[p] == name[n]) {
      ++p;
      ++n;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = n;
    } else if (star != std::string::npos) {
      p = star + 1;
      n = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

Scenario load_scenario(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot open the scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path);
}

Scenario parse_scenario(const std::string& yaml, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  if (!root || root.IsNull()) throw ScenarioError(path + ": the scenario file is empty");
  Scenario s;
  s.path = path;
  const fs::path dir = fs::path(path).parent_path();
  try {
    YamlMap top(root, path, "");
    top.allow({"name", "description", "seed", "duration_s", "timestep_s", "model", "initial", "hold", "telemetry"});
    s.name = top.string("name", fs::path(path).stem().string());
    s.description = top.string("description");
    s.seed = top.unsigned_integer("seed", 1);
    s.duration_s = top.required_number("duration_s");
    if (!(s.duration_s > 0.0)) top.fail("duration_s", "must be positive");
    s.timestep_s = top.number("timestep_s", s.timestep_s);
    if (!(s.timestep_s > 0.0 && s.timestep_s <= 0.01)) top.fail("timestep_s", "must be in (0, 0.01] s");
    // model: a path, or a map with the path and per-run model options.
    std::string model;
    if (top.has("model") && top.take("model").IsMap()) {
      YamlMap mm = top.map("model");
      mm.allow({"file", "self_collision", "friction", "ground_friction"});
      model = mm.string("file");
      if (mm.has("self_collision")) {
        const YAML::Node n = mm.take("self_collision");
        if (!n.IsScalar() || !YAML::convert<bool>::decode(n, s.self_collision)) mm.fail(n, "self_collision", "must be true or false");
      }
      s.robot_friction = mm.number("friction", s.robot_friction);
      s.ground_friction = mm.number("ground_friction", s.ground_friction);
      if (s.robot_friction < 0.0) mm.fail("friction", "must be >= 0");
      if (s.ground_friction < 0.0) mm.fail("ground_friction", "must be >= 0");
      mm.finish();
    } else {
      model = top.string("model");
    }
    if (model.empty()) top.fail("model", "must name the model file (URDF), relative to the scenario");
    s.model_path = (fs::path(model).is_absolute() ? fs::path(model) : dir / model).lexically_normal().string();
    if (!fs::is_regular_file(s.model_path)) top.fail("model", "model file not found: " + s.model_path);

    // Initial state.
    if (top.has("initial")) {
      YamlMap init = top.map("initial");
      init.allow({"base_position_m", "base_rpy_deg", "joints_deg", "joints_m"});
      if (init.has("base_position_m")) {
        const auto p = init.numbers("base_position_m", 3);
        s.base_position_m = Eigen::Vector3d(p[0], p[1], p[2]);
      }
      if (init.has("base_rpy_deg")) {
        const auto r = init.numbers("base_rpy_deg", 3);
        s.base_rpy_rad = Eigen::Vector3d(r[0], r[1], r[2]) * kDegToRad;
      }
      read_joint_values(init, "joints_deg", true, s.initial_joints);
      read_joint_values(init, "joints_m", false, s.initial_joints);
      init.finish();
    }

    // Joint-space hold.
    if (top.has("hold")) {
      YamlMap hold = top.map("hold");
      hold.allow({"kp", "kd", "prismatic_kp", "prismatic_kd", "targets_deg", "targets_m"});
      s.hold_kp = hold.number("kp", s.hold_kp);
      s.hold_kd = hold.number("kd", s.hold_kd);
      s.prismatic_kp = hold.number("prismatic_kp", s.prismatic_kp);
      s.prismatic_kd = hold.number("prismatic_kd", s.prismatic_kd);
      for (auto [value, key] : {std::pair{s.hold_kp, "kp"}, {s.hold_kd, "kd"}, {s.prismatic_kp, "prismatic_kp"},
                                {s.prismatic_kd, "prismatic_kd"}})
        if (value < 0.0) hold.fail(key, "must be >= 0");
      read_joint_values(hold, "targets_deg", true, s.joint_targets);
      read_joint_values(hold, "targets_m", false, s.joint_targets);
      hold.finish();
    }

    // Outputs.
    if (top.has("telemetry")) {
      YamlMap tel = top.map("telemetry");
      tel.allow({"rate_Hz"});
      s.telemetry_rate_Hz = tel.number("rate_Hz", s.telemetry_rate_Hz);
      if (!(s.telemetry_rate_Hz > 0.0)) tel.fail("rate_Hz", "must be positive");
      tel.finish();
    }
    top.finish();
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return s;
}

}  // namespace hyperdog::sim
