// Tests of sim/run/randomize: the per-seed draws of a scenario's `randomize:` ranges (each on
// its own stream, reproducible, within its range) and each drawn quantity in the built
// simulation (world friction, masses, servo torque and deadband, sensor noise, PWM phase,
// start height and yaw).

#include "sim/run/randomize.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "sim/app/firmware_loop.hpp"
#include "sim/run/scenario_sim.hpp"
#include "sim/sensors/rng.hpp"

#ifndef HYPERDOG_MODEL
#error "HYPERDOG_MODEL must name models/hyperdog.urdf"
#endif

namespace hyperdog::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr char kPath[] = "/tmp/randomize_test.yaml";

// The HyperDog standing on its servo models, with `randomize` (the section's body, indented)
// and `extra` top-level YAML.
Scenario standing(const std::string& randomize, uint64_t seed = 1, const std::string& extra = "",
                  const std::string& initial = "  drop_m: 0.002\n") {
  std::string yaml = "duration_s: 2\nseed: " + std::to_string(seed) + "\nmodel: " + HYPERDOG_MODEL + "\ninitial:\n" +
                     initial + "  joints_deg: {\"*_upper_joint\": -45, \"*_lower_joint\": 90}\n" + extra;
  if (!randomize.empty()) yaml += "randomize:\n" + randomize;
  return parse_scenario(yaml, kPath);
}

std::map<std::string, double> draws_of(const Scenario& s) {
  std::map<std::string, double> out;
  for (const RandomDraw& d : resolve_randomization(s).randomize.draws) out[d.name] = d.value;
  return out;
}

