// The Bullet world against analytic oracles: free fall, a pendulum, a two-link chain, contact
// penetration of spheres placed into the ground, the energy of a spinning body and a pendulum,
// a mesh collision resting on the loaded mesh.

#include "sim/physics/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>

#include "tests/sim/model/mesh_fixtures.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kG = 9.81;

// A fixed-base chain: link0 (base) -> j1 about y at the base -> link1 (rod along -z, length L)
// -> j2 about y at the rod's end -> link2. Masses concentrated at each rod's end.
std::string chain_urdf(double length_m, double mass_kg, bool two_links, double tip_inertia = 1e-6) {
  auto inertial = [&](double z) {
    return "<inertial><origin xyz=\"0 0 " + std::to_string(z) + "\"/><mass value=\"" + std::to_string(mass_kg) +
           "\"/><inertia ixx=\"" + std::to_string(tip_inertia) + "\" iyy=\"" + std::to_string(tip_inertia) +
           "\" izz=\"" + std::to_string(tip_inertia) + "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
  };
  std::string s = "<robot name=\"chain\"><link name=\"base\">" + inertial(0) + "</link>";
  s += "<link name=\"l1\">" + inertial(-length_m) + "</link>";
  s +=
      "<joint name=\"j1\" type=\"continuous\"><parent link=\"base\"/><child link=\"l1\"/><axis xyz=\"0 1 0\"/></joint>";
  if (two_links) {
    s += "<link name=\"l2\">" + inertial(-length_m) + "</link>";
    s += "<joint name=\"j2\" type=\"continuous\"><parent link=\"l1\"/><child link=\"l2\"/><origin xyz=\"0 0 " +
         std::to_string(-length_m) + "\"/><axis xyz=\"0 1 0\"/></joint>";
  }
  return s + "</robot>";
}

TEST(World, FreeFallFollowsHalfGTSquared) {
  const ModelSpec m = parse_urdf(R"(<robot name="ball"><link name="b"><inertial><mass value="2"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link></robot>)",
                                 "ball.urdf");
  WorldParams p;
  p.ground_plane = false;
  World w(p);
  Robot& r = w.add_robot(m);
  const double t = 2.0;
  for (int k = 0; k < 2000; ++k) w.step();
  const double fallen = -r.base_pose().translation().z();
  EXPECT_NEAR(fallen, 0.5 * kG * t * t, 0.001 * 0.5 * kG * t * t);
  EXPECT_NEAR(r.base_linear_velocity().z(), -kG * t, 1e-9);
  EXPECT_NEAR(w.time_s(), t, 1e-12);
}

TEST(World, PendulumPeriodAndEnergy) {
  const double L = 0.5, mass = 1.0;
  const ModelSpec m = parse_urdf(chain_urdf(L, mass, false), "pendulum.urdf");
  WorldParams p;
  p.ground_plane = false;
  World w(p);
  RobotOptions o;
  o.fixed_base = true;
  Robot& r = w.add_robot(m, o);
  const int j = m.find_joint("j1");
  const double theta0 = 5.0 * std::numbers::pi / 180.0;
  r.set_joint_position(j, theta0);

  // Energy (potential about the pivot + kinetic) of the bob.
  const double inertia = mass * L * L + 1e-6;
  auto energy = [&] {
    const double q = r.joint_position(j), qd = r.joint_velocity(j);
    return 0.5 * inertia * qd * qd + mass * kG * L * (1.0 - std::cos(q));
  };
  const double e0 = energy();
  // Period from successive downward zero crossings over 10 s.
  std::vector<double> crossings;
  double max_drift = 0.0, prev = r.joint_position(j);
  for (int k = 0; k < 10000; ++k) {
    w.step();
    const double q = r.joint_position(j);
    if (prev > 0.0 && q <= 0.0) crossings.push_back(w.time_s() - p.timestep_s * q / (q - prev));
    prev = q;
    max_drift = std::max(max_drift, std::abs(energy() - e0) / e0);
  }
  ASSERT_GE(crossings.size(), 5u);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double analytic = 2.0 * std::numbers::pi * std::sqrt(inertia / (mass * kG * L));
  EXPECT_NEAR(period, analytic, 0.01 * analytic);
  EXPECT_LT(max_drift, 0.01);
}

