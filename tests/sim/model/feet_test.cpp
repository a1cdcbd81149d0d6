// The feet rules (sim/model/feet.*) on fixtures laid out like a third-party quadruped (the
// Unitree A1's: an imu_link leaf with a small box, a shoulder cylinder leaf per leg, sphere
// feet behind fixed joints), each rule in turn, and on the HyperDog file: its <twin> paws, the
// same links in the same order as every leaf link with collision geometry (the rule before
// there were named feet, which the telemetry columns of the bundled scenarios follow).

#include "sim/model/feet.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "sim/model/loaded_model.hpp"
#include "sim/model/model_error.hpp"

namespace hyperdog::sim {
namespace {

// How a fixture's legs end.
struct Layout {
  std::string foot = "foot";                                 // the foot link's suffix: FR_<foot>
  std::string foot_geometry = R"(<sphere radius="0.02"/>)";  // its collision
  bool tip_frame = false;                                    // a collision-free frame below each foot
  std::string shoulder_geometry = R"(<cylinder radius="0.04" length="0.03"/>)";
};

constexpr char kInertial[] =
    R"(<inertial><mass value="0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>)";

// An A1-like quadruped: base with an imu_link leaf (box), per leg hip -> thigh -> calf -> foot
// (fixed), and a thigh_shoulder leaf (fixed, collision only) on the hip.
std::string quadruped(const Layout& lay) {
  std::string x = R"(<robot name="quad"><link name="base">)" + std::string(kInertial) +
                  R"(<collision><geometry><box size="0.3 0.2 0.1"/></geometry></collision></link>
  <joint name="imu_joint" type="fixed"><parent link="base"/><child link="imu_link"/></joint>
  <link name="imu_link">)" +
                  kInertial +
                  R"(<collision><geometry><box size="0.001 0.001 0.001"/></geometry></collision></link>
)";
  for (const char* leg : {"FR", "FL", "RR", "RL"}) {
    const std::string L = leg;
    auto revolute = [&](const std::string& name, const std::string& parent, const std::string& child) {
      return "<joint name=\"" + L + "_" + name + "\" type=\"revolute\"><parent link=\"" + parent +
             "\"/><child link=\"" + child +
             "\"/><origin xyz=\"0 0 -0.1\"/><axis xyz=\"0 1 0\"/><limit lower=\"-3\" upper=\"3\" effort=\"10\" "
             "velocity=\"10\"/></joint>\n";
    };
    auto link = [&](const std::string& name, const std::string& geometry) {
      return "<link name=\"" + name + "\">" + kInertial +
             (geometry.empty() ? "" : "<collision><geometry>" + geometry + "</geometry></collision>") + "</link>\n";
    };
    x += revolute("hip_joint", "base", L + "_hip") + link(L + "_hip", R"(<cylinder radius="0.04" length="0.04"/>)");
    x += "<joint name=\"" + L + "_thigh_shoulder_joint\" type=\"fixed\"><parent link=\"" + L +
         "_hip\"/><child link=\"" + L + "_thigh_shoulder\"/></joint>\n<link name=\"" + L +
         "_thigh_shoulder\"><collision><geometry>" + lay.shoulder_geometry + "</geometry></collision></link>\n";
    x += revolute("thigh_joint", L + "_hip", L + "_thigh") + link(L + "_thigh", R"(<box size="0.2 0.02 0.03"/>)");
    x += revolute("calf_joint", L + "_thigh", L + "_calf") + link(L + "_calf", R"(<box size="0.2 0.016 0.016"/>)");
    x += "<joint name=\"" + L + "_foot_fixed\" type=\"fixed\"><parent link=\"" + L + "_calf\"/><child link=\"" + L +
         "_" + lay.foot + "\"/><origin xyz=\"0 0 -0.2\"/></joint>\n" + link(L + "_" + lay.foot, lay.foot_geometry);
    if (lay.tip_frame)
      x += "<joint name=\"" + L + "_tip_joint\" type=\"fixed\"><parent link=\"" + L + "_" + lay.foot +
           "\"/><child link=\"" + L + "_tip\"/></joint>\n<link name=\"" + L + "_tip\"/>\n";
  }
  return x + "</robot>\n";
}

std::vector<std::string> names(const ModelSpec& m, const std::vector<int>& links) {
  std::vector<std::string> out;
  for (int l : links) out.push_back(m.links[static_cast<size_t>(l)].name);
  return out;
}

const std::vector<std::string> kFeet = {"FR_foot", "FL_foot", "RR_foot", "RL_foot"};

TEST(Feet, AQuadrupedLikeTheA1StandsOnItsFeetNotItsImuOrShoulders) {
  const ModelSpec m = parse_urdf(quadruped({}), "quad.urdf");
  // The rule before named feet: every leaf with collision geometry, nine links.
  EXPECT_EQ(names(m, collision_end_links(m)),
            (std::vector<std::string>{"imu_link", "FR_thigh_shoulder", "FR_foot", "FL_thigh_shoulder", "FL_foot",
                                      "RR_thigh_shoulder", "RR_foot", "RL_thigh_shoulder", "RL_foot"}));
  const Feet f = default_feet(m, nullptr);
  EXPECT_EQ(f.rule, FeetRule::kFootNames);
  EXPECT_EQ(names(m, f.links), kFeet);
}

