// The HyperDog model in the Bullet world: its numbers match the spec, and dropped onto its
// paws with the joints held it settles level and does not slide.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/run/runner.hpp"

#ifndef HYPERDOG_MODEL
#error "HYPERDOG_MODEL must name models/hyperdog.urdf"
#endif

namespace hyperdog::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const char* const kLegs[] = {"FR", "FL", "BR", "BL"};

TEST(HyperdogModel, MassesAndRangesMatchTheSpec) {
  const ModelSpec m = load_urdf(HYPERDOG_MODEL);
  EXPECT_NEAR(m.total_mass_kg(), 5.0, 0.05);
  for (const char* leg : kLegs) {
    const std::string l = leg;
    EXPECT_NEAR(m.subtree_mass_kg(m.find_link(l + "_hip_link")), 0.95, 0.0095) << leg;
    const auto range = [&](const std::string& joint) {
      const JointSpec& j = m.joints[m.find_joint(l + joint)];
      return std::pair{j.lower / kDeg, j.upper / kDeg};
    };
    EXPECT_NEAR(range("_hip_joint").first, -90, 1e-4);
    EXPECT_NEAR(range("_hip_joint").second, 90, 1e-4);
    EXPECT_NEAR(range("_upper_joint").first, -70, 1e-4);
    EXPECT_NEAR(range("_upper_joint").second, 170, 1e-4);
    EXPECT_NEAR(range("_lower_joint").first, 30, 1e-4);
    EXPECT_NEAR(range("_lower_joint").second, 130, 1e-4);
    const JointSpec& paw = m.joints[m.find_joint(l + "_paw_joint")];
    EXPECT_EQ(paw.type, JointType::kPrismatic);
    EXPECT_NEAR(paw.upper, 0.010, 1e-9);
    EXPECT_NEAR(m.joints[m.find_joint(l + "_hip_joint")].effort, 7.0, 1e-9);
  }
}

TEST(HyperdogModel, ZeroPosePawsInTheBuiltWorldMatchTheSpec) {
  // The Bullet builder's frames, not the file's: hip axis + (0, ±0.104, -0.300).
  const ModelSpec m = load_urdf(HYPERDOG_MODEL);
  WorldParams p;
  p.ground_plane = false;
  World w(p);
  RobotOptions o;
  o.fixed_base = true;
  Robot& r = w.add_robot(m, o);
  for (const char* leg : kLegs) {
    const std::string l = leg;
    const double f = l[0] == 'F' ? 1.0 : -1.0, s = l[1] == 'L' ? 1.0 : -1.0;
    const Eigen::Vector3d paw = r.link_pose(m.find_link(l + "_paw_link")).translation();
    EXPECT_NEAR((paw - Eigen::Vector3d(f * 0.175, s * (0.066 + 0.104), -0.300)).norm(), 0.0, 1e-9) << leg;
  }
}

// Dropped from 5 cm with the joints held (by the servo models, or by a plain PD when the
// actuator models are off): settles on four paws, level within 1 deg, then moves < 1 mm in 5 s.
class HyperdogStand : public ::testing::TestWithParam<bool> {};

TEST_P(HyperdogStand, SettlesLevelOnFourPawsAndDoesNotSlide) {
  Scenario s = load_scenario(HYPERDOG_SCENARIO_DIR "/stand_hold.yaml");
  s.actuator_models = GetParam();
  const LoadedModel m = load_model(s.model_path);
  ScenarioSim sim(s, m);
  EXPECT_EQ(sim.twin() != nullptr, GetParam());
  Robot& r = sim.robot();
  auto run = [&](double seconds) {
    for (int k = 0; k < static_cast<int>(seconds * 1000); ++k) sim.step();
  };
  // Settle for 2 s after the 5 cm drop.
  run(2.0);
  double total_fz = 0.0;
  for (const char* leg : kLegs) {
    const int paw = m.spec.find_link(std::string(leg) + "_paw_link");
    EXPECT_TRUE(r.in_contact(paw)) << leg;
    EXPECT_GT(r.contact_force(paw).z(), 5.0) << leg;
    total_fz += r.contact_force(paw).z();
  }
  EXPECT_NEAR(total_fz, 5.0 * 9.81, 0.5);
  const Eigen::Matrix3d rot = r.base_pose().linear();
  const double tilt = std::acos(std::clamp(rot(2, 2), -1.0, 1.0));
  EXPECT_LT(tilt, 1.0 * kDeg);
  // Then 5 s standing still: the base and every paw stay within 1 mm.
  const Eigen::Vector3d base0 = r.base_pose().translation();
  std::vector<Eigen::Vector3d> paws0;
  for (const char* leg : kLegs)
    paws0.push_back(r.link_pose(m.spec.find_link(std::string(leg) + "_paw_link")).translation());
  run(5.0);
  EXPECT_LT((r.base_pose().translation() - base0).norm(), 1e-3);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d d =
        r.link_pose(m.spec.find_link(std::string(kLegs[i]) + "_paw_link")).translation() - paws0[i];
    EXPECT_LT(d.head<2>().norm(), 1e-3) << kLegs[i];
  }
}

INSTANTIATE_TEST_SUITE_P(HoldBy, HyperdogStand, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "ServoModels" : "JointPd"; });

}  // namespace
}  // namespace hyperdog::sim
