// Tests of sim/scenario/disturbance_yaml: the `disturbances` list read into Disturbances, and
// every bad input a ScenarioError naming the file, the line and the key.

#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "sim/scenario/scenario.hpp"

#ifndef HYPERDOG_MODEL
#error "HYPERDOG_MODEL must name models/hyperdog.urdf"
#endif

namespace hyperdog::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr char kPath[] = "/tmp/faults.yaml";

// A 6 s scenario whose `disturbances` list starts on line 4.
std::string with_disturbances(const std::string& list) {
  return std::string("duration_s: 6.0\nmodel: ") + HYPERDOG_MODEL + "\ndisturbances:\n" + list;
}

// The message of the ScenarioError parsing `list` throws ("" if none).
std::string error_of(const std::string& list) {
  try {
    parse_scenario(with_disturbances(list), kPath);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// Expects a ScenarioError starting with "FILE:LINE: " + `where` and containing `what`.
void expect_error(const std::string& list, int line, const std::string& where, const std::string& what) {
  const std::string msg = error_of(list);
  const std::string head = std::string(kPath) + ":" + std::to_string(line) + ": " + where;
  EXPECT_EQ(msg.rfind(head, 0), 0u) << "expected '" << head << "...', got '" << msg << "'";
  EXPECT_NE(msg.find(what), std::string::npos) << "expected '" << what << "' in '" << msg << "'";
}

TEST(DisturbanceYaml, ReadsEveryKind) {
  const Scenario s = parse_scenario(with_disturbances(R"(
  - push: {t: 3.0, force_N: [0, 20, 0], duration_s: 0.2, point_m: [0.1, 0, 0.05]}
  - push: {t: 5.0, impulse_Ns: [0, 3, 0]}
  - payload: {mass_kg: 2.0, offset_m: [0.0, 0.01, 0.05]}
  - friction: {t: 4.0, surface: "*", value: 0.3}
  - friction: {t: 4.5, surface: ground, value: 0}
  - servo_fault: {t: 2.0, servo: FR_lower_joint, mode: weak, torque_scale: 0.4}
  - servo_fault: {t: 2.5, servo: 7, mode: stuck}
  - servo_fault:
      t: 6.0
      servo: 11
      mode: dead
  - imu_fault: {t: 2.0, mode: noisy, gyro_noise_dps: 5, accel_noise_mps2: 1, attitude_noise_deg: 3}
  - imu_fault: {t: 0, mode: stuck}
)"),
                                    kPath);
  const Disturbances& d = s.disturbances;
  ASSERT_EQ(d.pushes.size(), 2u);
  EXPECT_EQ(d.pushes[0].t_s, 3.0);
  EXPECT_EQ(d.pushes[0].duration_s, 0.2);
  EXPECT_EQ(d.pushes[0].force_N, Eigen::Vector3d(0, 20, 0));
  EXPECT_EQ(d.pushes[0].point_m, Eigen::Vector3d(0.1, 0, 0.05));
  EXPECT_EQ(d.pushes[0].source.key, "disturbances[0].push");
  EXPECT_EQ(d.pushes[0].source.line, 5);
  EXPECT_EQ(d.pushes[1].duration_s, 0.0);
  EXPECT_EQ(d.pushes[1].impulse_Ns, Eigen::Vector3d(0, 3, 0));
  EXPECT_EQ(d.pushes[1].force_N, Eigen::Vector3d::Zero());
  ASSERT_EQ(d.payloads.size(), 1u);
  EXPECT_EQ(d.payloads[0].mass_kg, 2.0);
  EXPECT_EQ(d.payloads[0].offset_m, Eigen::Vector3d(0, 0.01, 0.05));
  ASSERT_EQ(d.friction_changes.size(), 2u);
  EXPECT_EQ(d.friction_changes[0].surface, "*");
  EXPECT_EQ(d.friction_changes[0].friction, 0.3);
  EXPECT_EQ(d.friction_changes[1].surface, "ground");
  EXPECT_EQ(d.friction_changes[1].friction, 0.0);
  ASSERT_EQ(d.servo_faults.size(), 3u);
  EXPECT_EQ(d.servo_faults[0].joint, "FR_lower_joint");
  EXPECT_EQ(d.servo_faults[0].channel, -1);  // resolved against the model by the player
  EXPECT_EQ(d.servo_faults[0].kind, ServoFault::Kind::kWeak);
  EXPECT_EQ(d.servo_faults[0].torque_scale, 0.4);
  EXPECT_EQ(d.servo_faults[1].channel, 7);
  EXPECT_EQ(d.servo_faults[1].kind, ServoFault::Kind::kStuck);
  EXPECT_EQ(d.servo_faults[2].channel, 11);
  EXPECT_EQ(d.servo_faults[2].kind, ServoFault::Kind::kDead);
  EXPECT_EQ(d.servo_faults[2].t_s, 6.0);  // t == duration_s is inside the run
  EXPECT_EQ(d.servo_faults[2].source.line, 12);
  ASSERT_EQ(d.imu_faults.size(), 2u);
  EXPECT_EQ(d.imu_faults[0].kind, ImuFault::Kind::kNoisy);
  EXPECT_NEAR(d.imu_faults[0].gyro_noise_radps, 5 * kDeg, 1e-15);
  EXPECT_EQ(d.imu_faults[0].accel_noise_mps2, 1.0);
  EXPECT_NEAR(d.imu_faults[0].attitude_noise_rad, 3 * kDeg, 1e-15);
  EXPECT_EQ(d.imu_faults[1].kind, ImuFault::Kind::kStuck);
  EXPECT_FALSE(d.empty());
}

TEST(DisturbanceYaml, AbsentOrEmptyListIsNoDisturbances) {
  EXPECT_TRUE(
      parse_scenario(std::string("duration_s: 1\nmodel: ") + HYPERDOG_MODEL + "\n", kPath).disturbances.empty());
  EXPECT_TRUE(parse_scenario(with_disturbances("  []\n"), kPath).disturbances.empty());
}

TEST(DisturbanceYaml, UnknownKeysAndKindsNameTheirLine) {
  expect_error("  - push: {t: 1, impulse_Ns: [0, 1, 0]}\n  - push: {t: 1, impulse_Ns: [0, 1, 0], colour: red}\n", 5,
               "unknown key 'disturbances[1].push.colour'", "");
  expect_error("  - shove: {t: 1}\n", 4, "unknown key 'disturbances[0].shove'", "");
  expect_error("  - push: {t: 1, impulse_Ns: [0, 1, 0]}\n    payload: {mass_kg: 1}\n", 4, "key 'disturbances[0]'",
               "exactly one of push, payload");
  expect_error("  push: {t: 1}\n", 4, "key 'disturbances'", "must be a list");
  expect_error("  - payload: {mass_kg: 1, t: 2}\n", 4, "unknown key 'disturbances[0].payload.t'", "");
}

TEST(DisturbanceYaml, TimesMustLieInTheRun) {
  expect_error("  - push:\n      t: -0.5\n      impulse_Ns: [0, 1, 0]\n", 5, "key 'disturbances[0].push.t'",
               "must be >= 0");
  expect_error("  - friction: {t: 6.5, value: 0.2}\n", 4, "key 'disturbances[0].friction.t'",
               "after the end of the run");
  expect_error("  - imu_fault: {t: .nan, mode: stuck}\n", 4, "key 'disturbances[0].imu_fault.t'", "must be finite");
  expect_error("  - servo_fault: {servo: 0, mode: dead}\n", 4, "missing key 'disturbances[0].servo_fault.t'", "");
  expect_error("  - push: {t: 5.9, force_N: [1, 0, 0], duration_s: 0.2}\n", 4, "key 'disturbances[0].push.duration_s'",
               "ends after the end of the run");
}

TEST(DisturbanceYaml, ServoFaultValuesAreChecked) {
  expect_error("  - servo_fault: {t: 1, servo: 12, mode: dead}\n", 4, "key 'disturbances[0].servo_fault.servo'",
               "channel must be 0..11");
  expect_error("  - servo_fault: {t: 1, servo: -1, mode: dead}\n", 4, "key 'disturbances[0].servo_fault.servo'",
               "channel must be 0..11");
  expect_error("  - servo_fault: {t: 1, servo: 1.5, mode: dead}\n", 4, "key 'disturbances[0].servo_fault.servo'",
               "a channel 0..11 or a joint name");
  expect_error("  - servo_fault: {t: 1, servo: [1], mode: dead}\n", 4, "key 'disturbances[0].servo_fault.servo'", "");
  expect_error("  - servo_fault: {t: 1, servo: 3, mode: weak, torque_scale: 1.5}\n", 4,
               "key 'disturbances[0].servo_fault.torque_scale'", "must be in (0, 1)");
  expect_error("  - servo_fault: {t: 1, servo: 3, mode: weak, torque_scale: 0}\n", 4,
               "key 'disturbances[0].servo_fault.torque_scale'", "must be in (0, 1)");
  expect_error("  - servo_fault: {t: 1, servo: 3, mode: weak}\n", 4, "key 'disturbances[0].servo_fault.torque_scale'",
               "needs torque_scale");
  expect_error("  - servo_fault: {t: 1, servo: 3, mode: dead, torque_scale: 0.5}\n", 4,
               "key 'disturbances[0].servo_fault.torque_scale'", "only with mode weak");
  expect_error("  - servo_fault: {t: 1, servo: 3, mode: broken}\n", 4, "key 'disturbances[0].servo_fault.mode'",
               "dead, stuck or weak");
}

TEST(DisturbanceYaml, PushPayloadFrictionImuValuesAreChecked) {
  expect_error("  - push: {t: 1, force_N: 5, duration_s: 1}\n", 4, "key 'disturbances[0].push.force_N'",
               "list of 3 numbers");
  expect_error("  - push: {t: 1, force_N: [1, x, 0], duration_s: 1}\n", 4, "key 'disturbances[0].push.force_N'",
               "must be a number");
  expect_error("  - push: {t: 1, force_N: [1, 0, 0]}\n", 4, "key 'disturbances[0].push.duration_s'",
               "needs duration_s");
  expect_error("  - push: {t: 1, force_N: [1, 0, 0], duration_s: 0}\n", 4, "key 'disturbances[0].push.duration_s'",
               "must be positive");
  expect_error("  - push: {t: 1, impulse_Ns: [1, 0, 0], duration_s: 0.1}\n", 4, "key 'disturbances[0].push.duration_s'",
               "one physics step");
  expect_error("  - push: {t: 1}\n", 4, "key 'disturbances[0].push.force_N'", "exactly one of force_N or impulse_Ns");
  expect_error("  - push: {t: \"soon\", impulse_Ns: [1, 0, 0]}\n", 4, "key 'disturbances[0].push.t'",
               "must be a number");
  expect_error("  - payload: {mass_kg: 0}\n", 4, "key 'disturbances[0].payload.mass_kg'", "must be positive");
  expect_error("  - payload: {mass_kg: 1, offset_m: [0, .inf, 0]}\n", 4, "key 'disturbances[0].payload.offset_m'",
               "must be finite");
  expect_error("  - payload: 2.0\n", 4, "key 'disturbances[0].payload'", "must be a map");
  expect_error("  - friction: {t: 1, value: -0.1}\n", 4, "key 'disturbances[0].friction.value'", "must be >= 0");
  expect_error("  - friction: {t: 1, surface: [a], value: 0.1}\n", 4, "key 'disturbances[0].friction.surface'",
               "must be a string");
  expect_error("  - imu_fault: {t: 1, mode: noisy}\n", 4, "key 'disturbances[0].imu_fault.mode'", "needs one of");
  expect_error("  - imu_fault: {t: 1, mode: noisy, gyro_noise_dps: -1}\n", 4,
               "key 'disturbances[0].imu_fault.gyro_noise_dps'", "must be >= 0");
  expect_error("  - imu_fault: {t: 1, mode: stuck, accel_noise_mps2: 1}\n", 4,
               "key 'disturbances[0].imu_fault.accel_noise_mps2'", "only with mode noisy");
  expect_error("  - imu_fault: {t: 1, mode: frozen}\n", 4, "key 'disturbances[0].imu_fault.mode'",
               "stuck, noisy, saturated or drift");
  expect_error("  - imu_fault: {t: 1, mode: drift}\n", 4, "key 'disturbances[0].imu_fault.mode'",
               "needs roll_rate_dps or pitch_rate_dps");
  expect_error("  - imu_fault: {t: 1, mode: drift, pitch_rate_dps: 400}\n", 4,
               "key 'disturbances[0].imu_fault.pitch_rate_dps'", "outside");
  expect_error("  - imu_fault: {t: 1, mode: stuck, roll_rate_dps: 1}\n", 4,
               "key 'disturbances[0].imu_fault.roll_rate_dps'", "only with mode drift");
  expect_error("  - imu_fault: {t: 1, mode: noisy, gyro_noise_dps: 1, gyro_full_scale_dps: 500}\n", 4,
               "key 'disturbances[0].imu_fault.gyro_full_scale_dps'", "only with mode saturated");
  expect_error("  - imu_fault: {t: 1, mode: saturated, accel_full_scale_g: 100}\n", 4,
               "key 'disturbances[0].imu_fault.accel_full_scale_g'", "outside");
}

TEST(DisturbanceYaml, SaturatedAndDriftImuFaults) {
  const std::string list =
      "  - imu_fault: {t: 1, mode: saturated}\n"
      "  - imu_fault: {t: 2, mode: saturated, gyro_full_scale_dps: 500, accel_full_scale_g: 4}\n"
      "  - imu_fault: {t: 3, mode: drift, roll_rate_dps: -2, pitch_rate_dps: 1.5}\n";
  const Disturbances d = parse_scenario(with_disturbances(list), kPath).disturbances;
  ASSERT_EQ(d.imu_faults.size(), 3u);
  EXPECT_EQ(d.imu_faults[0].kind, ImuFault::Kind::kSaturated);
  EXPECT_NEAR(d.imu_faults[0].gyro_full_scale_radps, 1000 * kDeg, 1e-12);  // the firmware's range
  EXPECT_NEAR(d.imu_faults[0].accel_full_scale_mps2, 8 * 9.80665, 1e-12);
  EXPECT_NEAR(d.imu_faults[1].gyro_full_scale_radps, 500 * kDeg, 1e-12);
  EXPECT_NEAR(d.imu_faults[1].accel_full_scale_mps2, 4 * 9.80665, 1e-12);
  EXPECT_EQ(d.imu_faults[2].kind, ImuFault::Kind::kDrift);
  EXPECT_NEAR(d.imu_faults[2].roll_drift_radps, -2 * kDeg, 1e-12);
  EXPECT_NEAR(d.imu_faults[2].pitch_drift_radps, 1.5 * kDeg, 1e-12);
}

}  // namespace
}  // namespace hyperdog::sim
