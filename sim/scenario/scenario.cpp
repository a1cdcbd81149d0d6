// Scenario YAML -> Scenario.

#include "sim/scenario/scenario.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <tuple>

#include "sim/scenario/disturbance_yaml.hpp"
#include "sim/scenario/expectation_yaml.hpp"
#include "sim/scenario/randomize_yaml.hpp"
#include "sim/scenario/terrain_yaml.hpp"
#include "sim/yaml/yaml_reader.hpp"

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
    const double given = m.as_number(n, pattern);
    m.check(pattern, given,
            angular ? Range{-kMaxAngle_deg, kMaxAngle_deg, "deg"} : Range{-kMaxJoint_m, kMaxJoint_m, "m"});
    v.value = given * (angular ? kDegToRad : 1.0);
    v.line = n.Mark().line + 1;
    out.push_back(v);
  }
  m.finish();
}

// `feet: [FR_foot, FL_foot, ...]`: link names, at least one, each once. Whether they are links
// with collision geometry is checked against the model when the run is built.
void read_feet(YamlMap& m, std::vector<FootName>& out) {
  const YAML::Node list = m.take("feet");
  if (!list.IsSequence() || list.size() == 0)
    m.fail(list, "feet", "must be a list of one or more link names, e.g. [FR_foot, FL_foot, RR_foot, RL_foot]");
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string key = "feet[" + std::to_string(i) + "]";
    if (!n.IsScalar() || n.Scalar().empty()) m.fail(n, key, "must be a link name");
    const int line = n.Mark().line + 1;
    for (const FootName& f : out)
      if (f.link == n.Scalar())
        m.fail(n, key, "link '" + f.link + "' is named twice (first at line " + std::to_string(f.line) + ")");
    out.push_back({n.Scalar(), line});
  }
}

// A button or axis given by name or raw index.
int input_index(YamlMap& m, const YAML::Node& n, const std::string& key, bool axis) {
  const int count = axis ? kGamepadAxes : kGamepadButtons;
  int index = -1;
  if (n.IsScalar() && YAML::convert<int>::decode(n, index)) {
    if (index < 0 || index >= count)
      m.fail(n, key, (axis ? "axis index must be 0.." : "button index must be 0..") + std::to_string(count - 1));
    return index;
  }
  index = n.IsScalar() ? (axis ? axis_index(n.Scalar()) : button_index(n.Scalar())) : -1;
  if (index < 0)
    m.fail(n, key,
           std::string("unknown ") + (axis ? "axis" : "button") + " '" + (n.IsScalar() ? n.Scalar() : "?") +
               (axis ? "' (left_x, left_y, lt, right_x, right_y, rt, dpad_x, dpad_y or 0..7)"
                     : "' (a, b, x, y, lb, rb, back, start, guide, left_stick, right_stick or 0..10)"));
  return index;
}