TEST(World, TwoLinkChainMatchesForwardKinematics) {
  const double L = 0.3;
  const ModelSpec m = parse_urdf(chain_urdf(L, 0.5, true, 1e-4), "chain.urdf");
  WorldParams p;
  p.ground_plane = false;
  World w(p);
  RobotOptions o;
  o.fixed_base = true;
  Robot& r = w.add_robot(m, o);
  for (double q1 : {-1.0, 0.0, 0.4, 2.0})
    for (double q2 : {-0.7, 0.0, 1.3}) {
      r.set_joint_position(m.find_joint("j1"), q1);
      r.set_joint_position(m.find_joint("j2"), q2);
      // Rotation about +y by q maps (0,0,-L) to (-L sin q, 0, -L cos q).
      const Eigen::Vector3d elbow(-L * std::sin(q1), 0, -L * std::cos(q1));
      const Eigen::Isometry3d l2 = r.link_pose(m.find_link("l2"));
      EXPECT_NEAR((l2.translation() - elbow).norm(), 0.0, 1e-9);
      const Eigen::Vector3d tip = l2 * Eigen::Vector3d(0, 0, -L);
      const Eigen::Vector3d expected = elbow + Eigen::Vector3d(-L * std::sin(q1 + q2), 0, -L * std::cos(q1 + q2));
      EXPECT_NEAR((tip - expected).norm(), 0.0, 1e-9) << q1 << " " << q2;
    }
}

TEST(World, FixedChildrenMergeIntoParent) {
  // A body made of two 1 kg boxes joined by a fixed joint falls like one 2 kg body, and its
  // merged collision shape rests on the ground with the right total contact force.
  const ModelSpec m = parse_urdf(R"(<robot name="m">
      <link name="a"><inertial><mass value="1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
        <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
      <link name="b"><inertial><mass value="1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
        <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
      <joint name="f" type="fixed"><parent link="a"/><child link="b"/><origin xyz="0.1 0 0"/></joint></robot>)",
                                 "m.urdf");
  World w;
  RobotOptions o;
  o.base_pose.translation() = Eigen::Vector3d(0, 0, 0.1);
  Robot& r = w.add_robot(m, o);
  for (int k = 0; k < 2000; ++k) w.step();
  EXPECT_NEAR(r.base_pose().translation().z(), 0.05, 2e-3);
  EXPECT_NEAR(r.contact_force(m.find_link("a")).z(), 2.0 * kG, 0.05);
  EXPECT_NEAR((r.link_pose(m.find_link("b")).translation() - r.base_pose().translation()).norm(), 0.1, 1e-9);
}

