#pragma once
// Helpers shared by the render tests: a small robot of primitives, frames, pixel maths.

#include <algorithm>
#include <cstdint>
#include <string>

#include "render/scene.hpp"

namespace hyperdog::render::test {

/// A one-link robot: a box, a cylinder and a sphere side by side along y (red, green, blue),
/// each 0.10 m, centred at y = -0.2, 0, +0.2 in the link frame.
inline RobotScene primitives_robot() {
  RobotScene robot;
  robot.name = "primitives";
  robot.link_count = 1;
  auto at_y = [](double y) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(0, y, 0);
    return t;
  };
  RobotVisual box;
  box.origin = at_y(-0.2);
  box.kind = ShapeKind::kBox;
  box.box_size_m = Eigen::Vector3d(0.1, 0.1, 0.1);
  box.rgba = Eigen::Vector4d(0.9, 0.1, 0.1, 1);
  RobotVisual cylinder;
  cylinder.origin = at_y(0.0);
  cylinder.kind = ShapeKind::kCylinder;
  cylinder.radius_m = 0.05;
  cylinder.length_m = 0.1;
  cylinder.rgba = Eigen::Vector4d(0.1, 0.8, 0.1, 1);
  RobotVisual sphere;
  sphere.origin = at_y(0.2);
  sphere.kind = ShapeKind::kSphere;
  sphere.radius_m = 0.05;
  sphere.rgba = Eigen::Vector4d(0.1, 0.2, 0.9, 1);
  robot.visuals = {box, cylinder, sphere};
  return robot;
}

/// The robot's frame with every link at `base`.
inline FrameState frame_at(const RobotScene& robot, const Eigen::Isometry3d& base) {
  FrameState f;
  f.base_pose = base;
  f.link_poses.assign(robot.link_count, base);
  return f;
}

/// The primitives robot moving at time t_s: along +x at 0.3 m/s, 0.1 m up, turning about z at
/// 1 rad/s, with the HUD filled in (a moving picture for the video tests).
inline FrameState moving_frame(const RobotScene& robot, double t_s) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(0.3 * t_s, 0, 0.1);
  base.linear() = Eigen::AngleAxisd(t_s, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  FrameState f = frame_at(robot, base);
  f.t_s = t_s;
  f.hud.scenario = "moving";
  f.hud.t_s = t_s;
  f.hud.cmd_vx = f.hud.vx = 0.3;
  f.hud.wz = 1.0;
  f.hud.gait_name = "trot";
  f.hud.status = "running";
  return f;
}

inline double luma(const uint8_t* p) {
  return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

/// Mean luma of a (2r+1)^2 square around (x, y), clipped to the image.
inline double mean_luma(const Image& img, int x, int y, int r) {
  double sum = 0;
  int n = 0;
  for (int py = std::max(0, y - r); py <= std::min(img.height - 1, y + r); ++py) {
    for (int px = std::max(0, x - r); px <= std::min(img.width - 1, x + r); ++px, ++n) sum += luma(img.pixel(px, py));
  }
  return n ? sum / n : 0.0;
}

/// FNV-1a over the pixels.
inline uint64_t hash(const Image& img) {
  uint64_t h = 1469598103934665603ull;
  for (uint8_t b : img.rgb) h = (h ^ b) * 1099511628211ull;
  return h;
}

}  // namespace hyperdog::render::test
