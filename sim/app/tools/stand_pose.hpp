#pragma once
// HyperDog poses for the picture tool, the benchmark and the tests, from the model's
// kinematics (ModelSpec::link_pose_in_root); no physics.

#include <vector>

#include "render/scene.hpp"
#include "sim/model/urdf_model.hpp"

namespace hyperdog::sim::tools {

/// Joint positions by ModelSpec joint: `*_upper_joint` at upper_rad, `*_lower_joint` at
/// lower_rad (defaults: the standing pose of models/README.md), every other joint 0.
std::vector<double> stand_joints(const ModelSpec& model, double upper_rad = -0.785, double lower_rad = 1.571);

/// Link frames in world with the root at `base` and joints at `q`.
std::vector<Eigen::Isometry3d> link_poses(const ModelSpec& model, const Eigen::Isometry3d& base,
                                          const std::vector<double>& q);

/// Root height [m] that puts the lowest collision sphere (the paws) on z = 0.
double stand_height_m(const ModelSpec& model, const std::vector<double>& q);

/// A frame of the robot standing at (x_m, 0) with the HUD filled in.
render::FrameState stand_frame(const ModelSpec& model, double x_m = 0.0);

/// A trot-like frame at time t_s: the base moving along +x at speed_mps, diagonal leg pairs
/// swinging in antiphase at 2 Hz (kinematics only, for pictures and the benchmark).
render::FrameState trot_frame(const ModelSpec& model, double t_s, double speed_mps = 0.3);

}  // namespace hyperdog::sim::tools
