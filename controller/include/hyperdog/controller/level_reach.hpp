// Reach-aware levelling: the IMU levelling correction is limited so that every leg can still
// reach its paw targets (now, and over the stance path and swing of the commanded stride)
// with a margin; and the body height after link loss is raised, where the ground's slope
// asks for it, to the lowest height at which the legs reach with the body level.
#pragma once

#include "hyperdog/controller/body_planner.hpp"
#include "hyperdog/controller/gait.hpp"
#include "hyperdog/controller/params.hpp"

namespace hyperdog::controller {

/// The paw positions a levelled pose must keep within reach, per leg: the gait's current
/// offset, and while walking the corners of the stance path (+-half the stride) and the
/// top of the swing.
struct ReachEnvelope {
  bool walking = false;       // add the stride's corners and the swing top
  float half_stride_x_m = 0;  // half the fore-aft stride [m]
  float half_stride_y_m = 0;  // half the sideways stride [m]
  float lift_m = 0;           // swing height [m]
};

/// Smallest reach margin [m] over the legs and the envelope's points for body pose `pose`:
/// per point min(d_max - d, d - d_min + level_reach_margin_m), d the hip-to-paw distance in
/// the leg plane, d_max and d_min the knee limits' reach: the margin is kept to the stretched
/// leg's reach, a folded leg may go to its limit (negative: out of reach).
float reach_margin_m(const ControllerParams& p, const BodyPose& pose, const GaitOutput& gait, const ReachEnvelope& env);

/// Largest s in [0, 1] for which `pose` with s x (roll_c, pitch_c) added keeps the reach
/// margin at least feedback.level_reach_margin_m, or where the pose without the correction has
/// less, that less level_reach_slack_m.
float level_reach_scale(const ControllerParams& p, const BodyPose& pose, float roll_c_rad, float pitch_c_rad,
                        const GaitOutput& gait, const ReachEnvelope& env);

/// Lowest height in [height_m, height_max_m] (in level_reach_height_step_m steps) at which
/// `pose` with (roll_c, pitch_c) added keeps the reach margin of level_reach_scale; height_m
/// when none does.
float level_reach_height_m(const ControllerParams& p, const BodyPose& pose, float height_m, float height_max_m,
                           float roll_c_rad, float pitch_c_rad, const GaitOutput& gait);

}  // namespace hyperdog::controller
