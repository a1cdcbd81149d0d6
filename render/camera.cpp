#include "render/camera.hpp"

#include <cmath>

namespace hyperdog::render {

namespace {

// Camera placements: distance from the target [m], azimuth from world +x and elevation [rad].
constexpr double kFollowDistance_m = 1.25, kFollowAzimuth_rad = 0.70, kFollowElevation_rad = 0.36;
constexpr double kFixedDistance_m = 2.6, kFixedAzimuth_rad = 1.05, kFixedElevation_rad = 0.32;
constexpr double kSideDistance_m = 1.4, kSideElevation_rad = 0.06;
constexpr double kTopHeight_m = 1.6;
constexpr double kFovFollow_rad = 0.7854;  // 45 deg
constexpr double kFovNarrow_rad = 0.6981;  // 40 deg (side, top, fixed)

Eigen::Vector3d orbit(double distance_m, double azimuth_rad, double elevation_rad) {
  return distance_m * Eigen::Vector3d(std::cos(elevation_rad) * std::cos(azimuth_rad),
                                      std::cos(elevation_rad) * std::sin(azimuth_rad), std::sin(elevation_rad));
}

}  // namespace

CameraView camera_view(CameraMode mode, const Eigen::Vector3d& base_m, const Eigen::Vector3d& first_base_m) {
  CameraView c;
  c.target_m = base_m;
  switch (mode) {
    // Follow: a fixed world-direction offset from the base (front-left, above); tracks position only.
    case CameraMode::kFollow:
      c.eye_m = base_m + orbit(kFollowDistance_m, kFollowAzimuth_rad, kFollowElevation_rad);
      c.fov_y_rad = kFovFollow_rad;
      break;
    // Fixed: stands still at an offset from the first frame's base position and turns to keep the robot in view.
    case CameraMode::kFixed:
      c.eye_m = first_base_m + orbit(kFixedDistance_m, kFixedAzimuth_rad, kFixedElevation_rad);
      c.fov_y_rad = kFovNarrow_rad;
      break;
    // Side: on the robot's right (-y world), nearly level, robot walking to the image's right (+x).
    case CameraMode::kSide:
      c.eye_m = base_m + orbit(kSideDistance_m, -M_PI / 2, kSideElevation_rad);
      c.fov_y_rad = kFovNarrow_rad;
      break;
    // Top: straight down, world +x up in the image.
    case CameraMode::kTop:
      c.eye_m = base_m + Eigen::Vector3d(0, 0, kTopHeight_m);
      c.up = Eigen::Vector3d::UnitX();
      c.fov_y_rad = kFovNarrow_rad;
      break;
  }
  return c;
}

Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  // Orthonormal eye basis: f forward, s right, u up.
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d perspective(double fov_y_rad, double aspect, double near_m, double far_m) {
  const double t = 1.0 / std::tan(fov_y_rad / 2);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = -(far_m + near_m) / (far_m - near_m);
  m(2, 3) = -2.0 * far_m * near_m / (far_m - near_m);
  m(3, 2) = -1.0;
  return m;
}

Eigen::Matrix4d orthographic(double half_width_m, double half_height_m, double near_m, double far_m) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 1.0 / half_width_m;
  m(1, 1) = 1.0 / half_height_m;
  m(2, 2) = -2.0 / (far_m - near_m);
  m(2, 3) = -(far_m + near_m) / (far_m - near_m);
  return m;
}

Projected project(const Eigen::Matrix4d& view_proj, int width_px, int height_px, const Eigen::Vector3d& p_world_m) {
  const Eigen::Vector4d clip = view_proj * p_world_m.homogeneous();
  Projected r;
  r.in_front = clip.w() > 0.0;
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  r.px = Eigen::Vector2d((ndc.x() + 1.0) * 0.5 * width_px, (1.0 - ndc.y()) * 0.5 * height_px);
  r.depth = ndc.z();
  return r;
}

}  // namespace hyperdog::render
