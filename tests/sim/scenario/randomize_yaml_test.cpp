// Tests of sim/scenario/randomize_yaml: the `randomize:` section parsed into its ranges, and
// each kind of bad range an error naming the file, the line and the key.

#include "sim/scenario/randomize_yaml.hpp"

#include <gtest/gtest.h>

#include <string>

#ifndef HYPERDOG_MODEL
#error "HYPERDOG_MODEL must name models/hyperdog.urdf"
#endif

namespace hyperdog::sim {
namespace {

constexpr char kPath[] = "/tmp/randomize_yaml_test.yaml";

// Line 1 model, line 2 duration, line 3 `randomize:`, its keys from line 4; `before` goes
// between the duration and the section (and moves the section down).
std::string scenario(const std::string& keys, const std::string& before = "") {
  return std::string("model: ") + HYPERDOG_MODEL + "\nduration_s: 1\n" + before + "randomize:\n" + keys;
}

// The message parsing `yaml` throws, after "FILE:" ("" when it parses).
std::string error_of(const std::string& yaml) {
  try {
    parse_scenario(yaml, kPath);
  } catch (const ScenarioError& e) {
    const std::string m = e.what();
    return m.rfind(std::string(kPath) + ":", 0) == 0 ? m.substr(sizeof kPath) : "wrong file: " + m;
  }
  return "";
}

TEST(RandomizeYaml, RangesInFileOrderWithTheirLines) {
  const Scenario s = parse_scenario(scenario("  yaw_deg: [-10, 10]\n  ground_friction: [0.6, 1.0]\n"
                                             "  payload_mass_kg: [0.5, 1]\n"
                                             "  payload_offset_m: [[-0.01, 0.01], [0, 0], [0.02, 0.03]]\n"),
                                    kPath);
  ASSERT_TRUE(s.randomize.given);
  ASSERT_EQ(s.randomize.ranges.size(), 6u);
  const char* names[] = {
      "yaw_deg",           "ground_friction", "payload_mass_kg", "payload_offset_m.x", "payload_offset_m.y",
      "payload_offset_m.z"};
  const double lo[] = {-10, 0.6, 0.5, -0.01, 0, 0.02}, hi[] = {10, 1.0, 1, 0.01, 0, 0.03};
  const int lines[] = {4, 5, 6, 7, 7, 7};
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(s.randomize.ranges[i].name, names[i]);
    EXPECT_EQ(s.randomize.ranges[i].lo, lo[i]);
    EXPECT_EQ(s.randomize.ranges[i].hi, hi[i]);
    EXPECT_EQ(s.randomize.ranges[i].line, lines[i]);
  }
  // The parse draws nothing: the file's own values stay until the run resolves the ranges.
  EXPECT_EQ(s.ground_friction, 1.0);
  EXPECT_TRUE(s.disturbances.payloads.empty());
  EXPECT_FALSE(parse_scenario(std::string("model: ") + HYPERDOG_MODEL + "\nduration_s: 1\n", kPath).randomize.given);
  // An empty section is a section with no ranges.
  EXPECT_EQ(error_of(scenario("  {}\n")), "");
}

TEST(RandomizeYaml, EveryKeyParsesAtTheEndsOfItsValidValues) {
  EXPECT_EQ(error_of(scenario("  ground_friction: [0, 10]\n  robot_friction: [0, 10]\n  payload_mass_kg: [1e-6, 1000]\n"
                              "  payload_offset_m: [[-1, 1], [-1, 1], [-1, 1]]\n  link_mass_scale: [1e-6, 10]\n"
                              "  servo_torque_scale: [1e-6, 4]\n  servo_deadband_deg: [0, 10]\n"
                              "  sensor_noise_scale: [0, 100]\n  pwm_phase_ms: [0, 19.999]\n  drop_m: [0, 5]\n"
                              "  yaw_deg: [-360, 360]\n")),
            "");
}

TEST(RandomizeYaml, EachKindOfBadRangeNamesTheFileLineAndKey) {
  const struct {
    std::string yaml;
    std::string expected;
  } cases[] = {
      // Unknown key.
      {scenario("  ground_friction: [0.5, 1]\n  frction: [0.5, 1]\n"), "5: unknown key 'randomize.frction'"},
      // Not a range.
      {scenario("  ground_friction: 0.8\n"),
       "4: key 'randomize.ground_friction': must be a range [min, max] of two numbers"},
      {scenario("  ground_friction: [0.5, 0.7, 0.9]\n"),
       "4: key 'randomize.ground_friction': must be a range [min, max] of two numbers"},
      {scenario("  ground_friction: {min: 0.5, max: 1}\n"),
       "4: key 'randomize.ground_friction': must be a range [min, max] of two numbers"},
      {scenario("  ground_friction: [low, 1]\n"), "4: key 'randomize.ground_friction': must be a number, got 'low'"},
      {scenario("  yaw_deg: [0, .inf]\n"), "4: key 'randomize.yaw_deg': must be finite, got '.inf'"},
      {scenario("  robot_friction: [0.5, 1]\n  robot_friction: [0.5, 1]\n"),
       "5: key 'randomize.robot_friction': given twice (first at line 4)"},
      {std::string("model: ") + HYPERDOG_MODEL + "\nduration_s: 1\nrandomize: [0.5, 1]\n",
       "3: key 'randomize' must be a map"},
      // min > max.
      {scenario("  ground_friction: [1.0, 0.6]\n"), "4: key 'randomize.ground_friction': min 1 is above max 0.6"},
      {scenario("  payload_mass_kg: [1, 2]\n  payload_offset_m: [[0, 0], [0.02, 0.01], [0, 0]]\n"),
       "5: key 'randomize.payload_offset_m': min 0.02 is above max 0.01"},
      // Physically impossible values.
      {scenario("  ground_friction: [-0.1, 1]\n"), "4: key 'randomize.ground_friction': min -0.1 is outside [0, 10]"},
      {scenario("  robot_friction: [0.5, 11]\n"), "4: key 'randomize.robot_friction': max 11 is outside [0, 10]"},
      {scenario("  link_mass_scale: [0, 1]\n"), "4: key 'randomize.link_mass_scale': min 0 is outside (0, 10]"},
      {scenario("  link_mass_scale: [-1, 1]\n"), "4: key 'randomize.link_mass_scale': min -1 is outside (0, 10]"},
      {scenario("  servo_torque_scale: [0, 1]\n"), "4: key 'randomize.servo_torque_scale': min 0 is outside (0, 4]"},
      {scenario("  payload_mass_kg: [0, 1]\n"), "4: key 'randomize.payload_mass_kg': min 0 is outside (0, 1000] kg"},
      {scenario("  servo_deadband_deg: [-0.1, 0.5]\n"),
       "4: key 'randomize.servo_deadband_deg': min -0.1 is outside [0, 10] deg"},
      {scenario("  sensor_noise_scale: [-1, 2]\n"),
       "4: key 'randomize.sensor_noise_scale': min -1 is outside [0, 100]"},
      {scenario("  drop_m: [-0.01, 0.1]\n"), "4: key 'randomize.drop_m': min -0.01 is outside [0, 5] m"},
      {scenario("  yaw_deg: [-361, 0]\n"), "4: key 'randomize.yaw_deg': min -361 is outside [-360, 360] deg"},
      {scenario("  pwm_phase_ms: [0, 20]\n"), "4: key 'randomize.pwm_phase_ms': max 20 is outside [0, 20) ms"},
      {scenario("  payload_mass_kg: [1, 2]\n  payload_offset_m: [[0, 0], [0, 0], [0, 1.5]]\n"),
       "5: key 'randomize.payload_offset_m': max 1.5 is outside [-1, 1] m"},
      // Ranges that cannot apply.
      {scenario("  pwm_phase_ms: [0.2, 0.8]\n"),
       "4: key 'randomize.pwm_phase_ms': holds no whole physics step of 1 ms below 20 ms"},
      {scenario("  payload_offset_m: [[0, 0], [0, 0], [0, 0.1]]\n"),
       "4: key 'randomize.payload_offset_m': needs payload_mass_kg (the payload it places)"},
      {scenario("  payload_mass_kg: [1, 2]\n  payload_offset_m: [[0, 0], [0, 0.1]]\n"),
       "5: key 'randomize.payload_offset_m': must be three ranges [[x_min, x_max], [y_min, y_max], [z_min, z_max]] in "
       "m"},
      {scenario("  drop_m: [0, 0.1]\n", "initial: {base_position_m: [0, 0, 0.4]}\n"),
       "5: key 'randomize.drop_m': the start height is given (initial.base_position_m): give either, not both"},
      {scenario("  drop_m: [0, 0.1]\n", "initial: {drop_m: 0.01}\n"),
       "5: key 'randomize.drop_m': initial.drop_m is given too: give either, not both"},
  };
  for (const auto& c : cases) EXPECT_EQ(error_of(c.yaml), c.expected) << c.yaml;
  // The coarse step of 5 ms: 7 ms holds none, [4, 6] holds 5.
  EXPECT_EQ(error_of(scenario("  pwm_phase_ms: [4, 6]\n", "timestep_s: 0.005\n")), "");
  EXPECT_EQ(error_of(scenario("  pwm_phase_ms: [6, 9]\n", "timestep_s: 0.005\n")),
            "5: key 'randomize.pwm_phase_ms': holds no whole physics step of 5 ms below 20 ms");
}

}  // namespace
}  // namespace hyperdog::sim
