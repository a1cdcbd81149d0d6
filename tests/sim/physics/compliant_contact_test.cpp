// The compliant contact model (ContactModel::kCompliant) against analytic oracles: a ball at
// rest carries its weight at the depth the normal spring gives it, a spinning ball slides into
// rolling at 2/7 of its spin speed after 2 r w0 / (7 mu g), and the same inputs give the same
// bits. Each has its feature-off twin: without the contact forces the ball falls through the
// ground, without friction it never rolls.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/physics/world.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kG = 9.81;
constexpr double kMass = 1.0, kRadius = 0.05;

// A solid ball: I = 2/5 m r^2, one sphere collider at its centre of mass.
ModelSpec ball() {
  const double i = 0.4 * kMass * kRadius * kRadius;
  const std::string in = std::to_string(i);
  return parse_urdf("<robot name=\"ball\"><link name=\"b\"><inertial><mass value=\"" + std::to_string(kMass) +
                        "\"/><inertia ixx=\"" + in + "\" iyy=\"" + in + "\" izz=\"" + in +
                        "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><collision><geometry><sphere radius=\"" +
                        std::to_string(kRadius) + "\"/></geometry></collision></link></robot>",
                    "ball.urdf");
}

WorldParams compliant() {
  WorldParams p;
  p.contact_model = ContactModel::kCompliant;
  return p;
}

Robot& drop_ball(World& w, double height_m) {
  RobotOptions o;
  o.base_pose.translation() = Eigen::Vector3d(0, 0, kRadius + height_m);
  return w.add_robot(ball(), o);
}

TEST(CompliantContact, BallAtRestCarriesItsWeight) {
  World w(compliant());
  Robot& r = drop_ball(w, 0.01);
  for (int k = 0; k < 1500; ++k) w.step();
  EXPECT_NEAR(r.contact_force(0).z(), kMass * kG, 1e-3 * kMass * kG);
  EXPECT_NEAR(r.contact_force(0).x(), 0.0, 1e-9);
  EXPECT_TRUE(r.in_contact(0));
  // The depth that the normal spring needs for the weight.
  const double depth = kMass * kG / w.params().contact_stiffness_N_per_m;
  EXPECT_NEAR(r.contact_penetration_m(0), depth, 0.05 * depth);
  EXPECT_NEAR(r.base_pose().translation().z(), kRadius - depth, 0.05 * depth);
  EXPECT_LT(r.base_linear_velocity().norm(), 1e-6);
}

TEST(CompliantContact, WithoutTheContactForcesTheBallFallsThroughTheGround) {
  WorldParams p = compliant();
  p.contact_stiffness_N_per_m = 0.0;
  p.contact_damping_Ns_per_m = 0.0;
  World w(p);
  Robot& r = drop_ball(w, 0.01);
  for (int k = 0; k < 500; ++k) w.step();
  // No solver row holds it either: the sphere's contacts are the compliant model's alone.
  EXPECT_LT(r.base_pose().translation().z(), -0.5);
}

TEST(CompliantContact, TheSolverModelKeepsTheContactRows) {
  WorldParams p;
  p.contact_stiffness_N_per_m = 0.0;  // read by the compliant model only
  World w(p);
  Robot& r = drop_ball(w, 0.01);
  for (int k = 0; k < 500; ++k) w.step();
  EXPECT_NEAR(r.base_pose().translation().z(), kRadius, 1e-3);
}

// A ball spinning at w0 about y, set down at rest, slides until v = w r: then v = 2/7 r w0,
// reached after t = 2 r w0 / (7 mu g).
double sliding_ends_s(double mu, double* final_speed) {
  World w(compliant());
  w.set_surface_friction("*", mu);
  RobotOptions o;
  o.friction = 1.0;  // Bullet combines the two coefficients as their product
  o.base_pose.translation() = Eigen::Vector3d(0, 0, kRadius - kMass * kG / w.params().contact_stiffness_N_per_m);
  Robot& r = w.add_robot(ball(), o);
  const double w0 = 20.0;
  r.set_base_velocity(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, w0, 0));
  double ends = -1.0;
  for (int k = 0; k < 3000; ++k) {
    w.step();
    const double slip = r.base_linear_velocity().x() - r.base_angular_velocity().y() * kRadius;
    if (ends < 0 && std::abs(slip) < 0.01 * w0 * kRadius) ends = w.time_s();
  }
  *final_speed = r.base_linear_velocity().x();
  return ends;
}

TEST(CompliantContact, SpinningBallSlidesIntoRollingAtTwoSeventhsOfItsSpinSpeed) {
  const double w0 = 20.0;
  for (const double mu : {1.0, 0.5}) {
    double v = 0.0;
    const double t = sliding_ends_s(mu, &v);
    EXPECT_NEAR(v, 2.0 / 7.0 * kRadius * w0, 0.02 * 2.0 / 7.0 * kRadius * w0) << "mu " << mu;
    const double expected = 2.0 * kRadius * w0 / (7.0 * mu * kG);
    EXPECT_NEAR(t, expected, 0.1 * expected) << "mu " << mu;
  }
}

TEST(CompliantContact, WithoutFrictionTheSpinningBallNeverRolls) {
  double v = 0.0;
  EXPECT_LT(sliding_ends_s(0.0, &v), 0.0);
  EXPECT_NEAR(v, 0.0, 1e-9);
}

TEST(CompliantContact, SameInputsGiveBitIdenticalResults) {
  auto run = [] {
    World w(compliant());
    Robot& r = drop_ball(w, 0.05);
    r.set_base_velocity(Eigen::Vector3d(0.3, 0.1, 0), Eigen::Vector3d(0, 5, 1));
    for (int k = 0; k < 800; ++k) w.step();
    return r.base_pose().translation();
  };
  const Eigen::Vector3d a = run(), b = run();
  EXPECT_EQ(a.x(), b.x());
  EXPECT_EQ(a.y(), b.y());
  EXPECT_EQ(a.z(), b.z());
}

}  // namespace
}  // namespace hyperdog::sim
