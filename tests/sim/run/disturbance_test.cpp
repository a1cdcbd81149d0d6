// Tests of sim/run/disturbance_player: payloads against the parallel-axis theorem and statics,
// pushes against the momentum balance and the work-energy theorem, a friction change against a sliding block's analytic
// motion, servo and IMU faults in the running twin, and the construction-time errors.

#include "sim/run/disturbance_player.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "sim/app/firmware_loop.hpp"
#include "sim/run/scenario_sim.hpp"

#ifndef HYPERDOG_MODEL
#error "HYPERDOG_MODEL must name models/hyperdog.urdf"
#endif

namespace hyperdog::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG = 9.81;
constexpr char kPath[] = "/tmp/disturbance_test.yaml";
const char* const kPaws[] = {"FR_paw_link", "FL_paw_link", "BR_paw_link", "BL_paw_link"};

// The HyperDog standing on its servo models (2 mm drop), then `extra` YAML (disturbances, ...).
Scenario standing(double duration_s, const std::string& extra, uint64_t seed = 1) {
  const std::string yaml =
      "duration_s: " + std::to_string(duration_s) + "\nseed: " + std::to_string(seed) + "\nmodel: " + HYPERDOG_MODEL +
      "\ninitial:\n  drop_m: 0.002\n  joints_deg: {\"*_upper_joint\": -45, \"*_lower_joint\": 90}\n" + extra;
  return parse_scenario(yaml, kPath);
}

void run_to(ScenarioSim& sim, double t_s) {
  const auto steps = static_cast<int64_t>(std::llround(t_s / sim.scenario().timestep_s));
  while (sim.steps() < steps) sim.step();
}

// Linear momentum of the whole robot [kg·m/s, world]: every link's mass at its COM's velocity.
Eigen::Vector3d momentum(const Robot& r) {
  const ModelSpec& m = r.model();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (size_t l = 0; l < m.links.size(); ++l) {
    if (!m.links[l].has_inertial) continue;
    const int li = static_cast<int>(l);
    const Eigen::Vector3d com = r.link_pose(li) * m.links[l].inertial_origin.translation();
    p += m.links[l].mass_kg * r.link_point_velocity(li, com);
  }
  return p;
}

// Centre of pressure of the paws' normal contact forces (x, y, world) and their sum [N].
std::pair<Eigen::Vector2d, double> centre_of_pressure(const Robot& r) {
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  double total = 0.0;
  for (const char* paw : kPaws) {
    const int l = r.model().find_link(paw);
    const double fz = r.contact_force(l).z();
    moment += fz * r.link_pose(l).translation().head<2>();
    total += fz;
  }
  return {moment / total, total};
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

// A folder with a 1 kg block (0.2 x 0.2 x 0.1 m box, inertia about its centre diag(0.004,
// 0.004, 0.0067) kg·m²), the model of the block scenarios.
std::string block_dir() {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hyperdog_disturbance_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "block.urdf") << R"(<robot name="block"><link name="block">
    <inertial><mass value="1"/><inertia ixx="0.004" iyy="0.004" izz="0.0067" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link></robot>)";
  return dir.string();
}

std::string block_scenario(const std::string& extra) {
  return "duration_s: 2.0\nmodel: block.urdf\n" + extra;
}

// ---------------------------------------------------------------------------------------------
// Payloads

constexpr char kBody[] = R"(<robot name="body">
  <link name="base"><inertial><origin xyz="0.1 0 0" rpy="0 0 0.5"/><mass value="2"/>
    <inertia ixx="0.01" iyy="0.02" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="arm"><inertial><mass value="0.3"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.1"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";

