// The HyperDog's actuator and sensor models inside the Bullet world: paw spring under static
// loads and a drop, standing heights held by the servo models, energy reported.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "hyperdog/controller/ik.hpp"
#include "sim/actuators/actuator_params.hpp"
#include "sim/run/runner.hpp"
#include "sim/twin/controller_params.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kG = 9.81;

// A paw on the model's paw joint, below a welded lower leg: the model's paw spring carries a
// static load pressed on the paw along the joint axis.
double static_compression_m(double load_N) {
  const ModelSpec hd = load_urdf(HYPERDOG_MODEL);
  const TwinSpec twin = parse_twin_spec_file(HYPERDOG_MODEL);
  const JointSpec& pj = hd.joints[hd.find_joint(twin.paws[0].joint)];
  const LinkSpec& paw = hd.links[pj.child_link];
  const LinkSpec& leg = hd.links[pj.parent_link];
  auto num = [](double v) { return std::to_string(v); };
  const std::string urdf =
      "<robot name=\"rig\"><link name=\"leg\"><inertial><mass value=\"" + num(leg.mass_kg) +
      "\"/><inertia ixx=\"1e-3\" iyy=\"1e-3\" izz=\"1e-3\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>"
      "<link name=\"paw\"><inertial><mass value=\"" +
      num(paw.mass_kg) + "\"/><inertia ixx=\"" + num(paw.inertia_kgm2(0, 0)) + "\" iyy=\"" +
      num(paw.inertia_kgm2(1, 1)) + "\" izz=\"" + num(paw.inertia_kgm2(2, 2)) +
      "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>"
      "<joint name=\"p\" type=\"prismatic\"><parent link=\"leg\"/><child link=\"paw\"/><axis xyz=\"0 0 1\"/>"
      "<limit lower=\"" +
      num(pj.lower) + "\" upper=\"" + num(pj.upper) + "\" effort=\"300\" velocity=\"5\"/></joint></robot>";
  const ModelSpec rig = parse_urdf(urdf, "rig.urdf");
  WorldParams wp;
  wp.ground_plane = false;
  wp.gravity_mps2.setZero();
  World w(wp);
  RobotOptions o;
  o.fixed_base = true;
  Robot& r = w.add_robot(rig, o);
  const PawParams pp =
      paw_params_from(twin.paws[0], paw.mass_kg * leg.mass_kg / (paw.mass_kg + leg.mass_kg), wp.timestep_s);
  release_preload_stop(r, 0);
  for (int k = 0; k < 3000; ++k) {
    apply_paw_spring(pp, r, 0);
    r.add_joint_torque(0, load_N);  // the ground pushing the paw toward the knee
    w.step();
  }
  return r.joint_position(0);
}

TEST(PawSpring, StaticLoadsCompressAsThePaperSays) {
  // 0.1 mm/N above the 148 N preload: 200 N -> 5.2 mm; 100 N -> the unit stays on its stop.
  EXPECT_NEAR(static_compression_m(200.0), 0.0052, 0.0003);
  EXPECT_LE(static_compression_m(100.0), 0.0);
  EXPECT_NEAR(static_compression_m(248.0), 0.010, 0.0003);
  EXPECT_LE(static_compression_m(600.0), 0.010 + 0.0005);  // the hard stop holds
}

// A scenario of the HyperDog held by its servo models in the standing pose.
Scenario stand(double drop_m) {
  Scenario s;
  s.path = "(test)";
  s.model_path = HYPERDOG_MODEL;
  s.duration_s = 1.0;
  s.drop_m = drop_m;
  constexpr double kDeg = std::numbers::pi / 180.0;
  s.initial_joints = {{"*_upper_joint", -45 * kDeg, true, 0}, {"*_lower_joint", 90 * kDeg, true, 0}};
  return s;
}

TEST(PawSpring, HalfMetreDropCompressesWithinTheTravel) {
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  ScenarioSim sim(stand(0.5), m);
  double max_c = 0.0;
  for (int k = 0; k < 1500; ++k) {
    sim.step();
    for (double c : sim.twin()->readout().paw_compression_m) max_c = std::max(max_c, c);
  }
  EXPECT_GT(max_c, 0.0) << "a 0.5 m drop must move the springs";
  EXPECT_LE(max_c, 0.010 + 0.0005) << "never past the hard stop";
  // ... and the robot is standing again afterwards, on its paws.
  EXPECT_GT(sim.robot().base_pose().translation().z(), 0.15);
}