TEST(Feet, NamesMatchInAnyCaseAndPawCountsToo) {
  Layout upper;
  upper.foot = "FOOT";
  ModelSpec m = parse_urdf(quadruped(upper), "quad.urdf");
  EXPECT_EQ(default_feet(m, nullptr).rule, FeetRule::kFootNames);
  EXPECT_EQ(names(m, default_feet(m, nullptr).links),
            (std::vector<std::string>{"FR_FOOT", "FL_FOOT", "RR_FOOT", "RL_FOOT"}));
  Layout paw;
  paw.foot = "Paw";
  paw.foot_geometry = R"(<box size="0.02 0.02 0.02"/>)";  // the name rule does not look at shapes
  m = parse_urdf(quadruped(paw), "quad.urdf");
  EXPECT_EQ(default_feet(m, nullptr).rule, FeetRule::kFootNames);
  EXPECT_EQ(default_feet(m, nullptr).links.size(), 4u);
}

TEST(Feet, WithoutFootNamesTheSphereEndsAreTheFeet) {
  Layout toe;
  toe.foot = "toe";
  const ModelSpec m = parse_urdf(quadruped(toe), "quad.urdf");
  const Feet f = default_feet(m, nullptr);
  EXPECT_EQ(f.rule, FeetRule::kSphereEnds);
  EXPECT_EQ(names(m, f.links), (std::vector<std::string>{"FR_toe", "FL_toe", "RR_toe", "RL_toe"}));
}

TEST(Feet, ASphereShoulderIsNoFootWhenTheFeetAreNamed) {
  Layout round;
  round.shoulder_geometry = R"(<sphere radius="0.03"/>)";
  const ModelSpec m = parse_urdf(quadruped(round), "quad.urdf");
  EXPECT_EQ(default_feet(m, nullptr).rule, FeetRule::kFootNames);
  EXPECT_EQ(names(m, default_feet(m, nullptr).links), kFeet);
  // Unnamed, the sphere rule takes the shoulders too: eight links, which is why names come first.
  round.foot = "toe";
  const ModelSpec unnamed = parse_urdf(quadruped(round), "quad.urdf");
  EXPECT_EQ(default_feet(unnamed, nullptr).rule, FeetRule::kSphereEnds);
  EXPECT_EQ(default_feet(unnamed, nullptr).links.size(), 8u);
}

TEST(Feet, NeitherNamesNorSpheresLeavesEveryEndLink) {
  Layout boxes;
  boxes.foot = "toe";
  boxes.foot_geometry = R"(<box size="0.02 0.02 0.02"/>)";
  const ModelSpec m = parse_urdf(quadruped(boxes), "quad.urdf");
  const Feet f = default_feet(m, nullptr);
  EXPECT_EQ(f.rule, FeetRule::kCollisionEnds);
  EXPECT_EQ(f.links, collision_end_links(m));
  EXPECT_EQ(f.links.size(), 9u);
  EXPECT_NE(std::string(describe(f.rule)).find("model: feet:"), std::string::npos) << "says how to name them";
}

TEST(Feet, ACollisionFreeFrameBelowAFootLeavesItAnEndLink) {
  Layout tipped;
  tipped.tip_frame = true;
  const ModelSpec m = parse_urdf(quadruped(tipped), "quad.urdf");
  EXPECT_FALSE(m.links[static_cast<size_t>(m.find_link("FR_foot"))].child_joints.empty()) << "not a leaf";
  EXPECT_EQ(names(m, default_feet(m, nullptr).links), kFeet);
  // Collision geometry below a link does: the calf is not an end link.
  const std::vector<int> ends = collision_end_links(m);
  EXPECT_EQ(std::count(ends.begin(), ends.end(), m.find_link("FR_calf")), 0);
}

TEST(Feet, TheHyperdogStandsOnItsTwinPawsTheLeavesWithCollisionInLinkOrder) {
  const LoadedModel file = load_model(HYPERDOG_MODEL);
  const ModelSpec& m = file.spec;
  const Feet f = default_feet(m, &*file.twin);
  EXPECT_EQ(f.rule, FeetRule::kTwinPaws);
  EXPECT_EQ(names(m, f.links), (std::vector<std::string>{"FR_paw_link", "FL_paw_link", "BR_paw_link", "BL_paw_link"}));
  // The same list as every leaf link with collision geometry.
  std::vector<int> leaves;
  for (size_t l = 0; l < m.links.size(); ++l)
    if (m.links[l].child_joints.empty() && !m.links[l].collisions.empty()) leaves.push_back(static_cast<int>(l));
  EXPECT_EQ(f.links, leaves);
  // Without the twin the name rule finds the same paws.
  EXPECT_EQ(default_feet(m, nullptr).rule, FeetRule::kFootNames);
  EXPECT_EQ(default_feet(m, nullptr).links, leaves);
}

TEST(Feet, ATwinPawOnAJointTheUrdfLacksIsAModelError) {
  const LoadedModel file = load_model(HYPERDOG_MODEL);
  TwinSpec twin = *file.twin;
  twin.paws[1].joint = "XX_paw_joint";
  try {
    default_feet(file.spec, &twin);
    ADD_FAILURE() << "no ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'XX_paw_joint' is not in the URDF"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(twin.paws[1].source.prefix()), std::string::npos) << e.what();
  }
}

TEST(Feet, AFootMustBeALinkWithCollisionGeometry) {
  std::string xml = quadruped({});
  xml.insert(
      xml.rfind("</robot>"),
      R"(<joint name="cam_joint" type="fixed"><parent link="base"/><child link="camera"/></joint><link name="camera"/>)");
  const ModelSpec m = parse_urdf(xml, "quad.urdf");
  EXPECT_EQ(foot_problem(m, "FR_foot"), "");
  EXPECT_EQ(foot_problem(m, "imu_link"), "") << "a wrong choice, but a possible one";
  EXPECT_EQ(foot_problem(m, "FR_fot"), "is not a link of model 'quad'");
  EXPECT_EQ(foot_problem(m, "camera"), "has no collision geometry: a foot is what touches the ground");
}

}  // namespace
}  // namespace hyperdog::sim
