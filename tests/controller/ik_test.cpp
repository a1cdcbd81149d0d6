// IK against the independent FK of test_kinematics.hpp.
#include "hyperdog/controller/ik.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_kinematics.hpp"
#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

constexpr double kDeg = M_PI / 180.0;

const JointLimits* limits_of(const ControllerParams& p, int leg) {
  return &p.joint_limit[3 * leg];
}

Vec3f to_f(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

// Knee reach from the cosine rule, computed here independently of the IK.
double reach_m(const LegGeometry& g, double knee_rad) {
  return std::sqrt(g.upper_m * g.upper_m + g.lower_m * g.lower_m + 2.0 * g.upper_m * g.lower_m * std::cos(knee_rad));
}

// FK -> IK -> FK over a joint-space grid (paw below the hip link): error < 0.1 mm.
TEST(Ik, RoundTripOverJointGrid) {
  const ControllerParams p = test::model_params();
  int checked = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (double q0 = -60; q0 <= 60; q0 += 10) {
      for (double q1 = -70; q1 <= 170; q1 += 10) {
        for (double q2 = 30; q2 <= 130; q2 += 5) {
          const std::array<double, 3> q = {q0 * kDeg, q1 * kDeg, q2 * kDeg};
          const test::LegFrames f = test::leg_frames(p.leg[leg], q);
          const Eigen::Vector3d paw_in_hip = f.hip.inverse() * f.paw_m;
          if (paw_in_hip.z() > -0.02) continue;  // IK branch: paw below the hip link
          const LegIkResult r = leg_ik(p.leg[leg], limits_of(p, leg), to_f(f.paw_m));
          const Eigen::Vector3d back = test::paw_fk(p.leg[leg], r.joint_rad);
          EXPECT_LT((back - f.paw_m).norm(), 1e-4) << "leg " << leg << " q " << q0 << " " << q1 << " " << q2;
          EXPECT_NEAR(r.joint_rad[0], q[0], 2e-3);
          EXPECT_NEAR(r.joint_rad[1], q[1], 2e-3);
          EXPECT_NEAR(r.joint_rad[2], q[2], 2e-3);
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 4000);
}

// Cartesian grid around the neutral points: unclamped targets are reached within 0.1 mm;
// the clamped flag agrees with an independent reach test.
TEST(Ik, CartesianGridAndReachFlag) {
  const ControllerParams p = test::model_params();
  int reached = 0, clamped = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegGeometry& g = p.leg[leg];
    const double d_min = reach_m(g, 130 * kDeg), d_max = reach_m(g, 30 * kDeg);
    for (double dx = -0.20; dx <= 0.20; dx += 0.01) {
      for (double dy = -0.06; dy <= 0.06; dy += 0.02) {
        for (double z = -0.34; z <= -0.06; z += 0.01) {
          const Eigen::Vector3d target(g.hip_pos_body_m[0] + dx, g.hip_pos_body_m[1] + g.hip_link_m + dy, z);
          // Independent reach test: leg-plane distance and the upper-leg angle from the
          // triangle upper axis / knee / paw (law of cosines at the upper axis).
          const Eigen::Vector3d rel = target - Eigen::Vector3d(g.hip_pos_body_m[0], g.hip_pos_body_m[1], 0);
          const double r2_yz = rel.y() * rel.y() + rel.z() * rel.z();
          const double h = g.hip_link_m, l1 = g.upper_m, l2 = g.lower_m;
          if (r2_yz <= h * h + 1e-6) continue;
          const double z_leg = -std::sqrt(r2_yz - h * h);
          const double d = std::sqrt(rel.x() * rel.x() + z_leg * z_leg);
          if (std::fabs(d - d_min) < 2e-4 || std::fabs(d - d_max) < 2e-4) continue;
          bool reachable = d > d_min && d < d_max;
          if (reachable) {
            // Paw x in the pitch plane: a positive upper angle swings the paw to -sign * x.
            const double x_leg = -g.pitch_axis_sign * rel.x();
            const double q1 = std::atan2(x_leg, -z_leg) - std::acos((l1 * l1 + d * d - l2 * l2) / (2 * l1 * d));
            const double q1_min = p.joint_limit[3 * leg + 1].min_rad, q1_max = p.joint_limit[3 * leg + 1].max_rad;
            if (std::fabs(q1 - q1_min) < 1e-3 || std::fabs(q1 - q1_max) < 1e-3) continue;
            reachable = q1 > q1_min && q1 < q1_max;
          }
          const LegIkResult r = leg_ik(g, limits_of(p, leg), to_f(target));
          EXPECT_EQ(r.clamped, !reachable) << "leg " << leg << " d " << d;
          if (!r.clamped) {
            EXPECT_LT((test::paw_fk(g, r.joint_rad) - target).norm(), 1e-4);
            ++reached;
          } else {
            ++clamped;
          }
        }
      }
    }
  }
  EXPECT_GT(reached, 1000);
  EXPECT_GT(clamped, 100);
}

// Standing: upper leg forward-down, knee ahead of the hip, lower leg back-down (README).
TEST(Ik, KneeAheadOfHipBranch) {
  const ControllerParams p = test::model_params();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegGeometry& g = p.leg[leg];
    const Vec3f target = {g.hip_pos_body_m[0], g.hip_pos_body_m[1] + g.hip_link_m, -0.212f};
    const LegIkResult r = leg_ik(g, limits_of(p, leg), target);
    EXPECT_FALSE(r.clamped);
    EXPECT_NEAR(r.joint_rad[0], 0.0, 1e-4);
    EXPECT_NEAR(r.joint_rad[1], -45 * kDeg, 0.01);
    EXPECT_NEAR(r.joint_rad[2], 90 * kDeg, 0.01);
    const test::LegFrames f = test::leg_frames(g, {r.joint_rad[0], r.joint_rad[1], r.joint_rad[2]});
    const Eigen::Vector3d knee = f.lower.translation();
    EXPECT_GT(knee.x(), g.hip_pos_body_m[0] + 0.05);
  }
}

// Sweeping a target out of reach (too far, too close, sideways): no NaN, no jump, flagged.
TEST(Ik, UnreachableTargetsClampWithoutJumps) {
  const ControllerParams p = test::model_params();
  const LegGeometry& g = p.leg[kLegFL];
  const Eigen::Vector3d base(g.hip_pos_body_m[0], g.hip_pos_body_m[1] + g.hip_link_m, -0.20);
  const std::array<Eigen::Vector3d, 5> dirs = {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 0, 1),
                                               Eigen::Vector3d(1, 0, -0.3), Eigen::Vector3d(-1, 0, 0.2),
                                               Eigen::Vector3d(0, 1, 0.5)};
  for (const Eigen::Vector3d& dir : dirs) {
    Vec3f prev{};
    bool any_clamped = false;
    for (int k = 0; k <= 1000; ++k) {
      const Eigen::Vector3d target = base + dir.normalized() * (k * 0.0004);
      const LegIkResult r = leg_ik(g, limits_of(p, kLegFL), to_f(target));
      for (int j = 0; j < 3; ++j) {
        ASSERT_TRUE(std::isfinite(r.joint_rad[j]));
        EXPECT_GE(r.joint_rad[j], p.joint_limit[3 * kLegFL + j].min_rad);
        EXPECT_LE(r.joint_rad[j], p.joint_limit[3 * kLegFL + j].max_rad);
        if (k > 0) {
          EXPECT_LT(std::fabs(r.joint_rad[j] - prev[j]), 0.03) << "jump, k " << k;
        }
      }
      any_clamped = any_clamped || r.clamped;
      prev = r.joint_rad;
    }
    EXPECT_TRUE(any_clamped);
  }
}

// Random targets anywhere near the body: always finite and within the joint limits.
TEST(Ik, JointLimitsAlwaysRespected) {
  const ControllerParams p = test::model_params();
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  for (int n = 0; n < 20000; ++n) {
    const int leg = n % kNumLegs;
    const LegIkResult r = leg_ik(p.leg[leg], limits_of(p, leg), {u(rng), u(rng), u(rng)});
    for (int j = 0; j < 3; ++j) {
      ASSERT_TRUE(std::isfinite(r.joint_rad[j]));
      EXPECT_GE(r.joint_rad[j], p.joint_limit[3 * leg + j].min_rad);
      EXPECT_LE(r.joint_rad[j], p.joint_limit[3 * leg + j].max_rad);
    }
  }
}

}  // namespace
}  // namespace hyperdog::controller
