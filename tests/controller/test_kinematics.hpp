// Independent forward kinematics (double, Eigen transforms chained joint by joint as in
// models/README.md) and the centre of mass: the oracles of the IK, planner and gait tests.
#pragma once

#include <array>

#include <Eigen/Geometry>

#include "hyperdog/controller/params.hpp"
#include "test_params.hpp"

namespace hyperdog::controller::test {

/// Frames of one leg for joint angles q = [hip, upper, knee] (body frame).
struct LegFrames {
  Eigen::Isometry3d hip, upper, lower;
  Eigen::Vector3d paw_m;
};

inline LegFrames leg_frames(const LegGeometry& g, const std::array<double, 3>& q) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  LegFrames f;
  // base -> hip link: origin at the hip axis point, revolute about +x.
  f.hip = Eigen::Translation3d(Vector3d(g.hip_pos_body_m[0], g.hip_pos_body_m[1], g.hip_pos_body_m[2])) *
          AngleAxisd(q[0], Vector3d::UnitX());
  // hip link -> upper link: (0, hip_link, 0), revolute about sign * y.
  const Vector3d pitch_axis = g.pitch_axis_sign * Vector3d::UnitY();
  f.upper = f.hip * Eigen::Translation3d(0, g.hip_link_m, 0) * AngleAxisd(q[1], pitch_axis);
  // upper -> lower: (0, 0, -upper), revolute about sign * y; paw centre at (0, 0, -lower).
  f.lower = f.upper * Eigen::Translation3d(0, 0, -g.upper_m) * AngleAxisd(q[2], pitch_axis);
  f.paw_m = f.lower * Vector3d(0, 0, -g.lower_m);
  return f;
}

inline Eigen::Vector3d paw_fk(const LegGeometry& g, const std::array<double, 3>& q) {
  return leg_frames(g, q).paw_m;
}

inline Eigen::Vector3d paw_fk(const LegGeometry& g, const Vec3f& q) {
  return paw_fk(g, std::array<double, 3>{q[0], q[1], q[2]});
}

/// Centre of mass of the robot in the body frame for 12 joint angles.
inline Eigen::Vector3d center_of_mass(const ControllerParams& p, const ModelMasses& m,
                                      const std::array<float, kNumJoints>& q) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = m.body_kg;
  for (int i = 0; i < kNumLegs; ++i) {
    const LegGeometry& g = p.leg[i];
    const LegFrames f = leg_frames(g, {q[3 * i], q[3 * i + 1], q[3 * i + 2]});
    sum += m.hip_link_kg * (f.hip * Eigen::Vector3d(0, g.hip_link_m / 2, 0));
    sum += m.upper_kg * (f.upper * Eigen::Vector3d(0, 0, -g.upper_m / 2));
    sum += m.lower_kg * (f.lower * Eigen::Vector3d(0, 0, -g.lower_m / 2));
    sum += m.paw_kg * f.paw_m;
    total += m.hip_link_kg + m.upper_kg + m.lower_kg + m.paw_kg;
  }
  return sum / total;
}

}  // namespace hyperdog::controller::test