// Body heights across the range, held by the servo models: paw targets from the controller's
// IK. Heights are hip axis to paw centre. The paper's 80 mm minimum is out of reach of its own
// joint limits: the knee's 130 deg folds two 150 mm links no shorter than 127 mm, and a paw
// moved fore or aft to lower the hip puts the knee below the ground or the upper leg past
// -70 deg; so the low end here is 130 mm.
TEST(ServoModels, HoldBodyHeightsAcrossTheRange) {
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  const controller::ControllerParams cp = controller_params_from(m.spec, *m.twin);
  const TwinSpec& twin = *m.twin;
  const double paw_radius = 0.020;
  for (const auto& [height_m, dx_m] : {std::pair{0.13, 0.0}, {0.16, 0.0}, {0.24, 0.0}}) {
    Scenario s = stand(0.002);
    s.initial_joints.clear();
    for (int i = 0; i < controller::kNumLegs; ++i) {
      const controller::LegGeometry& g = cp.leg[i];
      const controller::Vec3f target = {static_cast<float>(g.hip_pos_body_m[0] + dx_m),
                                        g.hip_pos_body_m[1] + g.hip_link_m, static_cast<float>(-height_m)};
      const controller::LegIkResult ik = controller::leg_ik(g, &cp.joint_limit[3 * i], target);
      ASSERT_FALSE(ik.clamped) << height_m;
      const LegSpec& leg = twin.legs[i];
      s.initial_joints.push_back({leg.hip_joint, ik.joint_rad[0], true, 0});
      s.initial_joints.push_back({leg.upper_joint, ik.joint_rad[1], true, 0});
      s.initial_joints.push_back({leg.lower_joint, ik.joint_rad[2], true, 0});
    }
    ScenarioSim sim(s, m);
    for (int k = 0; k < 3000; ++k) sim.step();
    const Eigen::Isometry3d base = sim.robot().base_pose();
    EXPECT_NEAR(base.translation().z() - paw_radius, height_m, 0.010) << height_m;
    EXPECT_GT(base.linear()(2, 2), std::cos(2.0 * std::numbers::pi / 180.0)) << height_m;  // level within 2 deg
    // Servo currents and battery power while standing: more than the electronics' idle draw,
    // far below all servos stalled.
    const TwinReadout& r = sim.twin()->readout();
    const double idle_A = 12 * twin.servo_types[0].idle_current_A;
    EXPECT_GT(r.battery_current_A, idle_A) << height_m;
    EXPECT_LT(r.battery_current_A, 12 * 5.8 * 0.5) << height_m;
    EXPECT_GT(r.battery_V * r.battery_current_A, idle_A * 8.0) << height_m;
    EXPECT_LT(r.battery_soc, 1.0);
  }
}

// The telemetry's columns named in `names`, one vector per column, every row.
std::vector<std::vector<double>> telemetry_columns(const std::string& path, const std::vector<std::string>& names) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) header.push_back(cell);
  std::vector<size_t> index;
  for (const std::string& n : names) {
    const auto it = std::find(header.begin(), header.end(), n);
    EXPECT_NE(it, header.end()) << n;
    index.push_back(static_cast<size_t>(it - header.begin()));
  }
  std::vector<std::vector<double>> out(names.size());
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) cells.push_back(cell);
    for (size_t c = 0; c < index.size(); ++c)
      out[c].push_back(index[c] < cells.size() ? std::stod(cells[index[c]]) : NAN);
  }
  return out;
}

TEST(Energy, RunReportsEnergyAndProjectedRuntime) {
  Scenario s = load_scenario(HYPERDOG_SCENARIO_DIR "/stand_hold.yaml");
  RunOptions o;
  o.out_dir = (std::filesystem::temp_directory_path() / "hyperdog_twin_test_energy").string();
  const RunResult r = run_scenario(s, load_model(s.model_path), o);
  ASSERT_TRUE(r.has_battery);
  // The oracle: the telemetry's battery voltage and current (100 Hz samples of the 1 kHz
  // steps) integrated by the rectangle rule; standing, the draw is nearly constant, so the
  // sampled integral agrees within 1 % with the twin's per-step sums.
  const auto cols = telemetry_columns(r.telemetry_path, {"t_s", "battery_V", "battery_current_A"});
  ASSERT_GT(cols[0].size(), 100u);
  double energy_J = 0.0, charge_As = 0.0;
  for (size_t k = 1; k < cols[0].size(); ++k) {
    const double dt_s = cols[0][k] - cols[0][k - 1];
    energy_J += cols[1][k] * cols[2][k] * dt_s;
    charge_As += cols[2][k] * dt_s;
  }
  const double duration_s = cols[0].back() - cols[0].front();
  EXPECT_NEAR(duration_s, s.duration_s, 1e-9);
  EXPECT_NEAR(r.energy_J, energy_J, 0.01 * energy_J);
  EXPECT_NEAR(r.mean_power_W, energy_J / duration_s, 0.01 * energy_J / duration_s);
  const double mean_current_A = charge_As / duration_s;
  EXPECT_NEAR(r.mean_current_A, mean_current_A, 0.01 * mean_current_A);
  // Runtime: the model's 8.8 Ah battery at that current, down to its 6.4 V cut-off (a few
  // per cent of the charge stay below it at this current's voltage drop).
  const BatteryParams b = battery_params_from(load_model(s.model_path).twin->battery);
  const double runtime_min = battery_runtime_min(b, mean_current_A);
  EXPECT_NEAR(r.projected_runtime_min, runtime_min, 0.01 * runtime_min);
  EXPECT_LT(r.projected_runtime_min, 8.8 / mean_current_A * 60.0);
  EXPECT_GT(r.projected_runtime_min, 0.95 * 8.8 / mean_current_A * 60.0);
  // The electronics' share: (5 + 0.4 + 0.2) W / 0.87 from the pack the whole time, and their
  // current at the run's mean voltage; without it the projection is longer.
  EXPECT_NEAR(r.electronics_power_W, 5.6 / 0.87, 1e-6);
  EXPECT_NEAR(r.electronics_energy_J, 5.6 / 0.87 * duration_s, 1e-3);
  EXPECT_NEAR(r.electronics_current_A, r.electronics_power_W / (r.mean_power_W / r.mean_current_A), 1e-9);
  EXPECT_NEAR(r.servos_only_runtime_min, battery_runtime_min(b, mean_current_A - r.electronics_current_A),
              0.01 * r.servos_only_runtime_min);
  EXPECT_GT(r.servos_only_runtime_min, r.projected_runtime_min);
  // Bounds the physics implies: more than the twelve servos' idle draw (0.15 A each) from at
  // least the empty voltage (6.4 V), less than all twelve stalled (5.8 A) at full (8.4 V).
  EXPECT_GT(r.mean_power_W, 12 * 0.15 * 6.4);
  EXPECT_LT(r.mean_power_W, 12 * 5.8 * 8.4);
  EXPECT_GT(r.projected_runtime_min, 10.0);
}

}  // namespace
}  // namespace hyperdog::sim
