// Reach-aware levelling: the IMU levelling correction is limited so that every leg can still
// reach its paw targets (now, and over the stance path and swing of the commanded stride)
// with a margin; and the body height after link loss is raised, where the ground's slope
// asks for it, to the lowest height at which the legs reach with the body level.
#pragma once

#include <array>

#include "hyperdog/controller/body_planner.hpp"
#include "hyperdog/controller/feedback.hpp"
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

/// The ground under the stance paws as a plane in the gravity frame (the IMU's roll and
/// pitch, no yaw): z = -tan(pitch) x + tan(roll) y, pitch and roll in the body's sense (the
/// attitude a body standing parallel to the ground has; + pitch: the ground falls away ahead).
struct GroundState {
  float tan_pitch = 0;  // tan of the ground's pitch
  float tan_roll = 0;   // tan of the ground's roll
  bool valid = false;   // a pair of stance paws has been seen
};

/// Update the ground estimate from the stance paws (`paw_body_m` from the measured servo
/// angles, `stance[i]`: in contact and not swinging) and the IMU's roll and pitch: every pair
/// of stance paws at least 5 cm apart gives the ground's rise between them, and the estimate
/// moves toward agreeing with it by dt / level_ground_tau_s (a relaxed projection; a trot's
/// two diagonals in turn give both slopes). Fewer than two stance paws: the estimate holds.
void ground_step(const FeedbackParams& f, GroundState& g, const std::array<Vec3f, kNumLegs>& paw_body_m,
                 const std::array<bool, kNumLegs>& stance, float imu_roll_rad, float imu_pitch_rad, float dt_s);

/// Ground pitch and roll [rad] of the estimate.
float ground_pitch_rad(const GroundState& g);
float ground_roll_rad(const GroundState& g);

/// Weight in [0, 1] of the ground-following on an axis sloped `ground_rad`: 0 up to
/// level_ground_min_slope_rad, 1 from level_ground_full_slope_rad, linear between (a step at
/// the min slope when the full slope is not above it).
float ground_weight(const FeedbackParams& f, float ground_rad);

/// Keep the levelling correction within a margin of the one that levels a body standing on the
/// estimated ground (minus the ground's pitch and roll), and within the largest correction: the
/// margin is level_ground_gentle_margin_rad on gentle ground and narrows to
/// level_ground_margin_rad as ground_weight grows, so the correction follows a change of slope
/// under the paws within a stride, is handed back to the IMU integrator gradually where the
/// slope ends, and cannot wind up beyond what the ground asks for.
void ground_window(const FeedbackParams& f, const GroundState& g, AttitudeState& a);

/// Shift `pose` over its paws uphill by ground_weight x level_ground_shift x height x the ground's slope (slant
/// x by -h tan(pitch) on a descent, pitch > 0; y by h tan(roll)): the paws' plane follows the
/// slope, so a body at height h over it sits h sin(slope) downhill of its paws' centre;
/// shifted back, its centre of mass stays over the middle of its support and the downhill
/// legs are not overloaded.
void ground_shift(const FeedbackParams& f, const GroundState& g, BodyPose& pose);

/// Climbing touchdowns: whether the trots land matched on this step, from the previous
/// step's `climbing` and the ground estimate: on once the ground climbs (pitch < 0) more than
/// gait.climb_on_slope_rad, off again once it climbs less than gait.climb_off_slope_rad;
/// always false with gait.climb_matching off or no valid estimate.
bool climb_matching_step(const GaitParams& p, const GroundState& g, bool climbing);

/// Descending touchdowns: likewise, on once the ground falls away ahead (pitch > 0) more than
/// gait.descent_on_slope_rad, off again once it falls less than gait.descent_off_slope_rad;
/// always false with gait.descent_matching off or no valid estimate.
bool descent_matching_step(const GaitParams& p, const GroundState& g, bool descending);

/// Climbing swings: the swing_ease the linear swings use on this step: at least gait.climb_ease
/// while the ground estimate climbs (pitch < 0) more than gait.climb_ease_slope_rad, else
/// gait.swing_ease (so also with no valid estimate or climb_ease 0).
float climb_swing_ease(const GaitParams& p, const GroundState& g);

}  // namespace hyperdog::controller