// The ScenarioError message building `s` throws ("" if none).
std::string construction_error(const Scenario& s, bool firmware_in_loop = false) {
  try {
    ScenarioSim sim(s, load_model(s.model_path),
                    firmware_in_loop ? sim::firmware_in_loop() : ExternalControllerFactory{});
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

const char kAll[] =
    "  ground_friction: [0.6, 1.0]\n"
    "  robot_friction: [0.7, 1.2]\n"
    "  payload_mass_kg: [0.5, 2.0]\n"
    "  payload_offset_m: [[-0.03, 0.03], [-0.02, 0.02], [0.0, 0.06]]\n"
    "  link_mass_scale: [0.9, 1.1]\n"
    "  servo_torque_scale: [0.8, 1.2]\n"
    "  servo_deadband_deg: [0.1, 0.6]\n"
    "  sensor_noise_scale: [0.5, 2.0]\n"
    "  pwm_phase_ms: [0, 19]\n"
    "  yaw_deg: [-30, 30]\n";

// ---------------------------------------------------------------------------------------------
// The draws

TEST(Randomize, AScenarioWithoutRangesResolvesToItself) {
  const Scenario s = standing("");
  const Scenario r = resolve_randomization(s);
  EXPECT_FALSE(r.randomize.given);
  EXPECT_TRUE(r.randomize.draws.empty());
  EXPECT_EQ(r.ground_friction, s.ground_friction);
  EXPECT_EQ(r.robot_friction, s.robot_friction);
  EXPECT_EQ(r.disturbances.payloads.size(), 0u);
  EXPECT_FALSE(r.randomize.variation.link_mass_scale || r.randomize.variation.servo_torque_scale ||
               r.randomize.variation.servo_deadband_rad || r.randomize.variation.sensor_noise_scale ||
               r.randomize.variation.pwm_phase_steps);
}

TEST(Randomize, EachRangeDrawsFromItsOwnStreamOfTheSeed) {
  const Scenario s = standing(kAll, 5);
  const Scenario r = resolve_randomization(s);
  ASSERT_EQ(r.randomize.draws.size(), 12u);
  EXPECT_TRUE(r.randomize.ranges.empty());
  // The oracle: the first uniform of make_rng_stream(seed, component_id("randomize." + name)).
  for (size_t i = 0; i < s.randomize.ranges.size(); ++i) {
    const RandomRange& range = s.randomize.ranges[i];
    const RandomDraw& d = r.randomize.draws[i];
    EXPECT_EQ(d.name, range.name);
    EXPECT_EQ(d.line, range.line);
    if (range.name == "pwm_phase_ms") continue;  // whole steps: below
    RngStream rng = make_rng_stream(5, component_id("randomize." + range.name));
    EXPECT_EQ(d.value, range.lo + (range.hi - range.lo) * rng_uniform(rng)) << range.name;
  }
  // Resolving again changes nothing: the ranges are spent.
  const Scenario again = resolve_randomization(r);
  EXPECT_EQ(again.disturbances.payloads.size(), 1u);
  EXPECT_EQ(again.ground_friction, r.ground_friction);
  EXPECT_EQ(again.base_rpy_rad.z(), r.base_rpy_rad.z());
}

TEST(Randomize, SameSeedSameDrawsOtherSeedsOtherDraws) {
  const auto a = draws_of(standing(kAll, 7)), b = draws_of(standing(kAll, 7)), c = draws_of(standing(kAll, 8));
  EXPECT_EQ(a, b);
  int same = 0;
  for (const auto& [name, value] : a) same += c.at(name) == value;
  EXPECT_EQ(same, 0);
}

TEST(Randomize, AddingOrRemovingARangeLeavesTheOthersDrawsUnchanged) {
  const auto both = draws_of(standing("  ground_friction: [0.6, 1.0]\n  servo_torque_scale: [0.8, 1.2]\n", 3));
  const auto one = draws_of(standing("  servo_torque_scale: [0.8, 1.2]\n", 3));
  const auto reordered =
      draws_of(standing("  servo_torque_scale: [0.8, 1.2]\n  yaw_deg: [-5, 5]\n  ground_friction: [0.6, 1.0]\n", 3));
  EXPECT_EQ(both.at("servo_torque_scale"), one.at("servo_torque_scale"));
  EXPECT_EQ(both.at("servo_torque_scale"), reordered.at("servo_torque_scale"));
  EXPECT_EQ(both.at("ground_friction"), reordered.at("ground_friction"));
  // Two ranges of one seed are not the same stream: their fractions of the range differ.
  EXPECT_GT(std::abs((both.at("ground_friction") - 0.6) / 0.4 - (both.at("servo_torque_scale") - 0.8) / 0.4), 1e-6);
}

TEST(Randomize, DrawsCoverTheirRangesOverManySeeds) {
  const Scenario s = standing(kAll);
  std::map<std::string, std::pair<double, double>> seen;  // min, max
  std::map<std::string, double> sum;
  std::set<double> phases;
  constexpr int kSeeds = 2000;
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    for (const RandomRange& r : s.randomize.ranges) {
      const double v = draw_range(r, seed, s.timestep_s);
      ASSERT_GE(v, r.lo) << r.name << " seed " << seed;
      ASSERT_LE(v, r.hi) << r.name << " seed " << seed;
      auto [it, fresh] = seen.try_emplace(r.name, v, v);
      it->second = {std::min(it->second.first, v), std::max(it->second.second, v)};
      sum[r.name] += v;
      if (r.name == "pwm_phase_ms") phases.insert(v);
    }
  }
  for (const RandomRange& r : s.randomize.ranges) {
    const double w = r.hi - r.lo;
    EXPECT_LT(seen[r.name].first, r.lo + 0.01 * w) << r.name;
    EXPECT_GT(seen[r.name].second, r.hi - 0.01 * w) << r.name;
    // Uniform: the mean of 2000 draws within 4 standard errors (w / sqrt(12 n)) of the middle.
    EXPECT_NEAR(sum[r.name] / kSeeds, (r.lo + r.hi) / 2, 4 * w / std::sqrt(12.0 * kSeeds)) << r.name;
  }
  // The phase takes every whole millisecond of [0, 19] and nothing else.
  EXPECT_EQ(phases.size(), 20u);
  for (double p : phases) EXPECT_EQ(p, std::round(p));
  // A range of one value draws that value.
  EXPECT_EQ(draw_range({"ground_friction", 0.7, 0.7, 1}, 9, 0.001), 0.7);
}

// ---------------------------------------------------------------------------------------------
// Each draw in the built simulation

TEST(RandomizeEffect, FrictionDrawsAreTheWorldsAndTheRobotsFriction) {
  const Scenario s = standing("  ground_friction: [0.3, 0.5]\n  robot_friction: [1.5, 2.0]\n", 4);
  const auto d = draws_of(s);
  ScenarioSim sim(s, load_model(s.model_path));
  EXPECT_EQ(sim.world().params().ground_friction, d.at("ground_friction"));
  int colliders = 0;
  btCollisionObjectArray& objects = sim.world().bullet().getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    if (!btMultiBodyLinkCollider::upcast(objects[i])) continue;
    EXPECT_FLOAT_EQ(static_cast<float>(objects[i]->getFriction()), static_cast<float>(d.at("robot_friction")));
    ++colliders;
  }
  EXPECT_GT(colliders, 4);
  // Terrain pieces take the ground's draw too.
  const Scenario t = standing("  ground_friction: [0.3, 0.5]\n", 4,
                              "terrain:\n  pieces:\n    - box: {size_m: [1, 1, 0.1], position_m: [3, 0, 0.05]}\n");
  EXPECT_EQ(resolve_randomization(t).terrain.boxes.at(0).friction, d.at("ground_friction"));
}