// Oracle, by another route: inertia of every part about the link origin, then moved to the
// total COM (I_com = I_origin - M (|c|^2 E - c c^T)).
TEST(WithPayloads, CombinesMassComAndInertiaExactly) {
  const ModelSpec m = parse_urdf(kBody, "body.urdf");
  Payload a, b;
  a.mass_kg = 1.0;
  a.offset_m = {0, 0.2, 0};
  b.mass_kg = 0.5;
  b.offset_m = {-0.1, 0, 0.1};
  const ModelSpec loaded = with_payloads(m, {a, b});

  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto about_origin = [](double mass, const Eigen::Vector3d& c) {
    return mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  };
  const Eigen::Vector3d c0(0.1, 0, 0);
  Eigen::Matrix3d i_origin = rot * Eigen::Vector3d(0.01, 0.02, 0.03).asDiagonal() * rot.transpose() +
                             about_origin(2.0, c0) + about_origin(1.0, a.offset_m) + about_origin(0.5, b.offset_m);
  const double mass = 3.5;
  const Eigen::Vector3d com = (2.0 * c0 + 1.0 * a.offset_m + 0.5 * b.offset_m) / mass;  // (0.15, 0.2, 0.05) / 3.5
  const Eigen::Matrix3d i_com = i_origin - about_origin(mass, com);

  const LinkSpec& root = loaded.links[0];
  EXPECT_DOUBLE_EQ(root.mass_kg, mass);
  EXPECT_NEAR((root.inertial_origin.translation() - Eigen::Vector3d(0.15, 0.2, 0.05) / 3.5).norm(), 0.0, 1e-15);
  EXPECT_NEAR((root.inertial_origin.translation() - com).norm(), 0.0, 1e-15);
  EXPECT_TRUE(root.inertial_origin.linear().isIdentity(0.0));
  EXPECT_NEAR((root.inertia_kgm2 - i_com).norm(), 0.0, 1e-15);
  EXPECT_NEAR(loaded.total_mass_kg(), m.total_mass_kg() + 1.5, 1e-15);
  // The rest of the model is untouched; no payloads is the model itself.
  EXPECT_EQ(loaded.links[1].mass_kg, 0.3);
  EXPECT_EQ(with_payloads(m, {}).links[0].inertia_kgm2, m.links[0].inertia_kgm2);
  // A massless root gets the point mass alone.
  ModelSpec massless = m;
  massless.links[0].has_inertial = false;
  const ModelSpec loaded_massless = with_payloads(massless, {a});
  const LinkSpec& p = loaded_massless.links[0];
  EXPECT_TRUE(p.has_inertial);
  EXPECT_EQ(p.mass_kg, 1.0);
  EXPECT_EQ(p.inertial_origin.translation(), a.offset_m);
  EXPECT_NEAR(p.inertia_kgm2.norm(), 0.0, 1e-15);
}

// A standing robot carries the payload: the paws' normal forces sum to the loaded weight and
// their centre of pressure moves by the statics' prediction m / (M + m) * (p - COM), the
// payload at p = base * offset (2 kg at 5 cm forward, 3 cm left, 5 cm up: about 14 mm).
TEST(Payload, StandingRobotsCentreOfPressureMovesAsPredicted) {
  const std::string payload = "disturbances:\n  - payload: {mass_kg: 2.0, offset_m: [0.05, 0.03, 0.05]}\n";
  const Scenario empty = standing(1.5, ""), loaded = standing(1.5, payload);
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  ScenarioSim a(empty, m), b(loaded, m);
  run_to(a, 1.5);
  run_to(b, 1.5);
  EXPECT_NEAR(b.model().total_mass_kg(), m.spec.total_mass_kg() + 2.0, 1e-12);
  const auto [cop_a, fz_a] = centre_of_pressure(a.robot());
  const auto [cop_b, fz_b] = centre_of_pressure(b.robot());
  EXPECT_NEAR(fz_a, m.spec.total_mass_kg() * kG, 0.01 * fz_a);
  EXPECT_NEAR(fz_b, (m.spec.total_mass_kg() + 2.0) * kG, 0.01 * fz_b);
  // The unloaded COP is the robot's COM (statics); the payload sits at base * offset.
  const Eigen::Vector2d p = (b.robot().base_pose() * Eigen::Vector3d(0.05, 0.03, 0.05)).head<2>();
  const Eigen::Vector2d shift = 2.0 / (m.spec.total_mass_kg() + 2.0) * (p - cop_a);
  EXPECT_GT(shift.norm(), 0.01);
  EXPECT_NEAR((cop_b - cop_a - shift).norm(), 0.0, 0.0015)
      << "measured " << (cop_b - cop_a).transpose() << ", predicted " << shift.transpose();
}

// ---------------------------------------------------------------------------------------------
// Pushes

