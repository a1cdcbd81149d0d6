// Analytic inverse kinematics of one HyperDog leg (hip about +x, upper and knee about
// pitch_axis_sign * y, knee angle relative to the upper leg, the knee on the side the model
// puts it; models/README.md).
#pragma once

#include "hyperdog/controller/params.hpp"

namespace hyperdog::controller {

/// Result of one leg's IK, in joint space.
struct LegIkResult {
  Vec3f joint_rad{};     // [hip, upper, knee] [rad], always finite and within limits
  bool clamped = false;  // the target was outside the workspace or the joint limits
};

/// Joint angles that put the paw centre of leg `geom` at `p_paw_body_m` (body frame) [m].
/// `limits` points at the leg's 3 joint limits (hip, upper, knee). An unreachable target is
/// projected continuously onto the workspace (no NaN, no jump) and `clamped` is set.
LegIkResult leg_ik(const LegGeometry& geom, const JointLimits* limits, const Vec3f& p_paw_body_m);

}  // namespace hyperdog::controller
