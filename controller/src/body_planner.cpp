// Body planner: ground-frame paw points -> body-frame IK targets.
#include "hyperdog/controller/body_planner.hpp"

#include <algorithm>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hyperdog::controller {
namespace {

float approach(float v, float target, float max_step) {
  return v + std::min(std::max(target - v, -max_step), max_step);
}

}  // namespace

Vec3f neutral_paw_m(const ControllerParams& p, int leg, float height_m) {
  const LegGeometry& g = p.leg[leg];
  const bool front = leg == kLegFR || leg == kLegFL;
  const float dx_m = front ? p.neutral_x_front_m : p.neutral_x_back_m;
  return {g.hip_pos_body_m[0] + dx_m, g.hip_pos_body_m[1] + g.hip_link_m, -height_m};
}

void pose_follow(const PlannerParams& p, BodyPose& pose, const BodyPose& target, float dt_s) {
  const float da = p.angle_rate_radps * dt_s;
  const float dh = p.height_rate_mps * dt_s;
  const float ds = p.slant_rate_mps * dt_s;
  pose.height_m = approach(pose.height_m, target.height_m, dh);
  pose.roll_rad = approach(pose.roll_rad, target.roll_rad, da);
  pose.pitch_rad = approach(pose.pitch_rad, target.pitch_rad, da);
  pose.yaw_rad = approach(pose.yaw_rad, target.yaw_rad, da);
  pose.slant_x_m = approach(pose.slant_x_m, target.slant_x_m, ds);
  pose.slant_y_m = approach(pose.slant_y_m, target.slant_y_m, ds);
}

void body_paw_targets(const ControllerParams& p, const BodyPose& pose, const GaitOutput& gait,
                      std::array<Vec3f, kNumLegs>& p_paw_body_m) {
  // Body attitude and translation over the level ground frame.
  const Eigen::Matrix3f rot = (Eigen::AngleAxisf(pose.yaw_rad, Eigen::Vector3f::UnitZ()) *
                               Eigen::AngleAxisf(pose.pitch_rad, Eigen::Vector3f::UnitY()) *
                               Eigen::AngleAxisf(pose.roll_rad, Eigen::Vector3f::UnitX()))
                                  .toRotationMatrix();
  const Eigen::Vector3f t(pose.slant_x_m + gait.shift_x_m, pose.slant_y_m + gait.shift_y_m, 0.0f);

  // Each paw: fixed ground point seen from the moved body.
  for (int i = 0; i < kNumLegs; ++i) {
    const Vec3f n = neutral_paw_m(p, i, pose.height_m);
    const Vec3f& o = gait.paw_offset_m[i];
    const Eigen::Vector3f g(n[0] + o[0], n[1] + o[1], n[2] + o[2]);
    const Eigen::Vector3f b = rot.transpose() * (g - t);
    p_paw_body_m[i] = {b.x(), b.y(), b.z()};
  }
}

}  // namespace hyperdog::controller