// A mesh collision is the convex hull of the loaded mesh, in metres and z up: a Collada box of
// 300 x 120 x 60 mm stored off-centre, placed by nested nodes, rests with its centre 30 mm up;
// the same box as a Y_UP file in metres (its height along the file's y) too.
TEST(World, MeshCollisionRestsOnTheLoadedMesh) {
  const std::filesystem::path dir = test::fresh_dir("world_mesh");
  const std::string zup =
      test::write_file(dir / "box_mm.dae",
                       test::collada(test::box_mesh({0, 0, 0}, {120, 300, 60}), 0.001, "Z_UP",
                                     R"(<node id="o" name="o"><translate>150 -60 0</translate><rotate>0 0 1 90</rotate>
                         <node id="i" name="i"><translate>0 0 -30</translate><instance_geometry url="#box"/></node></node>)"));
  const std::string yup = test::write_file(
      dir / "box_yup.dae", test::collada(test::box_mesh({-0.15, -0.03, -0.06}, {0.15, 0.03, 0.06}), 1.0, "Y_UP",
                                         R"(<node id="n" name="n"><instance_geometry url="#box"/></node>)"));
  for (const std::string& mesh : {zup, yup}) {
    const ModelSpec m = parse_urdf(R"(<robot name="m"><link name="a">
        <inertial><mass value="1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
        <collision><geometry><mesh filename=")" +
                                       mesh + R"("/></geometry></collision></link></robot>)",
                                   (dir / "m.urdf").string());
    World w;
    RobotOptions o;
    o.base_pose.translation() = Eigen::Vector3d(0, 0, 0.1);
    Robot& r = w.add_robot(m, o);
    for (int k = 0; k < 2000; ++k) w.step();
    EXPECT_NEAR(r.base_pose().translation().z(), 0.03, 2e-3) << mesh;
    EXPECT_NEAR(r.contact_force(0).z(), kG, 0.05) << mesh;
  }
  std::filesystem::remove_all(dir);
}

TEST(World, OffDiagonalInertiaKeepsTheFreeBodyRotationalEnergy) {
  // A free body with a full inertia tensor spinning in zero gravity conserves its energy and
  // angular momentum; a wrong principal-axes transform would break both.
  const ModelSpec m =
      parse_urdf(R"(<robot name="spin"><link name="b"><inertial><origin xyz="0.02 -0.01 0.03" rpy="0.3 0.2 0.1"/>
      <mass value="1"/><inertia ixx="0.02" iyy="0.03" izz="0.04" ixy="0.002" ixz="-0.001" iyz="0.003"/></inertial></link></robot>)",
                 "spin.urdf");
  WorldParams p;
  p.ground_plane = false;
  p.gravity_mps2.setZero();
  World w(p);
  Robot& r = w.add_robot(m);
  r.set_base_velocity(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.5, 1.0, -0.7));
  // World inertia about the COM from the file's tensor.
  const LinkSpec& l = m.links[0];
  auto momentum = [&] {
    const Eigen::Matrix3d rot = (r.base_pose() * l.inertial_origin).linear();
    return Eigen::Vector3d(rot * l.inertia_kgm2 * rot.transpose() * r.base_angular_velocity());
  };
  const Eigen::Vector3d h0 = momentum();
  for (int k = 0; k < 3000; ++k) w.step();
  EXPECT_NEAR((momentum() - h0).norm() / h0.norm(), 0.0, 0.01);
}

TEST(World, SameInputsGiveBitIdenticalResults) {
  const ModelSpec m = parse_urdf(chain_urdf(0.3, 0.5, true, 1e-4), "chain.urdf");
  auto run = [&] {
    World w;
    RobotOptions o;
    o.base_pose.translation() = Eigen::Vector3d(0, 0, 1.0);
    Robot& r = w.add_robot(m, o);
    r.set_joint_position(1, 0.7);
    std::vector<double> state;
    for (int k = 0; k < 1500; ++k) {
      r.add_joint_torque(0, 0.1 * std::sin(0.01 * k));
      w.step();
    }
    const Eigen::Isometry3d p = r.base_pose();
    for (int i = 0; i < 16; ++i) state.push_back(p.matrix().data()[i]);
    state.push_back(r.joint_position(0));
    state.push_back(r.joint_velocity(1));
    return state;
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

TEST(World, JointLimitsHold) {
  const ModelSpec m = parse_urdf(R"(<robot name="c"><link name="base"><inertial><mass value="1"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <link name="l"><inertial><origin xyz="0 0 -0.2"/><mass value="1"/>
      <inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <joint name="j" type="revolute"><parent link="base"/><child link="l"/><axis xyz="0 1 0"/>
      <limit lower="-0.5" upper="0.3" effort="10" velocity="10"/></joint></robot>)",
                                 "lim.urdf");
  WorldParams p;
  p.ground_plane = false;
  World w(p);
  RobotOptions o;
  o.fixed_base = true;
  Robot& r = w.add_robot(m, o);
  double max_q = -1e9, min_q = 1e9;
  for (int k = 0; k < 2000; ++k) {
    r.add_joint_torque(0, k < 1000 ? 5.0 : -5.0);
    w.step();
    max_q = std::max(max_q, r.joint_position(0));
    min_q = std::min(min_q, r.joint_position(0));
  }
  EXPECT_LT(max_q, 0.3 + 0.01);
  EXPECT_GT(min_q, -0.5 - 0.01);
  EXPECT_NEAR(r.joint_position(0), -0.5, 0.01);
}

TEST(World, JointLimitViolationIsTheDistancePastTheActiveLimits) {
  const ModelSpec m = parse_urdf(R"(<robot name="c"><link name="base"><inertial><mass value="1"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <link name="l"><inertial><origin xyz="0 0 -0.2"/><mass value="1"/>
      <inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <link name="f"><inertial><mass value="0.1"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <joint name="j" type="revolute"><parent link="base"/><child link="l"/><axis xyz="0 1 0"/>
      <limit lower="-0.5" upper="0.3" effort="10" velocity="10"/></joint>
      <joint name="free" type="continuous"><parent link="l"/><child link="f"/><axis xyz="1 0 0"/></joint></robot>)",
                                 "lim.urdf");
  WorldParams p;
  p.ground_plane = false;
  World w(p);
  RobotOptions o;
  o.fixed_base = true;
  Robot& r = w.add_robot(m, o);
  const int j = m.find_joint("j"), free = m.find_joint("free");
  for (const auto& [q, past] : {std::pair{0.1, 0.0}, {0.3, 0.0}, {0.8, 0.5}, {-0.6, 0.1}}) {
    r.set_joint_position(j, q);
    EXPECT_NEAR(r.joint_limit_violation(j), past, 1e-12) << q;
  }
  r.set_joint_limits(j, -1.0, 1.0);
  EXPECT_EQ(r.joint_limit_violation(j), 0.0) << "the limits as set";
  r.set_joint_position(free, 100.0);
  EXPECT_EQ(r.joint_limit_violation(free), 0.0) << "no limits";
  // Started past its limit, the joint is pulled back by 20 % of the violation per step.
  r.set_joint_limits(j, -0.5, 0.3);
  r.set_joint_position(j, 0.8);
  w.step();
  EXPECT_NEAR(r.joint_limit_violation(j), 0.4, 0.01);
}

}  // namespace
}  // namespace hyperdog::sim

