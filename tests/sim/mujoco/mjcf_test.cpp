// The MJCF of the model file (sim/mujoco/mjcf.*): it loads in MuJoCo, has the URDF's masses,
// inertias and joints, and the MuJoCo robot with its servo equivalent stands and trots as the
// twin does (the drive of sim/app/mujoco_drive.*); with the servo gains off it falls.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <string>

#include "sim/app/bench_workloads.hpp"
#include "sim/app/mujoco_drive.hpp"
#include "sim/mujoco/mjcf.hpp"
#include "sim/mujoco/mujoco_robot.hpp"

namespace hyperdog::sim {
namespace {

const LoadedModel& hyperdog() {
  static const LoadedModel m = load_model(HYPERDOG_MODEL);
  return m;
}

const BenchWorkload& workload(const std::string& key) {
  static const std::vector<BenchWorkload> w = bench_workloads(hyperdog(), HYPERDOG_MODEL, {});
  for (const BenchWorkload& wl : w)
    if (wl.key == key) return wl;
  throw std::invalid_argument(key);
}

// Base height and forward travel after `seconds` of a workload on MuJoCo.
struct Outcome {
  double z_m = 0, x_m = 0;
};
Outcome run_on_mujoco(const std::string& key, double seconds, const MjcfOptions& options = {}) {
  const BenchWorkload& wl = workload(key);
  const ScenarioSim start(wl.scenario, hyperdog());
  MujocoRobot robot(write_mjcf(hyperdog(), options).xml, hyperdog());
  MujocoDrive drive(start, robot);
  const double x0 = robot.base_pose().translation().x();
  for (int k = 0; k < static_cast<int>(seconds * 1000); ++k) {
    if (wl.targets) wl.targets(robot.time_s(), drive.hold_target());
    drive.step();
  }
  return {robot.base_pose().translation().z(), robot.base_pose().translation().x() - x0};
}

Outcome run_on_twin(const std::string& key, double seconds) {
  ScenarioSim sim(workload(key).scenario, hyperdog());
  const double x0 = sim.robot().base_pose().translation().x();
  for (int k = 0; k < static_cast<int>(seconds * 1000); ++k) sim.step();
  return {sim.robot().base_pose().translation().z(), sim.robot().base_pose().translation().x() - x0};
}

TEST(Mjcf, LoadsInMujocoWithTheUrdfsMassesJointsAndServos) {
  const Mjcf mjcf = write_mjcf(hyperdog());
  MujocoRobot robot(mjcf.xml, hyperdog());
  const mjModel* m = robot.model();
  EXPECT_NEAR(mj_getTotalmass(m), hyperdog().spec.total_mass_kg(), 1e-9);
  int moving = 0;
  for (const JointSpec& j : hyperdog().spec.joints) moving += j.type != JointType::kFixed;
  EXPECT_EQ(moving, 16);
  EXPECT_EQ(mjcf.moving_joints, moving);
  EXPECT_EQ(m->nv, 6 + moving);
  EXPECT_EQ(m->nq, 7 + moving);
  EXPECT_EQ(m->nu, 12);
  EXPECT_TRUE(mjcf.notes.empty());  // every collision shape is a primitive
}

TEST(Mjcf, EveryBodyHasItsLinksCentreOfMassAndPrincipalInertia) {
  MujocoRobot robot(write_mjcf(hyperdog()).xml, hyperdog());
  const mjModel* m = robot.model();
  for (const LinkSpec& l : hyperdog().spec.links) {
    const int b = mj_name2id(m, mjOBJ_BODY, l.name.c_str());
    ASSERT_GE(b, 0) << l.name;
    EXPECT_NEAR(m->body_mass[b], l.mass_kg, 1e-12) << l.name;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(m->body_ipos[3 * b + i], l.inertial_origin.translation()[i], 1e-12);
    // The principal moments: the URDF tensor's eigenvalues, whatever frame MuJoCo chose.
    Eigen::Vector3d urdf = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(l.inertia_kgm2).eigenvalues();
    std::array<double, 3> mj = {m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2]};
    std::sort(mj.begin(), mj.end());
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(mj[i], urdf[i], 1e-12 + 1e-9 * urdf[i]) << l.name;
  }
}

TEST(Mjcf, JointsHaveTheUrdfsAxesLimitsDampingAndThePawSpring) {
  MjcfOptions with_friction_loss;
  with_friction_loss.friction_loss = true;
  MujocoRobot robot(write_mjcf(hyperdog(), with_friction_loss).xml, hyperdog());
  const mjModel* m = robot.model();
  const JointSpec& hip = hyperdog().spec.joints[hyperdog().spec.find_joint("FR_hip_joint")];
  const int h = mj_name2id(m, mjOBJ_JOINT, "FR_hip_joint");
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(m->jnt_axis[3 * h + i], hip.axis[i], 1e-12);
  EXPECT_NEAR(m->jnt_range[2 * h], hip.lower, 1e-12);
  EXPECT_NEAR(m->jnt_range[2 * h + 1], hip.upper, 1e-12);
  EXPECT_NEAR(m->dof_damping[m->jnt_dofadr[h]], hip.damping, 1e-12);
  EXPECT_NEAR(m->dof_frictionloss[m->jnt_dofadr[h]], hip.friction + 0.05, 1e-12);  // + the servo's gear friction
  const int tendon = mj_name2id(m, mjOBJ_TENDON, mjcf_servo_actuator_name("FR_lower_joint").c_str());
  ASSERT_GE(tendon, 0);
  EXPECT_NEAR(m->tendon_frictionloss[tendon], 0.05, 1e-12);
  // By default the friction is the drive's explicit force, none in the MJCF.
  MujocoRobot plain(write_mjcf(hyperdog()).xml, hyperdog());
  for (int d = 0; d < plain.model()->nv; ++d) EXPECT_EQ(plain.model()->dof_frictionloss[d], 0.0);
  // Paw: spring rate and preload from <paw> (148 N at c = 0), limits 0 .. travel.
  const int p = mj_name2id(m, mjOBJ_JOINT, "FR_paw_joint");
  EXPECT_NEAR(m->jnt_stiffness[p], 10000.0, 1e-9);
  EXPECT_NEAR(m->jnt_stiffness[p] * (0.0 - m->qpos_spring[m->jnt_qposadr[p]]), 148.0, 1e-9);
  EXPECT_NEAR(m->jnt_range[2 * p + 1], 0.010, 1e-12);
  // The knee servo turns upper + knee: a fixed tendon of both.
  const int knee = mj_name2id(m, mjOBJ_ACTUATOR, mjcf_servo_actuator_name("FR_lower_joint").c_str());
  ASSERT_GE(knee, 0);
  EXPECT_EQ(m->actuator_trntype[knee], mjTRN_TENDON);
  EXPECT_NEAR(m->actuator_gainprm[knee * mjNGAIN], 7.0 / ((4.0 - 0.3) * kRadPerDeg), 1e-6);
  EXPECT_NEAR(m->actuator_forcerange[2 * knee + 1], 7.0, 1e-12);
}

// The keyframe "start" holds the base pose and the joints in MuJoCo's qpos order.
TEST(Mjcf, StartKeyframeHasTheGivenPose) {
  MjcfOptions o;
  o.base_pose.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
  o.start_joints.assign(hyperdog().spec.joints.size(), 0.0);
  const int knee = hyperdog().spec.find_joint("BL_lower_joint");
  o.start_joints[knee] = 1.5;
  MujocoRobot robot(write_mjcf(hyperdog(), o).xml, hyperdog());
  const mjModel* m = robot.model();
  ASSERT_EQ(m->nkey, 1);
  EXPECT_EQ(m->key_qpos[2], 0.3);
  EXPECT_EQ(m->key_qpos[3], 1.0);
  EXPECT_EQ(m->key_qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "BL_lower_joint")]], 1.5);
  EXPECT_EQ(m->key_qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "BL_upper_joint")]], 0.0);
}