// A free rigid block (1 kg, 0.2 x 0.2 x 0.1 m, no ground), impulse at a point off its centre:
// the Newton-Euler oracle, dv = J / m and dw = I^-1 (r x J), in the impulse's step
// (round(t / dt) = 50) only; gravity alone before and after.
TEST(Push, ImpulseOnAFreeBodyChangesItsVelocityByJOverM) {
  Scenario s =
      parse_scenario(block_scenario("initial: {base_position_m: [0, 0, 1]}\ndisturbances:\n"
                                    "  - push: {t: 0.05, impulse_Ns: [0.5, 3.0, -1.0], point_m: [0.1, 0.05, 0.04]}\n"),
                     block_dir() + "/push.yaml");
  s.terrain.ground_plane = false;
  ScenarioSim sim(s, load_model(s.model_path));
  const Eigen::Vector3d g_dt(0, 0, -kG * s.timestep_s), impulse(0.5, 3.0, -1.0);
  const Eigen::Vector3d dw =
      Eigen::Vector3d(1 / 0.004, 1 / 0.004, 1 / 0.0067).cwiseProduct(Eigen::Vector3d(0.1, 0.05, 0.04).cross(impulse));
  run_to(sim, 0.049);
  Eigen::Vector3d v = sim.robot().base_linear_velocity();
  sim.step();
  EXPECT_NEAR((sim.robot().base_linear_velocity() - v - g_dt).norm(), 0.0, 1e-12);
  EXPECT_NEAR(sim.robot().base_angular_velocity().norm(), 0.0, 1e-12);
  v = sim.robot().base_linear_velocity();
  sim.step();  // step 50
  EXPECT_NEAR((sim.robot().base_linear_velocity() - v - g_dt - impulse / 1.0).norm(), 0.0, 1e-9);
  EXPECT_NEAR((sim.robot().base_angular_velocity() - dw).norm(), 0.0, 1e-6 * dw.norm()) << dw.transpose();
  v = sim.robot().base_linear_velocity();
  sim.step();
  EXPECT_NEAR((sim.robot().base_linear_velocity() - v - g_dt).norm(), 0.0, 1e-9);
}

// A 20 N push for 0.1 s, off the block's centre, on the block falling free: each step its work
// (0.0006 to 0.06 J) is the mechanical energy the block gains (work-energy theorem), to within
// the semi-implicit step's own error (m g^2 dt^2 / 2 = 5e-5 J with gravity; 2e-5 J spinning at
// 25 rad/s); outside the push the work is 0.
TEST(Push, ItsWorkIsTheEnergyItGivesAFreeBody) {
  Scenario s = parse_scenario(block_scenario("initial: {base_position_m: [0, 0, 1]}\ndisturbances:\n"
                                             "  - push: {t: 0.05, force_N: [12, -16, 0], duration_s: 0.1, "
                                             "point_m: [0.1, 0.05, 0.04]}\n"),
                              block_dir() + "/push_work.yaml");
  s.terrain.ground_plane = false;
  ScenarioSim sim(s, load_model(s.model_path));
  auto energy = [&] { return sim.robot().kinetic_energy_J() + sim.robot().potential_energy_J(); };
  run_to(sim, 0.05);  // the push acts in steps 50 to 149
  EXPECT_EQ(sim.push_work_J(), 0.0);
  const double e_start = energy();
  double e = e_start, total_work_J = 0.0;
  while (sim.steps() < 150) {
    sim.step();
    const double w = sim.push_work_J(), next = energy();
    ASSERT_GT(w, 0.0) << sim.steps();
    ASSERT_NEAR(next - e, w, 1e-4) << sim.steps();
    total_work_J += w;
    e = next;
  }
  EXPECT_NEAR(energy() - e_start, total_work_J, 0.01 * total_work_J);
  sim.step();
  EXPECT_EQ(sim.push_work_J(), 0.0);
}