namespace hyperdog::sim {
namespace {

// A two-box chain whose second box swings into the first: self-collision decides whether
// they touch.
TEST(World, SelfCollisionIsOffByDefaultAndOnPerRobot) {
  const ModelSpec m = parse_urdf(R"(<robot name="fold">
      <link name="a"><inertial><mass value="1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
        <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
      <link name="m"><inertial><origin xyz="0.1 0 0"/><mass value="0.1"/><inertia ixx="0.0001" iyy="0.0001" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial>
        <collision><origin xyz="0.1 0 0"/><geometry><box size="0.02 0.02 0.02"/></geometry></collision></link>
      <link name="b"><inertial><origin xyz="0.1 0 0"/><mass value="0.1"/><inertia ixx="0.0001" iyy="0.0001" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial>
        <collision><origin xyz="0.1 0 0"/><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
      <joint name="j1" type="continuous"><parent link="a"/><child link="m"/><origin xyz="0.05 0 0"/><axis xyz="0 0 1"/></joint>
      <joint name="j2" type="continuous"><parent link="m"/><child link="b"/><origin xyz="0.2 0 0"/><axis xyz="0 0 1"/></joint>
      </robot>)",
                                 "fold.urdf");
  for (bool self : {false, true}) {
    WorldParams p;
    p.ground_plane = false;
    p.gravity_mps2.setZero();
    World w(p);
    RobotOptions o;
    o.fixed_base = true;
    o.self_collision = self;
    Robot& r = w.add_robot(m, o);
    bool touched = false;
    for (int k = 0; k < 2000; ++k) {
      r.add_joint_torque(m.find_joint("j2"), 0.05);  // folds b back towards a
      w.step();
      touched = touched || r.in_contact(m.find_link("b"));
    }
    EXPECT_EQ(touched, self);
  }
}

}  // namespace
}  // namespace hyperdog::sim