TEST(RandomizeEffect, PayloadAndLinkMassScaleChangeTheBuiltMass) {
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  const double file_kg = m.spec.total_mass_kg();
  const Scenario s = standing(
      "  payload_mass_kg: [0.5, 2.0]\n  payload_offset_m: [[0.02, 0.05], [0, 0], [0.05, 0.06]]\n"
      "  link_mass_scale: [0.8, 0.9]\n",
      6);
  const auto d = draws_of(s);
  ScenarioSim sim(s, m);
  EXPECT_NEAR(sim.model().total_mass_kg(), file_kg * d.at("link_mass_scale") + d.at("payload_mass_kg"), 1e-9);
  // The payload at its drawn offset: the root link's centre of mass moves toward it.
  const LinkSpec& root0 = m.spec.links[0];
  const double k = d.at("link_mass_scale"), p = d.at("payload_mass_kg");
  const Eigen::Vector3d c0 = root0.inertial_origin.translation();
  const Eigen::Vector3d offset(d.at("payload_offset_m.x"), d.at("payload_offset_m.y"), d.at("payload_offset_m.z"));
  const Eigen::Vector3d expected = (k * root0.mass_kg * c0 + p * offset) / (k * root0.mass_kg + p);
  EXPECT_LT((sim.model().links[0].inertial_origin.translation() - expected).norm(), 1e-12);
  // Every other link scaled, inertia too.
  for (size_t l = 1; l < m.spec.links.size(); ++l) {
    EXPECT_DOUBLE_EQ(sim.model().links[l].mass_kg, k * m.spec.links[l].mass_kg) << l;
    EXPECT_DOUBLE_EQ(sim.model().links[l].inertia_kgm2(0, 0), k * m.spec.links[l].inertia_kgm2(0, 0)) << l;
  }
}