// The HyperDog falling free (no ground) with a 1.5 kg payload: its momentum (summed over the
// links) grows by M g dt per step, plus J in the impulse's step. The impulse on the base spins
// it against the legs' hinges, and the semi-implicit step's own momentum error grows with the
// spin (~0.01 N·s per step at ~8 rad/s; ~2e-6 N·s per step before it): 1 % of J, where the
// payload's mass is 30 % of the robot's.
TEST(Push, ImpulseOnTheRobotChangesItsMomentumByJ) {
  Scenario s = standing(0.2,
                        "disturbances:\n  - push: {t: 0.05, impulse_Ns: [0.5, 3.0, -1.0], point_m: [0.1, 0.05, 0.04]}\n"
                        "  - payload: {mass_kg: 1.5, offset_m: [0, 0, 0.04]}\n");
  s.terrain.ground_plane = false;
  ScenarioSim sim(s, load_model(HYPERDOG_MODEL));
  const double mass = sim.model().total_mass_kg(), dt = s.timestep_s;
  ASSERT_NEAR(mass, 6.5, 0.06);
  const Eigen::Vector3d gravity_step = mass * Eigen::Vector3d(0, 0, -kG) * dt, impulse(0.5, 3.0, -1.0);
  run_to(sim, 0.01);
  Eigen::Vector3d p = momentum(sim.robot());
  // Up to the impulse's step: gravity only.
  while (sim.steps() < 50) {
    sim.step();
    const Eigen::Vector3d next = momentum(sim.robot());
    ASSERT_NEAR((next - p - gravity_step).norm(), 0.0, 1e-5) << sim.steps();
    p = next;
  }
  // The impulse's step: + J, so the COM's velocity changes by J / M.
  sim.step();
  const Eigen::Vector3d dv = (momentum(sim.robot()) - p - gravity_step) / mass;
  EXPECT_NEAR((dv - impulse / mass).norm(), 0.0, 0.01 * impulse.norm() / mass) << dv.transpose() * mass;
  // Then gravity only again.
  p = momentum(sim.robot());
  sim.step();
  EXPECT_NEAR((momentum(sim.robot()) - p - gravity_step).norm(), 0.0, 0.01 * impulse.norm());
}

// A force push of 60 N (more than the paws' friction can hold, 1.0 x 49 N) for 0.25 s, 15 cm
// below the base origin (low, so it slides the robot rather than tipping it), moves the
// standing robot ~10 cm sideways; a zero push leaves it bit-identical to no push.
TEST(Push, ForcePushMovesAStandingRobotSidewaysAndAZeroPushDoesNot) {
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  ScenarioSim none(standing(3.0, ""), m);
  ScenarioSim zero(standing(3.0, "disturbances:\n  - push: {t: 1.0, force_N: [0, 0, 0], duration_s: 0.25}\n"), m);
  ScenarioSim push(
      standing(3.0,
               "disturbances:\n  - push: {t: 1.0, force_N: [0, 60, 0], duration_s: 0.25, point_m: [0, 0, -0.15]}\n"),
      m);
  run_to(none, 1.0);
  run_to(zero, 1.0);
  run_to(push, 1.0);
  const Eigen::Vector3d y0 = push.robot().base_pose().translation();
  run_to(none, 3.0);
  run_to(zero, 3.0);
  run_to(push, 3.0);
  EXPECT_EQ(zero.robot().base_pose().translation(), none.robot().base_pose().translation());
  EXPECT_EQ(zero.robot().base_pose().linear(), none.robot().base_pose().linear());
  EXPECT_LT((none.robot().base_pose().translation() - y0).norm(), 1e-3);
  const Eigen::Vector3d d = push.robot().base_pose().translation() - y0;
  EXPECT_GT(d.y(), 0.05) << d.transpose();
  EXPECT_LT(std::abs(d.x()), 0.2 * d.y());
  EXPECT_GT(push.robot().base_pose().linear()(2, 2), std::cos(5 * kDeg));  // standing again, not knocked over
}

// ---------------------------------------------------------------------------------------------
// Friction

