#pragma once
// Camera placement per mode and the view/projection matrices (OpenGL conventions:
// right-handed eye space looking down -z, clip depth -1..1).

#include <Eigen/Geometry>

#include "render/options.hpp"

namespace hyperdog::render {

/// A pinhole camera in the world.
struct CameraView {
  Eigen::Vector3d eye_m = Eigen::Vector3d(2, 0, 1);    // camera position (world)
  Eigen::Vector3d target_m = Eigen::Vector3d::Zero();  // point it looks at (world)
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();       // world direction shown upward
  double fov_y_rad = 0.7854;                           // vertical field of view
};

/// The camera of `mode` for the robot base at `base_m` now and at `first_base_m` (the first
/// frame rendered; the fixed camera stands relative to it).
CameraView camera_view(CameraMode mode, const Eigen::Vector3d& base_m, const Eigen::Vector3d& first_base_m);

/// World -> eye transform.
Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up);
/// Eye -> clip, perspective (aspect = width / height).
Eigen::Matrix4d perspective(double fov_y_rad, double aspect, double near_m, double far_m);
/// Eye -> clip, orthographic box.
Eigen::Matrix4d orthographic(double half_width_m, double half_height_m, double near_m, double far_m);

/// A world point in image pixels: x right, y down from the top-left corner (pixel centres
/// at +0.5), depth = NDC z. `in_front` is false for points behind the camera.
struct Projected {
  Eigen::Vector2d px = Eigen::Vector2d::Zero();
  double depth = 0.0;
  bool in_front = false;
};
Projected project(const Eigen::Matrix4d& view_proj, int width_px, int height_px, const Eigen::Vector3d& p_world_m);

}  // namespace hyperdog::render