// gamepad: { rate_Hz, events: [...], link_loss: [{from_s, to_s}] }
void read_gamepad(YamlMap& top, GamepadTimeline& g, double duration_s) {
  YamlMap gm = top.map("gamepad");
  gm.allow({"rate_Hz", "events", "link_loss"});
  g.rate_Hz = gm.number("rate_Hz", g.rate_Hz);
  if (!(g.rate_Hz > 0.0 && g.rate_Hz <= 1000.0)) gm.fail("rate_Hz", "must be in (0, 1000] Hz");
  if (gm.has("events")) {
    const YAML::Node list = gm.take("events");
    if (!list.IsSequence()) gm.fail(list, "events", "must be a list of events");
    double last_t = 0.0;
    for (size_t i = 0; i < list.size(); ++i) {
      YamlMap e(list[i], gm.file(), gm.full("events[" + std::to_string(i) + "]"));
      e.allow({"t", "tap", "hold", "for", "press", "release", "axis", "value", "ramp_to", "over"});
      GamepadEvent ev;
      ev.line = list[i].Mark().line + 1;
      ev.t_s = e.required_number("t");
      if (ev.t_s < 0.0) e.fail("t", "must be >= 0");
      if (ev.t_s < last_t)
        e.fail("t", "events must be in time order (" + std::to_string(ev.t_s) + " s after " + std::to_string(last_t) +
                        " s)");
      if (ev.t_s > duration_s)
        e.fail("t", "is after the end of the run (duration_s " + std::to_string(duration_s) + ")");
      last_t = ev.t_s;
      int kinds = 0;
      for (const auto& [key, kind] : {std::pair{"tap", GamepadEvent::Kind::kTap},
                                      {"hold", GamepadEvent::Kind::kHold},
                                      {"press", GamepadEvent::Kind::kPress},
                                      {"release", GamepadEvent::Kind::kRelease}}) {
        if (!e.has(key)) continue;
        ++kinds;
        ev.kind = kind;
        ev.index = input_index(e, e.take(key), key, false);
      }
      if (e.has("axis")) {
        ++kinds;
        ev.index = input_index(e, e.take("axis"), "axis", true);
        if (e.has("value") == e.has("ramp_to")) e.fail("axis", "needs exactly one of value or ramp_to");
        const char* vkey = e.has("value") ? "value" : "ramp_to";
        ev.kind = e.has("value") ? GamepadEvent::Kind::kSet : GamepadEvent::Kind::kRamp;
        ev.value = e.required_number(vkey);
        if (ev.value < -1.0 || ev.value > 1.0) e.fail(vkey, "axis values must be in [-1, 1]");
        if (ev.kind == GamepadEvent::Kind::kRamp) {
          ev.duration_s = e.required_number("over");
          if (!(ev.duration_s > 0.0)) e.fail("over", "must be positive");
          e.check("over", ev.duration_s, {0.0, kMaxDuration_s, "s", true});
        }
      }
      if (kinds != 1)
        throw ScenarioError(where(gm.file(), list[i]) + "key '" + gm.full("events[" + std::to_string(i) + "]") +
                            "': an event needs exactly one of tap, hold, press, release, axis");
      if (ev.kind == GamepadEvent::Kind::kHold) {
        ev.duration_s = e.required_number("for");
        if (!(ev.duration_s > 0.0)) e.fail("for", "must be positive");
        e.check("for", ev.duration_s, {0.0, kMaxDuration_s, "s", true});
      }
      e.finish();
      g.events.push_back(ev);
    }
  }
  if (gm.has("link_loss")) {
    const YAML::Node list = gm.take("link_loss");
    if (!list.IsSequence()) gm.fail(list, "link_loss", "must be a list of {from_s, to_s}");
    for (size_t i = 0; i < list.size(); ++i) {
      YamlMap w(list[i], gm.file(), gm.full("link_loss[" + std::to_string(i) + "]"));
      w.allow({"from_s", "to_s"});
      LinkLoss l{w.required_number("from_s"), w.required_number("to_s")};
      if (l.from_s < 0.0 || l.to_s <= l.from_s) w.fail("to_s", "needs 0 <= from_s < to_s");
      w.check("from_s", l.from_s, {0.0, duration_s, "s"});
      w.check("to_s", l.to_s, {0.0, kMaxDuration_s, "s", true});
      w.finish();
      g.link_loss.push_back(l);
    }
  }
  gm.finish();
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

Scenario load_scenario(const std::string& path, const ScenarioOverrides& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot open the scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path, overrides);
}

bool parse_seed(std::string_view text, uint64_t& seed) {
  if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string_view::npos) return false;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), seed);
  return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

const char* to_string(PawContact c) {
  return c == PawContact::kCompliant ? "compliant" : "solver";
}

bool parse_paw_contact(std::string_view text, PawContact& contact) {
  if (text == "solver")
    contact = PawContact::kSolver;
  else if (text == "compliant")
    contact = PawContact::kCompliant;
  else
    return false;
  return true;
}