// A 1 kg block pushed with 3 N: held by friction 1.0 (9.81 N), it slides once the ground's
// friction drops to 0.1 at t = 1 s (robot 1.0 x ground 0.1): a = (3 - 0.981) / 1 m/s^2,
// x = a (t - 1)^2 / 2 = 1.0095 m at t = 2 s.
TEST(Friction, ChangeAtTMakesABlockSlideAfterTAndNotBefore) {
  const Scenario s = parse_scenario(block_scenario(R"(initial: {base_position_m: [0, 0, 0.05]}
disturbances:
  - push: {t: 0, force_N: [3, 0, 0], duration_s: 2.0}
  - friction: {t: 1.0, surface: ground, value: 0.1}
)"),
                                    block_dir() + "/friction.yaml");
  ScenarioSim sim(s, load_model(s.model_path));
  run_to(sim, 1.0);
  EXPECT_LT(std::abs(sim.robot().base_pose().translation().x()), 1e-4);
  run_to(sim, 1.5);
  const double x_half = sim.robot().base_pose().translation().x();
  run_to(sim, 2.0);
  const double a = 3.0 - 0.1 * kG;
  EXPECT_NEAR(x_half, 0.5 * a * 0.25, 0.03 * 0.5 * a * 0.25);
  EXPECT_NEAR(sim.robot().base_pose().translation().x(), 0.5 * a, 0.03 * 0.5 * a);
  EXPECT_NEAR(sim.robot().base_linear_velocity().x(), a, 0.03 * a);
}

TEST(Friction, UnknownSurfaceIsAnErrorNamingTheLine) {
  const Scenario s = standing(1.0, "disturbances:\n  - friction: {t: 0.5, surface: ice, value: 0.1}\n");
  const std::string msg = construction_error(s);
  EXPECT_EQ(msg.rfind(std::string(kPath) + ":8: key 'disturbances[0].friction.surface': no terrain surface 'ice'", 0),
            0u)
      << msg;
}

// ---------------------------------------------------------------------------------------------
// Servo faults

TEST(ServoFaultRun, NeedsATwinAndAServoDrivenJoint) {
  Scenario s = standing(1.0, "disturbances:\n  - servo_fault: {t: 0.5, servo: 3, mode: dead}\n");
  s.actuator_models = false;
  std::string msg = construction_error(s);
  EXPECT_EQ(msg.rfind(std::string(kPath) + ":8: key 'disturbances[0].servo_fault.servo': servo faults need", 0), 0u)
      << msg;
  EXPECT_NE(msg.find("actuator_models is false"), std::string::npos) << msg;
  for (const char* joint : {"FR_paw_joint", "FR_knee_joint"}) {
    msg = construction_error(standing(
        1.0, std::string("disturbances:\n  - imu_fault: {t: 0, mode: stuck}\n  - servo_fault: {t: 0.5, servo: ") +
                 joint + ", mode: dead}\n"));
    EXPECT_EQ(
        msg.rfind(std::string(kPath) + ":9: key 'disturbances[1].servo_fault.servo': no servo drives a joint '" + joint,
                  0),
        0u)
        << msg;
  }
}

// Both front knee servos dead at 0.5 s: no current, only the gear friction's torque, and the
// front of the robot sinks where the healthy robot stands still. By joint name and by channel
// (FR_lower_joint and FL_lower_joint are channels 2 and 5) the same faults.
TEST(ServoFaultRun, DeadKneesDrawNothingAndTheFrontSinks) {
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  ScenarioSim healthy(standing(1.5, ""), m);
  ScenarioSim by_name(standing(1.5,
                               "disturbances:\n  - servo_fault: {t: 0.5, servo: FR_lower_joint, mode: dead}\n"
                               "  - servo_fault: {t: 0.5, servo: FL_lower_joint, mode: dead}\n"),
                      m);
  ScenarioSim by_channel(standing(1.5,
                                  "disturbances:\n  - servo_fault: {t: 0.5, servo: 2, mode: dead}\n"
                                  "  - servo_fault: {t: 0.5, servo: 5, mode: dead}\n"),
                         m);
  for (ScenarioSim* sim : {&healthy, &by_name, &by_channel}) run_to(*sim, 0.5);
  const int hip = m.spec.find_link("FR_hip_link");
  const double z0 = by_name.robot().link_pose(hip).translation().z();
  EXPECT_GT(by_name.twin()->readout().current_A[2], 0.1);  // powered up to the fault
  for (int k = 0; k < 1000; ++k) {
    for (ScenarioSim* sim : {&healthy, &by_name, &by_channel}) sim->step();
    const TwinReadout& r = by_name.twin()->readout();
    for (int c : {2, 5}) {
      ASSERT_EQ(r.current_A[c], 0.0) << k;
      ASSERT_LE(std::abs(r.torque_Nm[c]), 0.05 + 1e-12) << k;  // gear friction at most
      ASSERT_EQ(r.torque_Nm[c], by_channel.twin()->readout().torque_Nm[c]) << k;
    }
    ASSERT_GT(r.current_A[1], 0.0) << k;  // the others still powered
  }
  EXPECT_GT(z0 - by_name.robot().link_pose(hip).translation().z(), 0.02);
  EXPECT_LT(std::abs(healthy.robot().link_pose(hip).translation().z() - z0), 0.001);
}

