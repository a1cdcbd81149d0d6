// Reach-aware levelling.
#include "hyperdog/controller/level_reach.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "hyperdog/controller/scalar.hpp"

namespace hyperdog::controller {
namespace {

constexpr float kPi = 3.14159265f;
constexpr int kScaleIterations = 10;               // bisection steps of the correction scale (1/1024)
constexpr float kGroundMinPairDistance_m = 0.05f;  // stance paws closer than this give no slope

// Hip-axis-to-paw distance in the leg plane for knee angle q2 (cosine rule) [m].
float leg_length_m(const LegGeometry& g, float q2_rad) {
  return std::sqrt(g.upper_m * g.upper_m + g.lower_m * g.lower_m + 2.0f * g.upper_m * g.lower_m * std::cos(q2_rad));
}

// Reach margin of one body-frame paw target of leg `g` [m]: to the stretched leg's reach,
// and to the folded leg's plus `fold_allowance_m` (a folded leg still carries the body, a
// stretched one loses its paw).
float point_margin_m(const LegGeometry& g, float d_min, float d_max, float fold_allowance_m, const Vec3f& b) {
  const float x = b[0] - g.hip_pos_body_m[0], y = b[1] - g.hip_pos_body_m[1], z = b[2] - g.hip_pos_body_m[2];
  const float d = std::sqrt(std::fmax(x * x + y * y + z * z - g.hip_link_m * g.hip_link_m, 0.0f));
  return std::fmin(d_max - d, d - d_min + fold_allowance_m);
}

// The margin a corrected pose must keep, given the margin `uncorrected_m` without it: the
// configured one, or for a leg already short of it a little less than it has.
float required_margin_m(const FeedbackParams& f, float uncorrected_m) {
  if (uncorrected_m >= f.level_reach_margin_m) return f.level_reach_margin_m;
  return uncorrected_m - f.level_reach_slack_m;
}

BodyPose with_correction(const BodyPose& pose, float s, float roll_c_rad, float pitch_c_rad) {
  BodyPose b = pose;
  b.roll_rad += s * roll_c_rad;
  b.pitch_rad += s * pitch_c_rad;
  return b;
}

// A switch with hysteresis on the ground's slope: on above `on_rad`, off below `off_rad`,
// else as it was; off while disabled or without a valid estimate.
bool slope_latch(bool enabled, const GroundState& g, float slope_rad, float on_rad, float off_rad, bool was_on) {
  if (!enabled || !g.valid) return false;
  if (slope_rad > on_rad) return true;
  if (slope_rad < off_rad) return false;
  return was_on;
}

}  // namespace

float reach_margin_m(const ControllerParams& p, const BodyPose& pose, const GaitOutput& gait,
                     const ReachEnvelope& env) {
  // R = Rz(yaw) Ry(pitch) Rx(roll) once; each point p_body = R^T (g - t) as body_paw_targets.
  const float cr = std::cos(pose.roll_rad), sr = std::sin(pose.roll_rad);
  const float cp = std::cos(pose.pitch_rad), sp = std::sin(pose.pitch_rad);
  const float cy = std::cos(pose.yaw_rad), sy = std::sin(pose.yaw_rad);
  const float rot[3][3] = {{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
                           {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
                           {-sp, cp * sr, cp * cr}};
  const float tx = pose.slant_x_m + gait.shift_x_m, ty = pose.slant_y_m + gait.shift_y_m;

  // The envelope's offsets: the current one, then the stride's corners and the swing top.
  constexpr int kPoints = 6;
  const float hx = env.half_stride_x_m, hy = env.half_stride_y_m;
  const int n_points = env.walking ? kPoints : 1;
  float margin = 1e9f;
  for (int i = 0; i < kNumLegs; ++i) {
    const LegGeometry& g = p.leg[i];
    const float d_max = leg_length_m(g, std::fmax(p.joint_limit[3 * i + 2].min_rad, 0.0f));
    const float d_min = leg_length_m(g, std::fmin(p.joint_limit[3 * i + 2].max_rad, kPi));
    const Vec3f n = neutral_paw_m(p, i, pose.height_m);
    const std::array<Vec3f, kPoints> offsets = {gait.paw_offset_m[i],  Vec3f{hx, hy, 0.0f},
                                                Vec3f{hx, -hy, 0.0f},  Vec3f{-hx, hy, 0.0f},
                                                Vec3f{-hx, -hy, 0.0f}, Vec3f{0.0f, 0.0f, env.lift_m}};
    for (int k = 0; k < n_points; ++k) {
      const float gx = n[0] + offsets[k][0] - tx, gy = n[1] + offsets[k][1] - ty, gz = n[2] + offsets[k][2];
      const Vec3f b = {rot[0][0] * gx + rot[1][0] * gy + rot[2][0] * gz,
                       rot[0][1] * gx + rot[1][1] * gy + rot[2][1] * gz,
                       rot[0][2] * gx + rot[1][2] * gy + rot[2][2] * gz};
      margin = std::fmin(margin, point_margin_m(g, d_min, d_max, p.feedback.level_reach_margin_m, b));
    }
  }
  return margin;
}

float level_reach_scale(const ControllerParams& p, const BodyPose& pose, float roll_c_rad, float pitch_c_rad,
                        const GaitOutput& gait, const ReachEnvelope& env) {
  const float need = required_margin_m(p.feedback, reach_margin_m(p, pose, gait, env));
  if (reach_margin_m(p, with_correction(pose, 1.0f, roll_c_rad, pitch_c_rad), gait, env) >= need) return 1.0f;
  // Bisection: lo keeps the margin, hi does not.
  float lo = 0.0f, hi = 1.0f;
  for (int k = 0; k < kScaleIterations; ++k) {
    const float mid = 0.5f * (lo + hi);
    if (reach_margin_m(p, with_correction(pose, mid, roll_c_rad, pitch_c_rad), gait, env) >= need) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

float level_reach_height_m(const ControllerParams& p, const BodyPose& pose, float height_m, float height_max_m,
                           float roll_c_rad, float pitch_c_rad, const GaitOutput& gait) {
  const ReachEnvelope still{};
  const float step = p.feedback.level_reach_height_step_m;
  for (float h = height_m; h <= height_max_m + 0.5f * step; h += step) {
    BodyPose at = pose;
    at.height_m = std::fmin(h, height_max_m);
    const float need = required_margin_m(p.feedback, reach_margin_m(p, at, gait, still));
    if (reach_margin_m(p, with_correction(at, 1.0f, roll_c_rad, pitch_c_rad), gait, still) >= need) return at.height_m;
  }
  return height_m;
}

void ground_step(const FeedbackParams& f, GroundState& g, const std::array<Vec3f, kNumLegs>& paw_body_m,
                 const std::array<bool, kNumLegs>& stance, float imu_roll_rad, float imu_pitch_rad, float dt_s) {
  // Paws in the gravity frame: p = Ry(pitch) Rx(roll) p_body.
  const float cr = std::cos(imu_roll_rad), sr = std::sin(imu_roll_rad);
  const float cp = std::cos(imu_pitch_rad), sp = std::sin(imu_pitch_rad);
  std::array<Vec3f, kNumLegs> w{};
  for (int i = 0; i < kNumLegs; ++i) {
    const Vec3f& b = paw_body_m[i];
    const float y = cr * b[1] - sr * b[2], z = sr * b[1] + cr * b[2];
    w[i] = {cp * b[0] + sp * z, y, -sp * b[0] + cp * z};
  }
  const float rate = lowpass_gain(dt_s, f.level_ground_tau_s);
  for (int i = 0; i < kNumLegs; ++i) {
    for (int j = i + 1; j < kNumLegs; ++j) {
      if (!stance[i] || !stance[j]) continue;
      const float dx = w[j][0] - w[i][0], dy = w[j][1] - w[i][1], dz = w[j][2] - w[i][2];
      const float n2 = dx * dx + dy * dy;
      if (n2 < kGroundMinPairDistance_m * kGroundMinPairDistance_m) continue;
      // Rise the plane predicts between the two paws, and the step toward the measured one.
      const float e = dz - (-g.tan_pitch * dx + g.tan_roll * dy);
      g.tan_pitch -= rate * e * dx / n2;
      g.tan_roll += rate * e * dy / n2;
      g.valid = true;
    }
  }
}

float ground_pitch_rad(const GroundState& g) {
  return std::atan(g.tan_pitch);
}
float ground_roll_rad(const GroundState& g) {
  return std::atan(g.tan_roll);
}

float ground_weight(const FeedbackParams& f, float ground_rad) {
  const float above_rad = std::fabs(ground_rad) - f.level_ground_min_slope_rad;
  const float span_rad = f.level_ground_full_slope_rad - f.level_ground_min_slope_rad;
  if (above_rad <= 0.0f) return 0.0f;
  if (span_rad <= 0.0f || above_rad >= span_rad) return 1.0f;
  return above_rad / span_rad;
}

void ground_window(const FeedbackParams& f, const GroundState& g, AttitudeState& a) {
  const float lim = f.attitude_max_correction_rad;
  const auto window = [&](float c, float ground_rad) {
    // Half-width: the gentle-ground margin, narrowing to level_ground_margin_rad with the slope.
    const float w = ground_weight(f, ground_rad);
    const float m = w * f.level_ground_margin_rad + (1.0f - w) * f.level_ground_gentle_margin_rad;
    c = std::fmin(std::fmax(c, -ground_rad - m), -ground_rad + m);
    return std::fmin(std::fmax(c, -lim), lim);
  };
  a.roll_correction_rad = window(a.roll_correction_rad, ground_roll_rad(g));
  a.pitch_correction_rad = window(a.pitch_correction_rad, ground_pitch_rad(g));
}

void ground_shift(const FeedbackParams& f, const GroundState& g, BodyPose& pose) {
  // Fore-aft only on a descent: moved forward on a climb, the body asks the front legs for
  // more of the reach the levelling already uses up there.
  // Weighted like the window, so it grows in with the slope instead of jumping on.
  const float wx = g.tan_pitch > 0.0f ? ground_weight(f, ground_pitch_rad(g)) : 0.0f;
  const float wy = ground_weight(f, ground_roll_rad(g));
  pose.slant_x_m -= wx * f.level_ground_shift * pose.height_m * g.tan_pitch;
  pose.slant_y_m += wy * f.level_ground_shift * pose.height_m * g.tan_roll;
}

bool climb_matching_step(const GaitParams& p, const GroundState& g, bool climbing) {
  return slope_latch(p.climb_matching, g, -ground_pitch_rad(g), p.climb_on_slope_rad, p.climb_off_slope_rad, climbing);
}

bool descent_matching_step(const GaitParams& p, const GroundState& g, bool descending) {
  return slope_latch(p.descent_matching, g, ground_pitch_rad(g), p.descent_on_slope_rad, p.descent_off_slope_rad,
                     descending);
}

float climb_swing_ease(const GaitParams& p, const GroundState& g) {
  if (!g.valid || -ground_pitch_rad(g) <= p.climb_ease_slope_rad) return p.swing_ease;
  return std::fmax(p.swing_ease, p.climb_ease);
}

}  // namespace hyperdog::controller
