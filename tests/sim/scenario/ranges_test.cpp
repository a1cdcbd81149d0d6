// Every number of a scenario file has a valid range (scenarios/README.md, "Ranges"): for each
// key the value just inside its range parses and the value just outside is a ScenarioError
// "FILE:LINE: key 'K': V is outside RANGE". A key given twice in any map is an error naming
// both lines.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"
#include "sim/yaml/yaml_reader.hpp"

#ifndef HYPERDOG_MODEL
#error "HYPERDOG_MODEL must name models/hyperdog.urdf"
#endif

namespace hyperdog::sim {
namespace {

constexpr char kPath[] = "/tmp/ranges.yaml";
const std::string kModel = std::string("model: ") + HYPERDOG_MODEL + "\n";

// The message parsing `yaml` throws ("" when it parses).
std::string error_of(const std::string& yaml) {
  try {
    parse_scenario(yaml, kPath);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

struct RangeCase {
  std::string inside;    // a scenario with the value just inside the range
  std::string outside;   // the same with the value just outside
  std::string expected;  // the whole message for `outside`, after "FILE:"
};

void expect_ranges(const std::vector<RangeCase>& cases) {
  for (const RangeCase& c : cases) {
    EXPECT_EQ(error_of(c.inside), "") << c.inside;
    EXPECT_EQ(error_of(c.outside), std::string(kPath) + ":" + c.expected) << c.outside;
  }
}

// Line 1 model, line 2 duration_s, then `rest` from line 3.
std::string top(const std::string& rest, const std::string& duration = "5") {
  return kModel + "duration_s: " + duration + "\n" + rest;
}

TEST(ScenarioRanges, DurationAndTimestep) {
  expect_ranges({
      {top("", "86400"), top("", "86400.5"), "2: key 'duration_s': 86400.5 is outside [0.001, 86400] s"},
      {top("", "0.001"), top("", "0.0009"), "2: key 'duration_s': 0.0009 is outside [0.001, 86400] s"},
      {top("", "1"), top("", "1e18"), "2: key 'duration_s': 1e+18 is outside [0.001, 86400] s"},
      // One step of a shorter timestep.
      {top("timestep_s: 0.0001\n", "0.0001"), top("timestep_s: 0.0001\n", "0.00009"),
       "2: key 'duration_s': 9e-05 is outside [0.0001, 86400] s"},
      {top("timestep_s: 0.01\n"), top("timestep_s: 0.0101\n"),
       "3: key 'timestep_s': 0.0101 is outside [1e-06, 0.01] s"},
      {top("timestep_s: 0.000001\n"), top("timestep_s: 0.0000009\n"),
       "3: key 'timestep_s': 9e-07 is outside [1e-06, 0.01] s"},
      {top("timestep_s: 0.002001\n"), top("timestep_s: 0.0020005\n"),
       "3: key 'timestep_s': 0.0020005 s is not a whole number of microseconds"},
  });
  // The first check stays first: a negative duration is "must be positive".
  EXPECT_EQ(error_of(top("", "-1")), std::string(kPath) + ":2: key 'duration_s': must be positive");
}

TEST(ScenarioRanges, FrictionAndModelOptions) {
  const std::string m = "model:\n  file: " + std::string(HYPERDOG_MODEL) + "\n";  // lines 1-2
  expect_ranges({
      {m + "  friction: 10\nduration_s: 1\n", m + "  friction: 10.5\nduration_s: 1\n",
       "3: key 'model.friction': 10.5 is outside [0, 10]"},
      {m + "  ground_friction: 10\nduration_s: 1\n", m + "  ground_friction: 10.01\nduration_s: 1\n",
       "3: key 'model.ground_friction': 10.01 is outside [0, 10]"},
  });
}

TEST(ScenarioRanges, InitialStateAndHold) {
  expect_ranges({
      {top("initial:\n  base_position_m: [1000, -1000, 0.3]\n"),
       top("initial:\n  base_position_m: [0, -1000.5, 0.3]\n"),
       "4: key 'initial.base_position_m': -1000.5 is outside [-1000, 1000] m"},
      {top("initial:\n  base_rpy_deg: [360, -360, 0]\n"), top("initial:\n  base_rpy_deg: [0, 0, 360.5]\n"),
       "4: key 'initial.base_rpy_deg': 360.5 is outside [-360, 360] deg"},
      {top("initial:\n  joints_deg: {FR_upper_joint: -360}\n"), top("initial:\n  joints_deg: {FR_upper_joint: 500}\n"),
       "4: key 'initial.joints_deg.FR_upper_joint': 500 is outside [-360, 360] deg"},
      {top("initial:\n  joints_m: {FR_paw_joint: 10}\n"), top("initial:\n  joints_m:\n    FR_paw_joint: -10.5\n"),
       "5: key 'initial.joints_m.FR_paw_joint': -10.5 is outside [-10, 10] m"},
      {top("hold:\n  kp: 100000\n"), top("hold:\n  kp: 100001\n"),
       "4: key 'hold.kp': 100001 is outside [0, 100000] N·m/rad"},
      {top("hold:\n  kd: 1000\n"), top("hold:\n  kd: 1000.5\n"),
       "4: key 'hold.kd': 1000.5 is outside [0, 1000] N·m·s/rad"},
      {top("hold:\n  prismatic_kp: 1e7\n"), top("hold:\n  prismatic_kp: 1.1e7\n"),
       "4: key 'hold.prismatic_kp': 11000000 is outside [0, 10000000] N/m"},
      {top("hold:\n  prismatic_kd: 1e5\n"), top("hold:\n  prismatic_kd: 1.5e5\n"),
       "4: key 'hold.prismatic_kd': 150000 is outside [0, 100000] N·s/m"},
  });
}

TEST(ScenarioRanges, GamepadAndTelemetry) {
  const std::string pad = "gamepad:\n  events:\n";  // lines 3-4, events from line 5
  expect_ranges({
      {top(pad + "    - {t: 1, hold: lb, for: 86400}\n"), top(pad + "    - {t: 1, hold: lb, for: 86401}\n"),
       "5: key 'gamepad.events[0].for': 86401 is outside (0, 86400] s"},
      {top(pad + "    - {t: 1, axis: left_x, ramp_to: 1, over: 86400}\n"),
       top(pad + "    - {t: 1, axis: left_x, ramp_to: 1, over: 1e300}\n"),
       "5: key 'gamepad.events[0].over': 1e+300 is outside (0, 86400] s"},
      {top("gamepad:\n  link_loss:\n    - {from_s: 5, to_s: 86400}\n"),
       top("gamepad:\n  link_loss:\n    - {from_s: 5.5, to_s: 6}\n"),
       "5: key 'gamepad.link_loss[0].from_s': 5.5 is outside [0, 5] s"},
      {top("gamepad:\n  link_loss:\n    - {from_s: 5, to_s: 86400}\n"),
       top("gamepad:\n  link_loss:\n    - {from_s: 5, to_s: 86400.5}\n"),
       "5: key 'gamepad.link_loss[0].to_s': 86400.5 is outside (0, 86400] s"},
      {top("telemetry:\n  rate_Hz: 1000\n"), top("telemetry:\n  rate_Hz: 2000\n"),
       "4: key 'telemetry.rate_Hz': 2000 is outside (0, 1000] Hz"},
      {top("telemetry: {allow_large: true}\n"), top("telemetry: {allow_large: yes please}\n"),
       "3: key 'telemetry.allow_large': must be true or false"},
  });
  EXPECT_TRUE(parse_scenario(top("telemetry: {allow_large: true}\n"), kPath).telemetry_allow_large);
  EXPECT_FALSE(parse_scenario(top(""), kPath).telemetry_allow_large);
}

TEST(ScenarioRanges, Disturbances) {
  const std::string d = "disturbances:\n";  // line 3, entries from line 4
  expect_ranges({
      {top(d + "  - push: {t: 1, force_N: [5000, -5000, 0], duration_s: 0.1}\n"),
       top(d + "  - push: {t: 1, force_N: [1e308, 0, 0], duration_s: 0.1}\n"),
       "4: key 'disturbances[0].push.force_N': 1e+308 is outside [-5000, 5000] N"},
      {top(d + "  - push: {t: 1, force_N: [0, 0, -5000], duration_s: 0.1}\n"),
       top(d + "  - push: {t: 1, force_N: [0, 0, -5000.5], duration_s: 0.1}\n"),
       "4: key 'disturbances[0].push.force_N': -5000.5 is outside [-5000, 5000] N"},
      {top(d + "  - push: {t: 1, impulse_Ns: [100, 0, -100]}\n"),
       top(d + "  - push: {t: 1, impulse_Ns: [0, 100.5, 0]}\n"),
       "4: key 'disturbances[0].push.impulse_Ns': 100.5 is outside [-100, 100] N·s"},
      {top(d + "  - push: {t: 1, impulse_Ns: [0, 1, 0], point_m: [1, -1, 0]}\n"),
       top(d + "  - push: {t: 1, impulse_Ns: [0, 1, 0], point_m: [0, 0, 1.01]}\n"),
       "4: key 'disturbances[0].push.point_m': 1.01 is outside [-1, 1] m"},
      {top(d + "  - payload: {mass_kg: 1000}\n"), top(d + "  - payload: {mass_kg: 1000.5}\n"),
       "4: key 'disturbances[0].payload.mass_kg': 1000.5 is outside (0, 1000] kg"},
      {top(d + "  - payload: {mass_kg: 1, offset_m: [0, 0, -1]}\n"),
       top(d + "  - payload: {mass_kg: 1, offset_m: [-1.5, 0, 0]}\n"),
       "4: key 'disturbances[0].payload.offset_m': -1.5 is outside [-1, 1] m"},
      {top(d + "  - friction: {t: 1, value: 10}\n"), top(d + "  - friction: {t: 1, value: 10.1}\n"),
       "4: key 'disturbances[0].friction.value': 10.1 is outside [0, 10]"},
      {top(d + "  - imu_fault: {t: 1, mode: noisy, gyro_noise_dps: 1000}\n"),
       top(d + "  - imu_fault: {t: 1, mode: noisy, gyro_noise_dps: 1001}\n"),
       "4: key 'disturbances[0].imu_fault.gyro_noise_dps': 1001 is outside [0, 1000] deg/s"},
      {top(d + "  - imu_fault: {t: 1, mode: noisy, accel_noise_mps2: 100}\n"),
       top(d + "  - imu_fault: {t: 1, mode: noisy, accel_noise_mps2: 101}\n"),
       "4: key 'disturbances[0].imu_fault.accel_noise_mps2': 101 is outside [0, 100] m/s^2"},
      {top(d + "  - imu_fault: {t: 1, mode: noisy, attitude_noise_deg: 180}\n"),
       top(d + "  - imu_fault: {t: 1, mode: noisy, attitude_noise_deg: 181}\n"),
       "4: key 'disturbances[0].imu_fault.attitude_noise_deg': 181 is outside [0, 180] deg"},
  });
}

TEST(ScenarioRanges, TerrainSizes) {
  const std::string p = "terrain:\n  pieces:\n";  // lines 3-4, pieces from line 5
  expect_ranges({
      {top(p + "    - slope: {angle_deg: 10, length_m: 1000}\n"),
       top(p + "    - slope: {angle_deg: 10, length_m: 1001}\n"),
       "5: key 'terrain.pieces[0].slope.length_m': 1001 is outside (0, 1000] m"},
      {top(p + "    - slope: {angle_deg: 10, length_m: 1, start_x_m: -1000}\n"),
       top(p + "    - slope: {angle_deg: 10, length_m: 1, start_x_m: -1e300}\n"),
       "5: key 'terrain.pieces[0].slope.start_x_m': -1e+300 is outside [-1000, 1000] m"},
      {top(p + "    - slope: {angle_deg: 10, length_m: 1, plateau_m: 1000}\n"),
       top(p + "    - slope: {angle_deg: 10, length_m: 1, plateau_m: 1000.5}\n"),
       "5: key 'terrain.pieces[0].slope.plateau_m': 1000.5 is outside [0, 1000] m"},
      {top(p + "    - steps: {rise_m: 0.04, width_m: 1000}\n"), top(p + "    - steps: {rise_m: 0.04, width_m: 1e9}\n"),
       "5: key 'terrain.pieces[0].steps.width_m': 1000000000 is outside (0, 1000] m"},
      {top(p + "    - box: {size_m: [1000, 1, 1], position_m: [0, 1000, 0]}\n"),
       top(p + "    - box: {size_m: [1, 1, 1001], position_m: [0, 0, 0]}\n"),
       "5: key 'terrain.pieces[0].box.size_m': 1001 is outside (0, 1000] m"},
      {top(p + "    - box: {size_m: [1, 1, 1], position_m: [0, 1000, 0]}\n"),
       top(p + "    - box: {size_m: [1, 1, 1], position_m: [0, 1000.5, 0]}\n"),
       "5: key 'terrain.pieces[0].box.position_m': 1000.5 is outside [-1000, 1000] m"},
      {top(p + "    - box: {size_m: [1, 1, 1], position_m: [0, 0, 0], rpy_deg: [0, 360, 0]}\n"),
       top(p + "    - box: {size_m: [1, 1, 1], position_m: [0, 0, 0], rpy_deg: [0, 361, 0]}\n"),
       "5: key 'terrain.pieces[0].box.rpy_deg': 361 is outside [-360, 360] deg"},
      {top(p + "    - rough: {amplitude_m: 0.01, size_m: [1000, 20], cell_m: 10}\n"),
       top(p + "    - rough: {amplitude_m: 0.01, size_m: [20, 20], cell_m: 10.5}\n"),
       "5: key 'terrain.pieces[0].rough.cell_m': 10.5 is outside (0, 10] m"},
      {top(p + "    - rough: {amplitude_m: 0.01, size_m: [1000, 20], cell_m: 10}\n"),
       top(p + "    - rough: {amplitude_m: 0.01, size_m: [1000.5, 20], cell_m: 10}\n"),
       "5: key 'terrain.pieces[0].rough.size_m': 1000.5 is outside (0, 1000] m"},
      {top(p + "    - rough: {amplitude_m: 0.01, size_m: [2, 2], origin_m: [-1000, 0, 0]}\n"),
       top(p + "    - rough: {amplitude_m: 0.01, size_m: [2, 2], origin_m: [-1001, 0, 0]}\n"),
       "5: key 'terrain.pieces[0].rough.origin_m': -1001 is outside [-1000, 1000] m"},
      {top("terrain:\n  ground: {friction: 10}\n"), top("terrain:\n  ground: {friction: 11}\n"),
       "4: key 'terrain.ground.friction': 11 is outside [0, 10]"},
      {top(p + "    - steps: {rise_m: 0.04, friction: 10}\n"), top(p + "    - steps: {rise_m: 0.04, friction: 10.5}\n"),
       "5: key 'terrain.pieces[0].steps.friction': 10.5 is outside [0, 10]"},
  });
}

TEST(ScenarioDuplicateKeys, AnyMapAtAnyDepthNamesBothLines) {
  const std::string at = std::string(kPath) + ":";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {kModel + "seed: 1\nduration_s: 1\nseed: 2\n", at + "4: key 'seed': given twice (first at line 2)"},
      {top("initial:\n  drop_m: 0.1\n  drop_m: 0.2\n"), at + "5: key 'initial.drop_m': given twice (first at line 4)"},
      {top("initial:\n  joints_deg: {FR_upper_joint: 1, FR_upper_joint: 2}\n"),
       at + "4: key 'initial.joints_deg.FR_upper_joint': given twice (first at line 4)"},
      {top("disturbances:\n  - push: {t: 1, t: 2, impulse_Ns: [0, 1, 0]}\n"),
       at + "4: key 'disturbances[0].push.t': given twice (first at line 4)"},
      {top("gamepad:\n  events:\n    - {t: 1, tap: start}\n    - t: 2\n      tap: a\n      t: 3\n"),
       at + "8: key 'gamepad.events[1].t': given twice (first at line 6)"},
      {top("expect:\n  - max_tilt: {max_deg: 5, max_deg: 50}\n"),
       at + "4: key 'expect[0].max_tilt.max_deg': given twice (first at line 4)"},
      {top("terrain:\n  pieces:\n    - box: {size_m: [1, 1, 1], position_m: [0, 0, 0], name: a, name: b}\n"),
       at + "5: key 'terrain.pieces[0].box.name': given twice (first at line 5)"},
      // Under a key that is never read as a map: the duplicate is still the error.
      {top("description: {a: 1, a: 2}\n"), at + "3: key 'description.a': given twice (first at line 3)"},
  };
  for (const auto& [yaml, expected] : cases) EXPECT_EQ(error_of(yaml), expected) << yaml;
  // The same files without the second key parse.
  EXPECT_EQ(error_of(kModel + "seed: 1\nduration_s: 1\n"), "");
  EXPECT_EQ(error_of(top("initial:\n  joints_deg: {FR_upper_joint: 1, FL_upper_joint: 2}\n")), "");
}

TEST(ScenarioDuplicateKeys, TheMapReaderChecksEveryMapItIsGiven) {
  // Without parse_scenario's walk over the document: YamlMap itself refuses the map.
  const YAML::Node n = YAML::Load("a: 1\nb: {c: 1, c: 2}\n");
  YamlMap m(n, "f.yaml", "");
  try {
    m.map("b");
    FAIL() << "a duplicate key was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "f.yaml:2: key 'b.c': given twice (first at line 2)");
  }
  EXPECT_NO_THROW(YamlMap(YAML::Load("a: 1\nb: 2\n"), "f.yaml", ""));
}

TEST(ScenarioRanges, RangeText) {
  EXPECT_EQ((Range{-5000, 5000, "N"}).text(), "[-5000, 5000] N");
  EXPECT_EQ((Range{0, 0.01, "s", true}).text(), "(0, 0.01] s");
  EXPECT_EQ((Range{0, 10, "", false, true}).text(), "[0, 10)");
  EXPECT_TRUE((Range{0, 1, "", true}).contains(1.0));
  EXPECT_FALSE((Range{0, 1, "", true}).contains(0.0));
  EXPECT_FALSE((Range{0, 1, "", false, true}).contains(1.0));
  EXPECT_EQ(number_text(0.001), "0.001");
  EXPECT_EQ(number_text(1e308), "1e+308");
}

}  // namespace
}  // namespace hyperdog::sim