// Every servo weak at 0.5 s: at 0.15 (1.05 N·m stall) the robot can no longer stand and sags,
// at rest again (1.5 s) with the servos at most at their scaled stall torque (plus gear
// friction); at 0.6 (4.2 N·m) it still stands.
TEST(ServoFaultRun, WeakServosLetTheRobotSag) {
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  for (const double scale : {0.15, 0.6}) {
    std::string faults = "disturbances:\n";
    for (int c = 0; c < 12; ++c)
      faults += "  - servo_fault: {t: 0.5, servo: " + std::to_string(c) +
                ", mode: weak, torque_scale: " + std::to_string(scale) + "}\n";
    ScenarioSim sim(standing(1.5, faults), m);
    run_to(sim, 0.5);
    const double z0 = sim.robot().base_pose().translation().z();
    run_to(sim, 1.5);
    const double sag = z0 - sim.robot().base_pose().translation().z();
    if (scale < 0.5) {
      EXPECT_GT(sag, 0.03);
      const TwinReadout& r = sim.twin()->readout();
      for (int c = 0; c < 12; ++c) EXPECT_LE(std::abs(r.torque_Nm[c]), scale * 7.0 * r.battery_V / 8.4 + 0.05) << c;
    } else {
      EXPECT_LT(sag, 0.005);
    }
  }
}

// Stuck FR upper servo (channel 1) at 0.5 s, then a 4 N·s sideways and 2 N·s downward hit at
// 0.8 s: the jammed servo's angle stays within its stiff hold's deflection (1 deg per 7 N·m).
TEST(ServoFaultRun, StuckServoHoldsItsAngleThroughAHit) {
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  ScenarioSim sim(standing(1.5,
                           "disturbances:\n  - servo_fault: {t: 0.5, servo: FR_upper_joint, mode: stuck}\n"
                           "  - push: {t: 0.8, impulse_Ns: [0, 4, -2]}\n"),
                  m);
  run_to(sim, 0.5);
  const double jam = sim.twin()->readout().angle_rad[1];
  double worst = 0.0, torque = 0.0;
  while (sim.steps() < 1500) {
    sim.step();
    worst = std::max(worst, std::abs(sim.twin()->readout().angle_rad[1] - jam));
    torque = std::max(torque, std::abs(sim.twin()->readout().torque_Nm[1]));
  }
  EXPECT_LT(worst, torque / 7.0 * kDeg + 0.1 * kDeg) << "peak torque " << torque;
  EXPECT_LT(worst, 2.0 * kDeg);
}

// ---------------------------------------------------------------------------------------------
// IMU faults

// Stuck at 0.5 s, then an impulse spins the body: the controller's IMU inputs stop changing.
TEST(ImuFaultRun, StuckReadingsDoNotChangeWhileTheBodyMoves) {
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  ScenarioSim sim(standing(1.0,
                           "disturbances:\n  - imu_fault: {t: 0.5, mode: stuck}\n"
                           "  - push: {t: 0.6, impulse_Ns: [0, 3, 0], point_m: [0, 0, 0.1]}\n"),
                  m);
  run_to(sim, 0.5);
  sim.step();  // the fault's first step: the last healthy sample is what stays
  const controller::Imu frozen = sim.twin()->sensors().imu;
  double max_rate = 0.0;
  while (sim.steps() < 1000) {
    sim.step();
    const controller::Imu& imu = sim.twin()->sensors().imu;
    ASSERT_EQ(imu.roll_rad, frozen.roll_rad);
    ASSERT_EQ(imu.pitch_rad, frozen.pitch_rad);
    ASSERT_EQ(imu.yaw_rad, frozen.yaw_rad);
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(imu.gyro_radps[i], frozen.gyro_radps[i]);
      ASSERT_EQ(imu.accel_mps2[i], frozen.accel_mps2[i]);
    }
    max_rate = std::max(max_rate, sim.robot().base_angular_velocity().norm());
  }
  EXPECT_GT(max_rate, 0.5);  // the body did move
}

