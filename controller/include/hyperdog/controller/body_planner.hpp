// Body motion planner: neutral paw points, body height, slant and attitude with the paws
// fixed on the ground (R = Rz(yaw) Ry(pitch) Rx(roll) about the body centre).
#pragma once

#include <array>

#include "hyperdog/controller/gait.hpp"
#include "hyperdog/controller/params.hpp"

namespace hyperdog::controller {

/// Body pose relative to the paws' level ground frame.
struct BodyPose {
  float height_m = 0;                              // body origin above the paws [m]
  float roll_rad = 0, pitch_rad = 0, yaw_rad = 0;  // attitude [rad]
  float slant_x_m = 0, slant_y_m = 0;              // body shift over the paws [m]
};

/// Neutral paw point of `leg` in the body frame at body height `height_m` [m]:
/// under the end of the hip link, x offset from the model's <gait> element.
Vec3f neutral_paw_m(const ControllerParams& p, int leg, float height_m);

/// Move `pose` toward `target` within the planner's rate limits over `dt_s`.
void pose_follow(const PlannerParams& p, BodyPose& pose, const BodyPose& target, float dt_s);

/// Paw targets in the body frame: ground point g = neutral + gait offset, body translation
/// t = (slant + gait shift, 0), p_body = R^T (g - t), R = Rz(yaw) Ry(pitch) Rx(roll).
void body_paw_targets(const ControllerParams& p, const BodyPose& pose, const GaitOutput& gait,
                      std::array<Vec3f, kNumLegs>& p_paw_body_m);

}  // namespace hyperdog::controller