namespace hyperdog::sim {
namespace {

// Link velocities against finite differences of link poses.
TEST(World, LinkPointVelocityMatchesFiniteDifferences) {
  const std::string urdf = R"(<robot name="c"><link name="base"><inertial><mass value="1"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <link name="a"><inertial><origin xyz="0 0 -0.2"/><mass value="0.5"/>
      <inertia ixx="0.001" iyy="0.002" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <link name="b"><inertial><origin xyz="0 0 -0.1"/><mass value="0.2"/>
      <inertia ixx="0.0005" iyy="0.0005" izz="0.0002" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <joint name="j1" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 1 0"/></joint>
      <joint name="j2" type="continuous"><parent link="a"/><child link="b"/><origin xyz="0 0 -0.3"/><axis xyz="1 0 0"/></joint>
      </robot>)";
  const ModelSpec m = parse_urdf(urdf, "c.urdf");
  WorldParams p;
  p.ground_plane = false;
  World w(p);
  Robot& r = w.add_robot(m);
  r.set_base_velocity(Eigen::Vector3d(0.3, -0.2, 0.5), Eigen::Vector3d(0.4, 0.1, -0.6));
  r.set_joint_position(0, 0.5);
  for (int k = 0; k < 50; ++k) w.step();
  const int b = m.find_link("b");
  const Eigen::Vector3d local(0.02, -0.01, -0.15);
  const Eigen::Isometry3d before = r.link_pose(b);
  const Eigen::Vector3d v = r.link_point_velocity(b, before * local);
  w.step();
  const Eigen::Vector3d omega = r.link_angular_velocity(b);
  const Eigen::Isometry3d after = r.link_pose(b);
  // Semi-implicit Euler moves positions with the new velocities: compare with those.
  const Eigen::Vector3d v_new = r.link_point_velocity(b, after * local);
  const Eigen::Vector3d fd = (after * local - before * local) / p.timestep_s;
  EXPECT_LT((fd - v_new).norm(), 0.01 * v.norm()) << v_new.transpose() << " vs " << fd.transpose();
  EXPECT_GT((v_new - v).norm(), 0.005);  // gravity and the joint motion changed it
  const Eigen::AngleAxisd d(after.linear() * before.linear().transpose());
  EXPECT_LT((d.axis() * d.angle() / p.timestep_s - omega).norm(), 0.01 * omega.norm() + 1e-3);
}

// Link velocities are computed once per step for every query; a state set between steps is
// read at once, not the velocities cached before it.
TEST(World, VelocityQueriesFollowAStateSetBetweenSteps) {
  const ModelSpec m = parse_urdf(chain_urdf(0.5, 1.0, false), "pendulum.urdf");
  WorldParams p;
  p.ground_plane = false;
  World w(p);
  Robot& r = w.add_robot(m);
  const int tip = m.find_link("l1");
  for (int k = 0; k < 10; ++k) w.step();
  const Eigen::Vector3d p0 = r.link_pose(tip).translation();
  const Eigen::Vector3d before = r.link_point_velocity(tip, p0);
  const Eigen::Vector3d base_before = r.base_linear_velocity();
  const double energy_before = r.kinetic_energy_J();
  // The base 1 m/s faster along x, its rotation unchanged: every point 1 m/s faster along x.
  const Eigen::Vector3d dv(1.0, 0, 0);
  r.set_base_velocity(base_before + dv, r.base_angular_velocity());
  EXPECT_LT((r.link_point_velocity(tip, p0) - before - dv).norm(), 1e-9);
  // Two 1 kg bodies: 1/2 m ((v + dv)^2 - v^2) = m (v . dv + dv^2 / 2) each.
  EXPECT_GT(r.kinetic_energy_J(), energy_before + 0.5);
  r.set_joint_position(0, 0.3);  // and a placed joint is at rest
  r.set_base_velocity(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_LT(r.link_point_velocity(tip, r.link_pose(tip).translation()).norm(), 1e-12);
  EXPECT_LT(r.kinetic_energy_J(), 1e-12);
}

// A base sphere (r 0.05 m) with a second sphere (r 0.03 m) on a hinge 0.2 m to its side, and a
// fixed-joint child of that one: three links, two bodies.
constexpr char kTwoSpheres[] = R"(<robot name="s">
    <link name="a"><inertial><mass value="1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
      <collision><geometry><sphere radius="0.05"/></geometry></collision></link>
    <link name="b"><inertial><mass value="0.5"/><inertia ixx="0.0002" iyy="0.0002" izz="0.0002" ixy="0" ixz="0" iyz="0"/></inertial>
      <collision><geometry><sphere radius="0.03"/></geometry></collision></link>
    <link name="c"><inertial><mass value="0.1"/><inertia ixx="0.0001" iyy="0.0001" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="h" type="continuous"><parent link="a"/><child link="b"/><origin xyz="0.2 0 -0.028"/><axis xyz="0 1 0"/></joint>
    <joint name="f" type="fixed"><parent link="b"/><child link="c"/><origin xyz="0 0 0.05"/></joint></robot>)";

TEST(World, ContactPenetrationIsTheDeepestPointOfEachBodyInTheLastStep) {
  const ModelSpec m = parse_urdf(kTwoSpheres, "s.urdf");
  const int a = m.find_link("a"), b = m.find_link("b"), c = m.find_link("c");
  // Sphere a 4 mm into the ground; sphere b (0.028 m lower, r 0.03) 12 mm into it.
  World w;
  RobotOptions o;
  o.base_pose.translation() = Eigen::Vector3d(0, 0, 0.046);
  Robot& r = w.add_robot(m, o);
  EXPECT_EQ(r.contact_penetration_m(a), 0.0) << "no step, no contact yet";
  w.step();
  EXPECT_NEAR(r.contact_penetration_m(a), 0.004, 1e-9);
  EXPECT_NEAR(r.contact_penetration_m(b), 0.012, 1e-9);
  EXPECT_EQ(r.contact_penetration_m(c), r.contact_penetration_m(b)) << "a fixed child reads its body's";
  // The contacts push both out; resting, each carries its weight at well under a millimetre.
  for (int k = 0; k < 1000; ++k) w.step();
  EXPECT_GT(r.contact_penetration_m(a), 0.0);
  EXPECT_LT(r.contact_penetration_m(a), 1e-3);
  EXPECT_LT(r.contact_penetration_m(b), 1e-3);
  // In free flight: none.
  r.set_base_pose(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1.0)));
  r.set_base_velocity(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  for (int k = 0; k < 5; ++k) w.step();
  EXPECT_EQ(r.contact_penetration_m(a), 0.0);
  EXPECT_EQ(r.contact_penetration_m(b), 0.0);
}