// Noisy from 0.2 s (gyro 5 deg/s, accel 1 m/s^2, attitude 3 deg) on a robot standing still:
// the readings' spread is the model's own noise and the extra one added in quadrature;
// the same seed gives the same readings, another seed others.
TEST(ImuFaultRun, NoisyHasTheRequestedSpreadAndIsReproducible) {
  const std::string fault =
      "disturbances:\n  - imu_fault: {t: 0.2, mode: noisy, gyro_noise_dps: 5, accel_noise_mps2: 1, attitude_noise_deg: "
      "3}\n";
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  ScenarioSim a(standing(2.2, fault, 7), m), b(standing(2.2, fault, 7), m), c(standing(2.2, fault, 8), m);
  for (ScenarioSim* sim : {&a, &b, &c}) run_to(*sim, 0.2);
  double gyro_sq = 0, accel_y_sq = 0, roll_sq = 0;
  int n = 0, same_as_other = 0;
  while (a.steps() < 2200) {
    for (ScenarioSim* sim : {&a, &b, &c}) sim->step();
    if (a.steps() % 2) continue;  // one reading per 500 Hz sample
    const controller::Imu &x = a.twin()->sensors().imu, &y = b.twin()->sensors().imu;
    ASSERT_EQ(x.gyro_radps[0], y.gyro_radps[0]);
    ASSERT_EQ(x.accel_mps2[2], y.accel_mps2[2]);
    ASSERT_EQ(x.roll_rad, y.roll_rad);
    same_as_other += x.gyro_radps[0] == c.twin()->sensors().imu.gyro_radps[0];
    gyro_sq += x.gyro_radps[0] * x.gyro_radps[0];
    accel_y_sq += x.accel_mps2[1] * x.accel_mps2[1];
    roll_sq += x.roll_rad * x.roll_rad;
    ++n;
  }
  EXPECT_LT(same_as_other, 5);
  const double own_gyro = 0.002, own_accel = 0.02;  // the model's <imu> (1 sigma)
  EXPECT_NEAR(std::sqrt(gyro_sq / n), std::hypot(5 * kDeg, own_gyro), 0.1 * 5 * kDeg);
  EXPECT_NEAR(std::sqrt(accel_y_sq / n), std::hypot(1.0, own_accel), 0.1);
  EXPECT_NEAR(std::sqrt(roll_sq / n), 3 * kDeg, 0.1 * 3 * kDeg);
}

TEST(ImuFaultRun, NeedsATwinAndNoDriftWithTheFirmwareInTheLoop) {
  Scenario s = standing(1.0, "disturbances:\n  - imu_fault: {t: 0.5, mode: stuck}\n");
  s.actuator_models = false;
  EXPECT_EQ(construction_error(s).rfind(std::string(kPath) + ":8: key 'disturbances[0].imu_fault': IMU faults need", 0),
            0u)
      << construction_error(s);
  Scenario with_pad =
      standing(1.0, "gamepad: {events: [{t: 0.1, tap: start}]}\ndisturbances:\n  - imu_fault: {t: 0.5, mode: stuck}\n");
  // Stuck, noisy, saturated: the twin's readings feed the firmware's emulated MPU-9250.
  EXPECT_EQ(construction_error(with_pad, /*firmware_in_loop=*/true), "");
  EXPECT_EQ(construction_error(with_pad), "");
  // A drift drifts only the twin's board estimate, which the firmware does not read.
  Scenario drift = standing(1.0,
                            "gamepad: {events: [{t: 0.1, tap: start}]}\ndisturbances:\n  - imu_fault: {t: 0.5, mode: "
                            "drift, roll_rate_dps: 1}\n");
  const std::string msg = construction_error(drift, /*firmware_in_loop=*/true);
  EXPECT_EQ(msg.rfind(std::string(kPath) + ":9: key 'disturbances[0].imu_fault': an IMU drift fault drifts", 0), 0u)
      << msg;
  EXPECT_EQ(construction_error(drift), "");
}

}  // namespace
}  // namespace hyperdog::sim