TEST(RandomizeEffect, ServoTorqueScaleScalesTheStallTorqueAndDeadbandIsTheServos) {
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  const Scenario plain = standing("");
  const Scenario s = standing("  servo_torque_scale: [0.5, 0.7]\n  servo_deadband_deg: [1.0, 2.0]\n", 2);
  const auto d = draws_of(s);
  ScenarioSim a(plain, m), b(s, m);
  for (int c = 0; c < 12; ++c) {
    const ServoParams &pa = a.twin()->params().servo[c], &pb = b.twin()->params().servo[c];
    EXPECT_DOUBLE_EQ(pb.stall_torque_Nm, pa.stall_torque_Nm * d.at("servo_torque_scale"));
    EXPECT_DOUBLE_EQ(pb.deadband_rad, d.at("servo_deadband_deg") * kDeg);
    EXPECT_NE(pb.deadband_rad, pa.deadband_rad);
    // Behaviour: a stalled servo far from its target gives the scaled stall torque (no gear
    // friction at rest, no current limit in the model).
    ServoState sa{}, sb{};
    servo_set_pulse(pa, sa, static_cast<float>(pa.center_us + 400.0));
    servo_set_pulse(pb, sb, static_cast<float>(pb.center_us + 400.0));
    const double ta = servo_step(pa, sa, pa.center_rad, 0.0, pa.nominal_voltage_V, 0.001).torque_Nm;
    const double tb = servo_step(pb, sb, pb.center_rad, 0.0, pb.nominal_voltage_V, 0.001).torque_Nm;
    EXPECT_NEAR(std::abs(ta), pa.stall_torque_Nm, 1e-9) << c;
    EXPECT_NEAR(tb, ta * d.at("servo_torque_scale"), 1e-9) << c;
    // Inside the drawn deadband (but outside the model's own): no drive.
    ServoState sd{}, se{};
    servo_set_pulse(pb, sd, static_cast<float>(pb.center_us));
    servo_set_pulse(pa, se, static_cast<float>(pa.center_us));
    const double within = 0.9 * pb.deadband_rad;
    EXPECT_EQ(servo_step(pb, sd, sd.target_rad + within, 0.0, pb.nominal_voltage_V, 0.001).drive, 0.0) << c;
    EXPECT_NE(servo_step(pa, se, se.target_rad + within, 0.0, pa.nominal_voltage_V, 0.001).drive, 0.0) << c;
  }
  // The robot sags under weaker servos.
  Scenario weak = standing("  servo_torque_scale: [0.15, 0.15]\n");
  ScenarioSim w(weak, m), n(plain, m);
  for (int k = 0; k < 1500; ++k) {
    w.step();
    n.step();
  }
  EXPECT_LT(w.robot().base_pose().translation().z(), n.robot().base_pose().translation().z() - 0.02);
}

// RMS of the IMU's x gyro over 1 s of standing still.
double gyro_rms(const Scenario& s, const LoadedModel& m) {
  ScenarioSim sim(s, m);
  for (int k = 0; k < 300; ++k) sim.step();
  double sq = 0;
  int n = 0;
  for (int k = 0; k < 1000; ++k) {
    sim.step();
    if (sim.steps() % 2) continue;  // one reading per 500 Hz sample
    const double g = sim.twin()->sensors().imu.gyro_radps[0];
    sq += g * g;
    ++n;
  }
  return std::sqrt(sq / n);
}

TEST(RandomizeEffect, SensorNoiseScaleScalesTheNoise) {
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  const Scenario s = standing("  sensor_noise_scale: [8, 12]\n", 3);
  const double k = draws_of(s).at("sensor_noise_scale");
  ScenarioSim a(standing(""), m), b(s, m);
  EXPECT_DOUBLE_EQ(b.twin()->params().imu.gyro_noise_radps, k * a.twin()->params().imu.gyro_noise_radps);
  EXPECT_DOUBLE_EQ(b.twin()->params().imu.accel_noise_mps2, k * a.twin()->params().imu.accel_noise_mps2);
  EXPECT_DOUBLE_EQ(b.twin()->params().imu.orientation_noise_rad, k * a.twin()->params().imu.orientation_noise_rad);
  EXPECT_DOUBLE_EQ(b.twin()->params().pot[0].noise_rad, k * a.twin()->params().pot[0].noise_rad);
  EXPECT_DOUBLE_EQ(b.twin()->params().current_sensor.noise_A, k * a.twin()->params().current_sensor.noise_A);
  // The readings: the gyro's spread at rest is the scaled sigma (the true rate is far smaller).
  const double own = a.twin()->params().imu.gyro_noise_radps;
  EXPECT_NEAR(gyro_rms(s, m), k * own, 0.15 * k * own);
  EXPECT_LT(gyro_rms(standing("  sensor_noise_scale: [0, 0]\n"), m), 0.2 * own);
}