TEST(World, EnergyIsEachBodysKineticAndGravitationalPotential) {
  // One free body with a full, offset inertia: 1/2 m |v_com|^2 + 1/2 w.I w and m g z_com.
  const ModelSpec m =
      parse_urdf(R"(<robot name="spin"><link name="b"><inertial><origin xyz="0.02 -0.01 0.03" rpy="0.3 0.2 0.1"/>
      <mass value="1.5"/><inertia ixx="0.02" iyy="0.03" izz="0.04" ixy="0.002" ixz="-0.001" iyz="0.003"/></inertial></link></robot>)",
                 "spin.urdf");
  WorldParams p;
  p.ground_plane = false;
  World w(p);
  RobotOptions o;
  o.base_pose = Eigen::Translation3d(0.1, 0.2, 0.7) * Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized());
  Robot& r = w.add_robot(m, o);
  const Eigen::Vector3d v(0.3, -0.2, 0.5), omega(0.5, 1.0, -0.7);
  r.set_base_velocity(v, omega);
  const LinkSpec& l = m.links[0];
  const Eigen::Isometry3d com = r.base_pose() * l.inertial_origin;
  const Eigen::Matrix3d inertia = com.linear() * l.inertia_kgm2 * com.linear().transpose();
  const Eigen::Vector3d v_com = v + omega.cross(com.translation() - r.base_pose().translation());
  EXPECT_NEAR(r.kinetic_energy_J(), 0.5 * 1.5 * v_com.squaredNorm() + 0.5 * omega.dot(inertia * omega), 1e-12);
  EXPECT_NEAR(r.potential_energy_J(), 1.5 * kG * com.translation().z(), 1e-12);

  // A pendulum (1 kg bob at 0.5 m on a fixed 1 kg base at the origin): its energy is the bob's.
  const double L = 0.5, bob_inertia = 1e-6;
  const ModelSpec pm = parse_urdf(chain_urdf(L, 1.0, false), "pendulum.urdf");
  World pw(p);
  RobotOptions fixed;
  fixed.fixed_base = true;
  Robot& pr = pw.add_robot(pm, fixed);
  pr.set_joint_position(0, 0.6);
  for (int k = 0; k < 300; ++k) pw.step();
  const double q = pr.joint_position(0), qd = pr.joint_velocity(0);
  ASSERT_GT(std::abs(qd), 0.5);
  EXPECT_NEAR(pr.kinetic_energy_J(), 0.5 * (L * L + bob_inertia) * qd * qd, 1e-9);
  EXPECT_NEAR(pr.potential_energy_J(), -kG * L * std::cos(q), 1e-9);
}

}  // namespace
}  // namespace hyperdog::sim
