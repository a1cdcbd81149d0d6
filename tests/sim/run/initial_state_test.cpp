// The checks ScenarioSim's build makes against the model and the terrain (scenarios/README.md,
// "Ranges"): payload mass against the model's, the start pose above the terrain, initial joints
// within their limits, the timestep against the controller, the PWM frame and the paw springs,
// and the telemetry's size. Each shows the value just inside passing and just outside failing
// with the scenario's file, line and key.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/actuators/paw_spring.hpp"
#include "sim/model/twin_spec.hpp"
#include "sim/run/scenario_sim.hpp"
#include "sim/run/telemetry.hpp"

#ifndef HYPERDOG_MODEL
#error "HYPERDOG_MODEL must name models/hyperdog.urdf"
#endif

namespace hyperdog::sim {
namespace {

constexpr char kPath[] = "/tmp/initial_state.yaml";
const std::string kHead = std::string("model: ") + HYPERDOG_MODEL + "\nduration_s: 1\n";  // lines 1-2

const LoadedModel& hyperdog() {
  static const LoadedModel m = load_model(HYPERDOG_MODEL);
  return m;
}

// The message building `rest` (from line 3) throws, "" when it builds.
std::string build_error(const std::string& rest) {
  try {
    const Scenario s = parse_scenario(kHead + rest, kPath);
    ScenarioSim sim(s, hyperdog());
  } catch (const ScenarioError& e) {
    return e.what();
  } catch (const ModelError& e) {
    return std::string("ModelError: ") + e.what();
  }
  return "";
}

std::string at(int line) {
  return std::string(kPath) + ":" + std::to_string(line) + ": ";
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

TEST(InitialState, PayloadsWeighAtMostThreeTimesTheModel) {
  const double robot = hyperdog().spec.total_mass_kg();
  ASSERT_NEAR(robot, 5.0, 1e-9);
  EXPECT_EQ(build_error("disturbances:\n  - payload: {mass_kg: 15}\n"), "");
  EXPECT_EQ(
      build_error("disturbances:\n  - payload: {mass_kg: 15.01}\n"),
      at(4) + "key 'disturbances[0].payload.mass_kg': 15.01 is outside (0, 15] kg: at most 3 times the model's 5 kg");
  // All payloads together.
  EXPECT_EQ(build_error("disturbances:\n  - payload: {mass_kg: 10}\n  - payload: {mass_kg: 5}\n"), "");
  EXPECT_EQ(build_error("disturbances:\n  - payload: {mass_kg: 10}\n  - payload: {mass_kg: 5.5}\n"),
            at(5) +
                "key 'disturbances[1].payload.mass_kg': 5.5 (payloads in all 15.5) is outside (0, 15] kg: at most 3 "
                "times the model's 5 kg");
  // The brief's 1000 kg: refused by the parser already.
  EXPECT_NE(build_error("disturbances:\n  - payload: {mass_kg: 1000}\n").find("is outside (0, 15] kg"),
            std::string::npos);
}

TEST(InitialState, InitialJointsLieWithinTheirLimitsNamedByJoint) {
  // FR_upper_joint: [-70, 170] deg; FR_lower_joint: [30, 130] deg; the paw [0, 0.01] m.
  EXPECT_EQ(build_error("initial:\n  joints_deg: {FR_upper_joint: 170}\n"), "");
  EXPECT_EQ(build_error("initial:\n  joints_deg: {FR_upper_joint: 170.1}\n"),
            at(4) +
                "key 'initial.joints_deg.FR_upper_joint': 170.1 is outside joint 'FR_upper_joint''s limits "
                "[-70, 170] deg");
  EXPECT_EQ(build_error("initial:\n  joints_deg: {\"*_lower_joint\": 30}\n"), "");
  EXPECT_EQ(build_error("initial:\n  joints_deg:\n    \"*_upper_joint\": -45\n    \"*_lower_joint\": 29.9\n"),
            at(6) +
                "key 'initial.joints_deg.*_lower_joint': 29.9 is outside joint 'FR_lower_joint''s limits "
                "[30, 130] deg");
  EXPECT_EQ(build_error("initial:\n  joints_m: {FR_paw_joint: 0.01}\n"), "");
  EXPECT_EQ(build_error("initial:\n  joints_m: {FR_paw_joint: 0.0101}\n"),
            at(4) + "key 'initial.joints_m.FR_paw_joint': 0.0101 is outside joint 'FR_paw_joint''s limits [0, 0.01] m");
}

TEST(InitialState, AGivenBaseHeightIsAboveTheTerrain) {
  // The height drop_m 0 gives: the lowest paw on the ground.
  const Scenario placed = parse_scenario(kHead + "initial: {drop_m: 0}\n", kPath);
  const double z0 = ScenarioSim(placed, hyperdog()).robot().base_pose().translation().z();
  const auto at_height = [&](double z) { return "initial:\n  base_position_m: [0, 0, " + num(z) + "]\n"; };
  // Paws up to 5 mm into the ground are a start; deeper is an error naming the link.
  EXPECT_EQ(build_error(at_height(z0 - 0.0049)), "");
  const std::string deep = build_error(at_height(z0 - 0.0051));
  EXPECT_EQ(deep.rfind(at(4) + "key 'initial.base_position_m': link 'FR_paw_link' starts 0.0051", 0), 0u) << deep;
  EXPECT_NE(deep.find("m below the terrain under it (more than 0.005 m)"), std::string::npos) << deep;
  // The base itself below the ground (the brief's 487 m throw).
  EXPECT_EQ(build_error(at_height(-0.5)), at(4) +
                                              "key 'initial.base_position_m': the base at z -0.5 m is below the "
                                              "terrain under it (0 m at x 0, y 0)");
  // On terrain: the box's top under the base counts, not the ground plane.
  const std::string box = "terrain:\n  pieces:\n    - box: {size_m: [1, 1, 0.5], position_m: [0, 0, 0.25]}\n";
  EXPECT_EQ(build_error(box + at_height(0.5 + z0)), "");
  EXPECT_EQ(build_error(box + "initial:\n  base_position_m: [0, 0, 0.45]\n"),
            at(7) +
                "key 'initial.base_position_m': the base at z 0.45 m is below the terrain under it (0.5 m at x 0, "
                "y 0)");
}

// The HyperDog with its IMU at 250 Hz, in the hold drive at timestep_s 0.004 (line 3): the error.
std::string paw_model_error() {
  std::ifstream in(HYPERDOG_MODEL);
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  const size_t imu = urdf.find("<imu ");
  const size_t rate = urdf.find("rate_Hz=\"500\"", imu);
  if (imu == std::string::npos || rate == std::string::npos) return "the model's <imu rate_Hz=\"500\"> moved";
  urdf.replace(rate, std::strlen("rate_Hz=\"500\""), "rate_Hz=\"250\"");
  // In a folder of its own, the meshes linked beside it.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hyperdog_initial_state_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::create_directory_symlink(std::filesystem::path(HYPERDOG_MODEL).parent_path() / "meshes",
                                            dir / "meshes");
  const std::string path = (dir / "imu_250.urdf").string();
  std::ofstream(path) << urdf;
  std::string error;
  try {
    const Scenario s = parse_scenario("model: " + path + "\nduration_s: 1\ntimestep_s: 0.004\n", kPath);
    ScenarioSim sim(s, load_model(path));
  } catch (const std::exception& e) {
    error = e.what();
  }
  std::filesystem::remove_all(dir);
  return error;
}

TEST(InitialState, TimestepDividesTheControllerImuAndPwmPeriodsAndSuitsThePaws) {
  const std::string pad = "gamepad:\n  events:\n    - {t: 0.5, tap: start}\n";
  // Controller drive: 1 ms / n.
  EXPECT_EQ(build_error("timestep_s: 0.0005\n" + pad), "");
  EXPECT_EQ(build_error("timestep_s: 0.0015\n" + pad),
            at(3) +
                "key 'timestep_s': 0.0015 s does not divide the controller's period 0.001 s, the IMU's 0.002 s and "
                "the PWM frame's 0.02 s into whole steps: allowed 0.001, 0.0005, 0.00025, 0.0002, 0.000125, ...");
  // The brief's 0.01 s with the controller: the real reason, not the paw's stiffness.
  EXPECT_EQ(build_error("timestep_s: 0.01\n" + pad)
                .rfind(at(3) + "key 'timestep_s': 0.01 s does not divide the "
                               "controller's period",
                       0),
            0u);
  // Hold drive on the actuator models: the IMU's 2 ms / n (it divides the PWM's 20 ms), and
  // below the paw springs' limit (2.68 ms).
  EXPECT_EQ(build_error("timestep_s: 0.002\n"), "");
  EXPECT_EQ(build_error("timestep_s: 0.0025\n"),
            at(3) +
                "key 'timestep_s': 0.0025 s does not divide the IMU's 0.002 s and the PWM frame's 0.02 s into whole "
                "steps: allowed 0.002, 0.001, 0.0005, 0.0004, 0.00025, ...");
  // A model whose paw springs are the only limit: the IMU at 250 Hz (4 ms).
  const std::string paw = paw_model_error();
  EXPECT_EQ(paw.rfind(at(3) + "key 'timestep_s': 0.004 s is too long for the actuator models' paw springs (", 0), 0u)
      << paw;
  EXPECT_NE(paw.find("is stable applied explicitly only for a step below 0.002683"), std::string::npos) << paw;
  EXPECT_NE(paw.find("): allowed 0.002, 0.001, 0.0008, 0.0005, 0.0004, ..."), std::string::npos) << paw;
  // Without the actuator models (a joint-space PD) the documented maximum runs.
  const Scenario pd = parse_scenario("model: {file: " + std::string(HYPERDOG_MODEL) +
                                         ", actuator_models: false}\nduration_s: 1\ntimestep_s: 0.01\n"
                                         "initial: {drop_m: 0.01, joints_deg: {\"*_upper_joint\": -45, "
                                         "\"*_lower_joint\": 90}}\n",
                                     kPath);
  ScenarioSim sim(pd, hyperdog());
  for (int i = 0; i < 100; ++i) sim.step();
  EXPECT_TRUE(std::isfinite(sim.robot().base_pose().translation().z()));
  EXPECT_GT(sim.robot().base_pose().translation().z(), 0.05);
}

TEST(InitialState, TimestepMessageOfThePawSpringNamesTheRealReason) {
  const PawSpec& spec = hyperdog().twin->paws[0];
  const double m = 0.024, max_dt = paw_max_timestep_s(spec.stiffness_N_per_m, m);
  EXPECT_NEAR(max_dt, std::sqrt(3.0 * m / spec.stiffness_N_per_m), 1e-15);
  EXPECT_NO_THROW(paw_params_from(spec, m, max_dt * (1 - 1e-9)));
  try {
    paw_params_from(spec, m, max_dt * (1 + 1e-9));
    FAIL() << "no error";
  } catch (const PawTimestepError& e) {
    EXPECT_EQ(e.max_dt_s, max_dt);
    EXPECT_NE(std::string(e.what()).find("too long for this paw spring"), std::string::npos) << e.what();
  }
}

TEST(InitialState, TelemetryAboveTheLimitNeedsAnOptIn) {
  // Rows x columns x bytes per value: the longest run at 100 Hz within the limit passes.
  const Scenario probe = parse_scenario(kHead, kPath);
  const size_t columns = TelemetryLayout(ScenarioSim(probe, hyperdog())).columns().size();
  const double max_rows = std::floor(kMaxTelemetryBytes / (static_cast<double>(columns) * kTelemetryBytesPerValue));
  const auto run = [&](double rows, const std::string& telemetry) {
    // duration_s gives rows - 1 samples after the first at 100 Hz.
    return "model: " + std::string(HYPERDOG_MODEL) + "\nduration_s: " + num((rows - 1) / 100.0) + "\n" + telemetry;
  };
  const auto error = [&](const std::string& yaml) -> std::string {
    try {
      const Scenario s = parse_scenario(yaml, kPath);
      check_telemetry_size(s, columns, s.telemetry_rate_Hz);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error(run(max_rows, "")), "");
  const std::string big = error(run(max_rows + 1, "telemetry: {rate_Hz: 100}\n"));
  EXPECT_EQ(big.rfind(at(3) + "key 'telemetry': telemetry.csv would be about 2 GB (", 0), 0u) << big;
  EXPECT_NE(big.find("above the 2 GB limit: lower duration_s or telemetry.rate_Hz, or set telemetry: {allow_large: "
                     "true}"),
            std::string::npos)
      << big;
  EXPECT_EQ(error(run(max_rows + 1, "telemetry: {rate_Hz: 100, allow_large: true}\n")), "");
  // Without a telemetry section the message names duration_s; a lower rate fits.
  EXPECT_EQ(error(run(max_rows + 1, "")).rfind(at(2) + "key 'duration_s': telemetry.csv would be about", 0), 0u);
  EXPECT_EQ(error(run(max_rows + 1, "telemetry: {rate_Hz: 50}\n")), "");
  // The build makes the same check: a day at 100 Hz (~25 GB) is refused before any step.
  const Scenario long_run = parse_scenario(
      "model: " + std::string(HYPERDOG_MODEL) + "\nduration_s: 86400\ntelemetry: {rate_Hz: 100}\n", kPath);
  try {
    ScenarioSim sim(long_run, hyperdog());
    FAIL() << "a 25 GB telemetry file was accepted";
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(at(3) + "key 'telemetry': telemetry.csv would be about ", 0), 0u) << msg;
    EXPECT_NE(msg.find(" GB (8640001 rows x " + std::to_string(columns) + " columns x ~18 bytes)"), std::string::npos)
        << msg;
  }
  Scenario allowed = long_run;
  allowed.telemetry_allow_large = true;
  EXPECT_NO_THROW(ScenarioSim(allowed, hyperdog()));
}

}  // namespace
}  // namespace hyperdog::sim
