// randomize: { KEY: [min, max], payload_offset_m: [[x_min, x_max], [y_min, y_max], [z_min, z_max]] }

#include "sim/scenario/randomize_yaml.hpp"

#include <cmath>

namespace hyperdog::sim {
namespace {

// A key and the values its range may span.
struct RangeKey {
  const char* name;
  Range valid;
};

const RangeKey kScalarKeys[] = {
    {"ground_friction", {0.0, kMaxFriction, ""}},
    {"robot_friction", {0.0, kMaxFriction, ""}},
    {"payload_mass_kg", {0.0, kMaxPayloadMass_kg, "kg", true}},
    {"link_mass_scale", {0.0, kMaxLinkMassScale, "", true}},
    {"servo_torque_scale", {0.0, kMaxServoTorqueScale, "", true}},
    {"servo_deadband_deg", {0.0, kMaxServoDeadband_deg, "deg"}},
    {"sensor_noise_scale", {0.0, kMaxSensorNoiseScale, ""}},
    {"pwm_phase_ms", {0.0, kPwmFrame_ms, "ms", false, true}},
    {"drop_m", {0.0, kMaxDrop_m, "m"}},
    {"yaw_deg", {-kMaxAngle_deg, kMaxAngle_deg, "deg"}},
};

// [min, max] at `n`: two finite numbers, min <= max, both within `valid`.
RandomRange read_range(const YamlMap& m, const YAML::Node& n, const std::string& key, const std::string& name,
                       const Range& valid) {
  if (!n.IsSequence() || n.size() != 2) m.fail(n, key, "must be a range [min, max] of two numbers");
  RandomRange r{name, m.as_number(n[0], key), m.as_number(n[1], key), n.Mark().line + 1};
  if (r.lo > r.hi) m.fail(n, key, "min " + number_text(r.lo) + " is above max " + number_text(r.hi));
  for (const auto& [end, v] : {std::pair{"min ", r.lo}, {"max ", r.hi}})
    if (!valid.contains(v)) m.fail(n, key, end + number_text(v) + " is outside " + valid.text());
  return r;
}

}  // namespace

void read_randomize(YamlMap& top, Scenario& s) {
  if (!top.has("randomize")) return;
  YamlMap m = top.map("randomize");
  m.allow({"ground_friction", "robot_friction", "payload_mass_kg", "payload_offset_m", "link_mass_scale",
           "servo_torque_scale", "servo_deadband_deg", "sensor_noise_scale", "pwm_phase_ms", "drop_m", "yaw_deg"});
  const YAML::Node initial = top.has("initial") ? top.take("initial") : YAML::Node();
  Randomization& r = s.randomize;
  r.given = true;
  // In file order, so the summary lists the draws as the file gives the keys.
  for (const std::string& key : m.keys()) {
    const YAML::Node n = m.take(key);
    if (key == "payload_offset_m") {
      if (!m.has("payload_mass_kg")) m.fail(n, key, "needs payload_mass_kg (the payload it places)");
      if (!n.IsSequence() || n.size() != 3)
        m.fail(n, key, "must be three ranges [[x_min, x_max], [y_min, y_max], [z_min, z_max]] in m");
      const char* axes[] = {"x", "y", "z"};
      for (size_t a = 0; a < 3; ++a)
        r.ranges.push_back(read_range(m, n[a], key, key + "." + axes[a], {-kMaxOffset_m, kMaxOffset_m, "m"}));
      continue;
    }
    for (const RangeKey& k : kScalarKeys)
      if (key == k.name) r.ranges.push_back(read_range(m, n, key, key, k.valid));
    if (key == "drop_m" && s.base_height_given)
      m.fail(n, key, "the start height is given (initial.base_position_m): give either, not both");
    if (key == "drop_m" && initial.IsMap() && initial["drop_m"])
      m.fail(n, key, "initial.drop_m is given too: give either, not both");
    if (key == "pwm_phase_ms") {
      // At least one whole physics step within the range (the phase is a whole step).
      const RandomRange& p = r.ranges.back();
      const double dt_ms = s.timestep_s * 1e3;
      if (std::ceil(p.lo / dt_ms - 1e-9) > std::floor(p.hi / dt_ms + 1e-9))
        m.fail(
            n, key,
            "holds no whole physics step of " + number_text(dt_ms) + " ms below " + number_text(kPwmFrame_ms) + " ms");
    }
  }
  m.finish();
}

void add_pwm_phase_range(Scenario& s) {
  Randomization& r = s.randomize;
  for (const RandomRange& range : r.ranges)
    if (range.name == "pwm_phase_ms") return;
  r.ranges.push_back({"pwm_phase_ms", 0.0, kPwmFrame_ms - s.timestep_s * 1e3, 0});
  r.given = true;
}

}  // namespace hyperdog::sim