Scenario parse_scenario(const std::string& yaml, const std::string& path, const ScenarioOverrides& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  if (!root || root.IsNull()) throw ScenarioError(path + ": the scenario file is empty");
  check_unique_keys(root, path);
  Scenario s;
  s.path = path;
  const fs::path dir = fs::path(path).parent_path();
  try {
    YamlMap top(root, path, "");
    top.allow({"name", "description", "seed", "duration_s", "timestep_s", "model", "drive", "contact_model", "initial",
               "hold", "gamepad", "controller", "telemetry", "terrain", "disturbances", "expect", "randomize"});
    s.name = top.string("name", fs::path(path).stem().string());
    s.description = top.string("description");
    s.seed = top.unsigned_integer("seed", 1);
    if (overrides.seed) s.seed = *overrides.seed;  // before the terrain, whose rough pieces default to it
    s.duration_s = top.required_number("duration_s");
    s.duration_line = top.take("duration_s").Mark().line + 1;
    if (!(s.duration_s > 0.0)) top.fail("duration_s", "must be positive");
    if (top.has("timestep_s")) s.timestep_line = top.take("timestep_s").Mark().line + 1;
    s.timestep_s = top.number("timestep_s", s.timestep_s, {kMinTimestep_s, kMaxTimestep_s, "s"});
    if (std::abs(std::round(s.timestep_s * 1e6) - s.timestep_s * 1e6) > 1e-6)
      top.fail("timestep_s", number_text(s.timestep_s) + " s is not a whole number of microseconds");
    // At least one physics step.
    top.check("duration_s", s.duration_s, {s.timestep_s, kMaxDuration_s, "s"});
    // model: a path, or a map with the path and per-run model options.
    std::string model;
    if (top.has("model") && top.take("model").IsMap()) {
      YamlMap mm = top.map("model");
      mm.allow({"file", "fixed_base", "self_collision", "actuator_models", "friction", "ground_friction", "feet"});
      model = mm.string("file");
      s.self_collision = mm.boolean("self_collision", s.self_collision);
      s.actuator_models = mm.boolean("actuator_models", s.actuator_models);
      s.fixed_base = mm.boolean("fixed_base", s.fixed_base);
      s.robot_friction = mm.number("friction", s.robot_friction);
      s.ground_friction = mm.number("ground_friction", s.ground_friction);
      if (s.robot_friction < 0.0) mm.fail("friction", "must be >= 0");
      if (s.ground_friction < 0.0) mm.fail("ground_friction", "must be >= 0");
      mm.check("friction", s.robot_friction, {0.0, kMaxFriction});
      mm.check("ground_friction", s.ground_friction, {0.0, kMaxFriction});
      if (mm.has("feet")) read_feet(mm, s.feet);
      mm.finish();
    } else {
      model = top.string("model");
    }
    if (model.empty()) top.fail("model", "must name the model file (URDF), relative to the scenario");
    s.model_path = (fs::path(model).is_absolute() ? fs::path(model) : dir / model).lexically_normal().string();
    std::error_code ec;  // a file-system error (a name too long) is bad input, like a missing file
    if (!fs::is_regular_file(s.model_path, ec))
      top.fail("model", (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory
                             ? "cannot read the model file (" + ec.message() + "): "
                             : "model file not found: ") +
                            s.model_path);

    // Initial state.
    if (top.has("initial")) {
      YamlMap init = top.map("initial");
      init.allow({"base_position_m", "base_rpy_deg", "joints_deg", "joints_m", "drop_m"});
      if (init.has("base_position_m")) {
        s.base_position_line = init.take("base_position_m").Mark().line + 1;
        const auto p = init.numbers("base_position_m", 3, {-kMaxPosition_m, kMaxPosition_m, "m"});
        s.base_position_m = Eigen::Vector3d(p[0], p[1], p[2]);
        s.base_height_given = true;
      }
      if (init.has("drop_m")) {
        if (s.base_height_given) init.fail("drop_m", "give either base_position_m or drop_m, not both");
        s.drop_m = init.number("drop_m", 0.0);
        if (s.drop_m < 0.0 || s.drop_m > 5.0) init.fail("drop_m", "must be in [0, 5] m");
      }
      if (init.has("base_rpy_deg")) {
        const auto r = init.numbers("base_rpy_deg", 3, {-kMaxAngle_deg, kMaxAngle_deg, "deg"});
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
      for (auto [value, key, max, unit] : {std::tuple{s.hold_kp, "kp", kMaxHoldKp, "N·m/rad"},
                                           {s.hold_kd, "kd", kMaxHoldKd, "N·m·s/rad"},
                                           {s.prismatic_kp, "prismatic_kp", kMaxPrismaticKp, "N/m"},
                                           {s.prismatic_kd, "prismatic_kd", kMaxPrismaticKd, "N·s/m"}}) {
        if (value < 0.0) hold.fail(key, "must be >= 0");
        hold.check(key, value, {0.0, max, unit});
      }
      read_joint_values(hold, "targets_deg", true, s.joint_targets);
      read_joint_values(hold, "targets_m", false, s.joint_targets);
      hold.finish();
    }

    // Scripted gamepad and the controller.
    if (top.has("gamepad")) {
      s.drive = Drive::kController;
      read_gamepad(top, s.gamepad, s.duration_s);
    }
    if (top.has("controller")) {
      YamlMap c = top.map("controller");
      c.allow({"attitude_feedback", "body_lean", "params"});
      s.attitude_feedback = c.boolean("attitude_feedback", s.attitude_feedback);
      s.body_lean = c.boolean("body_lean", s.body_lean);
      if (c.has("params")) {
        const YAML::Node params = c.take("params");
        if (params.IsScalar()) {  // a parameter file, relative to the scenario's folder
          const fs::path file = params.Scalar();
          const std::string resolved = file.is_absolute() ? file.string() : (dir / file).string();
          std::error_code ec;
          if (!fs::is_regular_file(resolved, ec))
            c.fail(params, "params", "cannot open the parameter file '" + resolved + "'");
          s.controller_params = load_params_file(resolved);
        } else {
          s.controller_params = parse_params_map(params, path, "controller.params");
        }
      }
      c.finish();
    }
    if (top.has("drive")) {
      const std::string d = top.string("drive");
      if (d == "hold")
        s.drive = Drive::kHold;
      else if (d == "controller")
        s.drive = Drive::kController;
      else
        top.fail("drive", "must be 'hold' or 'controller', got '" + d + "'");
    }
    if (top.has("contact_model")) {
      const std::string c = top.string("contact_model");
      PawContact contact = PawContact::kSolver;
      if (!parse_paw_contact(c, contact)) top.fail("contact_model", "must be 'solver' or 'compliant', got '" + c + "'");
      s.contact_model = contact;
    }
    if (overrides.contact_model) s.contact_model = overrides.contact_model;

    s.terrain.ground_friction = s.ground_friction;
    read_terrain(top, s);
    read_disturbances(top, s);
    read_expectations(top, s);
    read_randomize(top, s);
    if (overrides.draw_pwm_phase && s.drive == Drive::kController) add_pwm_phase_range(s);

    // Outputs.
    if (top.has("telemetry")) {
      s.telemetry_line = top.take("telemetry").Mark().line + 1;
      YamlMap tel = top.map("telemetry");
      tel.allow({"rate_Hz", "allow_large"});
      s.telemetry_rate_Hz = tel.number("rate_Hz", s.telemetry_rate_Hz);
      if (!(s.telemetry_rate_Hz > 0.0)) tel.fail("rate_Hz", "must be positive");
      // At most one row per physics step (the run checks that it is on whole steps).
      tel.check("rate_Hz", s.telemetry_rate_Hz, {0.0, 1.0 / s.timestep_s, "Hz", true});
      s.telemetry_allow_large = tel.boolean("allow_large", false);
      tel.finish();
    }
    top.finish();
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  // The command line's parameter file wins over the scenario's own parameters.
  if (!overrides.params_file.empty()) s.controller_params.append(load_params_file(overrides.params_file));
  return s;
}

}  // namespace hyperdog::sim