TEST(Mjcf, BadMjcfIsAnErrorWithMujocosMessage) {
  try {
    MujocoRobot robot("<mujoco><worldbody><body><geom type=\"nonsense\"/></body></worldbody></mujoco>", hyperdog());
    FAIL() << "loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("MuJoCo"), std::string::npos) << e.what();
  }
}

// The servo equivalent holds the standing pose for 2 s, at the twin's height within 1 cm.
TEST(MujocoStand, StandsTwoSecondsAtTheTwinsHeight) {
  const Outcome mj = run_on_mujoco("stand", 2.0);
  const Outcome twin = run_on_twin("stand", 2.0);
  EXPECT_GT(mj.z_m, 0.15);
  EXPECT_LT(mj.z_m, 0.30);
  EXPECT_NEAR(mj.z_m, twin.z_m, 0.01);
}

// The check above fails with the servo equivalent switched off: the robot sinks to the floor.
TEST(MujocoStand, FallsWithTheServoGainsOff) {
  MjcfOptions off;
  off.servo_gain_scale = 0.0;
  const Outcome mj = run_on_mujoco("stand", 2.0, off);
  EXPECT_LT(mj.z_m, 0.15) << "the servo gains do not matter";
}

// The shared controller trots the MuJoCo robot forward, as far as the twin within a factor 2.
TEST(MujocoTrot, TrotsForwardUpright) {
  const Outcome mj = run_on_mujoco("trot", 4.0);
  const Outcome twin = run_on_twin("trot", 4.0);
  EXPECT_GT(mj.z_m, 0.15);
  EXPECT_GT(mj.x_m, 0.1);
  EXPECT_GT(mj.x_m, 0.5 * twin.x_m);
  EXPECT_LT(mj.x_m, 2.0 * twin.x_m);
}

}  // namespace
}  // namespace hyperdog::sim