TEST(RandomizeEffect, PwmPhaseDelaysTheFirstFrameToItsStep) {
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  const Scenario s = standing("  pwm_phase_ms: [5, 15]\n", 11);
  const double phase_ms = draws_of(s).at("pwm_phase_ms");
  const auto phase = static_cast<int64_t>(std::llround(phase_ms));
  ASSERT_GT(phase, 0);
  ScenarioSim sim(s, m);
  EXPECT_EQ(sim.rates().pwm_phase_steps, phase);
  while (sim.steps() < phase) {
    sim.step();
    ASSERT_EQ(sim.twin()->readout().pulse_us[0], 0.0) << sim.steps();
  }
  sim.step();  // the step numbered `phase` takes the first frame
  EXPECT_GT(sim.twin()->readout().pulse_us[0], 0.0);
  ScenarioSim plain(standing(""), m);
  plain.step();
  EXPECT_GT(plain.twin()->readout().pulse_us[0], 0.0);
  EXPECT_EQ(plain.rates().pwm_phase_steps, 0);
}

TEST(RandomizeEffect, DropAndYawPlaceTheRobot) {
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  const Scenario s = standing("  drop_m: [0.02, 0.05]\n  yaw_deg: [20, 40]\n", 8, "", "");
  const auto d = draws_of(s);
  ScenarioSim ground(standing("", 8, "", ""), m), sim(s, m);
  const Eigen::Isometry3d p0 = ground.robot().base_pose(), p = sim.robot().base_pose();
  EXPECT_NEAR(p.translation().z() - p0.translation().z(), d.at("drop_m"), 1e-9);
  const Eigen::Vector3d x = p.linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(x.y(), x.x()), d.at("yaw_deg") * kDeg, 1e-9);
  // Added to the file's own yaw.
  const Scenario turned = standing("  yaw_deg: [20, 40]\n", 8, "", "  base_rpy_deg: [0, 0, 90]\n");
  EXPECT_NEAR(resolve_randomization(turned).base_rpy_rad.z(), (90 + d.at("yaw_deg")) * kDeg, 1e-12);
}

TEST(RandomizeEffect, TheBuildChecksWhatTheParserCannot) {
  // Servo and sensor ranges need the twin's models.
  const std::string no_twin = "model: {file: " + std::string(HYPERDOG_MODEL) +
                              ", actuator_models: false}\nduration_s: 1\nrandomize:\n  ground_friction: [0.5, 1]\n"
                              "  sensor_noise_scale: [0.5, 2]\n";
  EXPECT_EQ(construction_error(parse_scenario(no_twin, kPath)),
            std::string(kPath) +
                ":5: key 'randomize.sensor_noise_scale': needs the actuator and sensor models of a "
                "<twin> element (" +
                HYPERDOG_MODEL + ": model.actuator_models is false)");
  // A deadband at or above the full-drive error (the model's 4 deg).
  const Scenario wide = standing("  servo_deadband_deg: [4, 5]\n");
  EXPECT_NE(construction_error(wide).find(":8: key 'randomize.servo_deadband_deg': a deadband of 4."),
            std::string::npos)
      << construction_error(wide);
  EXPECT_EQ(construction_error(standing("  servo_deadband_deg: [3.9, 3.9]\n")), "");
  // A payload range whose max, not only its draw, must stay within 3x the model's mass.
  const Scenario heavy = standing("  payload_mass_kg: [1, 20]\n", 1, "disturbances:\n  - payload: {mass_kg: 1}\n");
  EXPECT_NE(
      construction_error(heavy).find(":10: key 'randomize.payload_mass_kg': max 20 (payloads in all 21) is above "),
      std::string::npos)
      << construction_error(heavy);
  EXPECT_EQ(
      construction_error(standing("  payload_mass_kg: [1, 10]\n", 1, "disturbances:\n  - payload: {mass_kg: 1}\n")),
      "");
  // The firmware sets its own PWM phase.
  const Scenario fw = standing("  pwm_phase_ms: [0, 10]\n", 1, "gamepad:\n  events:\n    - {t: 0.1, tap: start}\n");
  EXPECT_NE(construction_error(fw, true).find("key 'randomize.pwm_phase_ms': the firmware in the loop"),
            std::string::npos)
      << construction_error(fw, true);
  EXPECT_EQ(
      construction_error(
          standing("  servo_torque_scale: [0.9, 1]\n", 1, "gamepad:\n  events:\n    - {t: 0.1, tap: start}\n"), true),
      "");
}

}  // namespace
}  // namespace hyperdog::sim
