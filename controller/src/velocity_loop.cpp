// Leg odometry and the velocity / heading loop.
#include "hyperdog/controller/velocity_loop.hpp"

#include <algorithm>
#include <cmath>

#include "hyperdog/controller/scalar.hpp"
#include "hyperdog/controller/servo_map.hpp"

namespace hyperdog::controller {
namespace {

// Spread of the stance paws below which the yaw rate cannot be told from the legs [m^2].
constexpr float kMinPawSpread_m2 = 1e-4f;

// Stance time of a cyclic gait [s].
float stance_s(const GaitParams& p, GaitType type) {
  const GaitSchedule sch = gait_schedule(p, type);
  return static_cast<float>(sch.cycle_us - sch.swing_us) * 1e-6f;
}

// Mean distance of the neutral points from the body origin (the gait's turning radius) [m].
float mean_paw_radius_m(const std::array<std::array<float, 2>, kNumLegs>& n) {
  float r_m = 0.0f;
  for (const auto& q : n) r_m += std::sqrt(q[0] * q[0] + q[1] * q[1]);
  return r_m / kNumLegs;
}

// Paw position, lower-leg angle and hip angle of leg `i` at the step's time `t_us` from its reading
// `paw_m`, `lower_rad`, `hip_rad`. A reading taken at an earlier step (the firmware reads one leg per tick and
// holds the others' readings) moves on along the line through the leg's last two samples, as
// long as they are at most `gap_us` apart and the last one at most `gap_us` old. Held readings
// taken as they are make the steps' differences telescope to the motion between the samples
// before the stance's ends, not between its ends: a held reading at touchdown carries the end
// of the swing into the stance (the paw moving forward) and one at lift-off leaves the last of
// the stance out; both read the body's speed low.
void sampled_paw(const OdometryState& o, int i, uint32_t gap_us, uint64_t t_us, Vec3f& paw_m, float& lower_rad,
                 float& hip_rad) {
  const OdometryState::Sample& last = o.sample[i];
  const OdometryState::Sample& prev = o.sample_prev[i];
  if (gap_us == 0 || o.sample_count[i] < 2 || last.time_us >= t_us || prev.time_us >= last.time_us) return;
  const uint64_t span_us = last.time_us - prev.time_us;
  const uint64_t age_us = t_us - last.time_us;
  if (span_us > gap_us || age_us > gap_us) return;
  const float f = static_cast<float>(age_us) / static_cast<float>(span_us);
  for (int k = 0; k < 3; ++k) paw_m[k] = last.paw_m[k] + f * (last.paw_m[k] - prev.paw_m[k]);
  lower_rad = last.lower_rad + f * (last.lower_rad - prev.lower_rad);
  hip_rad = last.hip_rad + f * (last.hip_rad - prev.hip_rad);
}

// Records the legs read at a new time (0: at this step) as new samples.
void record_samples(OdometryState& o, const VelocityInput& in, const std::array<Vec3f, kNumLegs>& paw_m,
                    const std::array<float, kNumLegs>& lower_rad, const std::array<float, kNumLegs>& hip_rad) {
  for (int i = 0; i < kNumLegs; ++i) {
    const uint64_t read_us = in.angle_read_us[i] != 0 ? in.angle_read_us[i] : in.time_us;
    if (o.sample_count[i] != 0 && read_us == o.sample[i].time_us) continue;
    o.sample_prev[i] = o.sample[i];
    o.sample[i] = {paw_m[i], lower_rad[i], hip_rad[i], read_us};
    if (o.sample_count[i] < 2) ++o.sample_count[i];
  }
}

// Leg odometry: velocity of the body origin and yaw rate from the stance paws' motion in
// the body frame. A paw rolling on the ground without slipping has its centre moving at
// w_lower x (r z) in the world: the body moves at v = -dp/dt - w x p + w_lower x (r z), with
// w_lower = w + d(hip)/dt x + sigma * d(upper + knee)/dt y (the lower leg's angle in servo space;
// the hip turns the leg about x, the upper and knee axes about y): fore-aft the paw rolls with
// the lower leg's pitch, sideways with the hip's abduction.
void odometry_step(const ControllerParams& p, OdometryState& o, const VelocityInput& in, float tau_s) {
  const std::array<float, kNumJoints> q = joint_from_servo(in.servo_measured_rad);
  std::array<Vec3f, kNumLegs> paw{};
  std::array<bool, kNumLegs> stance{};
  bool finite = true;
  for (int i = 0; i < kNumLegs; ++i) {
    paw[i] = leg_fk(p.leg[i], {q[3 * i], q[3 * i + 1], q[3 * i + 2]});
    finite = finite && std::isfinite(paw[i][0]) && std::isfinite(paw[i][1]) && std::isfinite(paw[i][2]);
    stance[i] = in.contact[i] && !in.in_swing[i];
  }
  if (!finite) return;
  std::array<float, kNumLegs> lower{}, hip{};
  for (int i = 0; i < kNumLegs; ++i) {
    lower[i] = in.servo_measured_rad[3 * i + 2];
    hip[i] = q[3 * i];
  }
  record_samples(o, in, paw, lower, hip);
  for (int i = 0; i < kNumLegs; ++i) {
    sampled_paw(o, i, p.velocity.odom_sample_gap_us, in.time_us, paw[i], lower[i], hip[i]);
  }

  // Paw velocities of the legs in stance now and at the previous step.
  float ux[kNumLegs], uy[kNumLegs], px[kNumLegs], py[kNumLegs];
  int n = 0;
  const float r_m = p.velocity.paw_radius_m;
  const float wx = in.imu_ok ? in.gyro_radps[0] : 0.0f, wy = in.imu_ok ? in.gyro_radps[1] : 0.0f;
  if (o.have_prev && in.dt_s > 0.0f) {
    for (int i = 0; i < kNumLegs; ++i) {
      if (!(stance[i] && o.stance_prev[i])) continue;
      const float lower_radps = (lower[i] - o.lower_prev_rad[i]) / in.dt_s;
      const float hip_radps = p.velocity.odom_sideways_roll ? (hip[i] - o.hip_prev_rad[i]) / in.dt_s : 0.0f;
      const float pitch_radps = wy + p.leg[i].pitch_axis_sign * lower_radps;  // the lower leg's, about y
      const float roll_radps = wx + hip_radps;                                // ... and about x
      ux[n] = -(paw[i][0] - o.paw_prev_m[i][0]) / in.dt_s + pitch_radps * r_m - wy * paw[i][2];
      uy[n] = -(paw[i][1] - o.paw_prev_m[i][1]) / in.dt_s - roll_radps * r_m + wx * paw[i][2];
      px[n] = paw[i][0];
      py[n] = paw[i][1];
      ++n;
    }
  }
  o.paw_prev_m = paw;
  o.lower_prev_rad = lower;
  o.hip_prev_rad = hip;
  o.stance_prev = stance;
  o.have_prev = true;

  // Yaw rate: the gyro's when the IMU is valid, else the rigid motion fitted to the paws.
  float wz_radps = o.yaw_rate_radps;
  float mx = 0, my = 0, mux = 0, muy = 0;
  for (int k = 0; k < n; ++k) {
    mx += px[k] / n, my += py[k] / n, mux += ux[k] / n, muy += uy[k] / n;
  }
  if (in.imu_ok) {
    wz_radps = in.gyro_radps[2];
  } else if (n >= 2) {
    float num = 0, den = 0;
    for (int k = 0; k < n; ++k) {
      const float dx = px[k] - mx, dy = py[k] - my;
      num += dx * (uy[k] - muy) - dy * (ux[k] - mux);
      den += dx * dx + dy * dy;
    }
    if (den > kMinPawSpread_m2) wz_radps = num / den;
  }

  // Filter (first order, time constant tau_s) the samples; hold without stance legs.
  const float a = lowpass_gain(in.dt_s, tau_s);
  if (n >= 1) {
    const float vx = mux + wz_radps * my;  // v = u - w x p at the mean paw
    const float vy = muy - wz_radps * mx;
    o.vx_mps += a * (vx - o.vx_mps);
    o.vy_mps += a * (vy - o.vy_mps);
  }
  if (in.imu_ok || n >= 2) o.yaw_rate_radps += a * (wz_radps - o.yaw_rate_radps);

  // Heading: the IMU's, else integrated from the yaw rate.
  if (in.imu_ok) {
    o.yaw_rad = in.imu_yaw_rad;
    o.yaw_valid = true;
  } else {
    o.yaw_rad = wrap_pi(o.yaw_rad + o.yaw_rate_radps * in.dt_s);
  }
}

// Trimmed stride on one axis: the commanded speed plus the PI correction on the error of the
// measured speed against `err_ref_mps` (the command, or the command low-passed like the
// odometry), bounded by the legs' reach and the trim limits; the integral is held back while
// the stride saturates.
float trim_axis(const VelocityParams& v, float ref_mps, float err_ref_mps, float meas_mps, float stance_time_s,
                float max_step_m, float dt_s, float& integral_mps) {
  const float e = err_ref_mps - meas_mps;
  const float max_trim_mps = v.max_trim_ratio * std::fabs(ref_mps) + v.max_trim_mps;
  integral_mps = clampf(integral_mps + v.speed_ki_per_s * e * dt_s, -max_trim_mps, max_trim_mps);
  const float trim_mps = clampf(v.speed_kp * e + integral_mps, -max_trim_mps, max_trim_mps);
  const float step_m = (ref_mps + trim_mps) * stance_time_s;
  const float bounded_m = clampf(step_m, -max_step_m, max_step_m);
  // Anti-windup: the integral never asks for more than the bounded stride gives.
  if (bounded_m != step_m)
    integral_mps = clampf(bounded_m / stance_time_s - ref_mps - v.speed_kp * e, -max_trim_mps, max_trim_mps);
  return bounded_m;
}

}  // namespace

Vec3f leg_fk(const LegGeometry& g, const Vec3f& q) {
  // Sagittal chain in the hip link frame, then the hip rotation about x (ik.cpp's model).
  const float s = g.pitch_axis_sign;
  const float x = g.upper_m * std::sin(q[1]) + g.lower_m * std::sin(q[1] + q[2]);
  const float z = -g.upper_m * std::cos(q[1]) - g.lower_m * std::cos(q[1] + q[2]);
  const float lx = -s * x, ly = g.hip_link_m, lz = z;
  const float c0 = std::cos(q[0]), s0 = std::sin(q[0]);
  return {g.hip_pos_body_m[0] + lx, g.hip_pos_body_m[1] + c0 * ly - s0 * lz, g.hip_pos_body_m[2] + s0 * ly + c0 * lz};
}

VelocityCommand commanded_velocity(const GaitParams& p, GaitType type, bool walking, const GaitCommand& gc,
                                   const std::array<std::array<float, 2>, kNumLegs>& neutral_xy_m) {
  VelocityCommand c;
  if (!walking || type == GaitType::kGiveHand) return c;
  float sx = gc.step_x_m, sy = gc.step_y_m;
  if (type == GaitType::kWalk) {
    sx = clampf(sx, -p.walk_max_step_back_m, p.walk_max_step_fwd_m);
    sy = clampf(sy, -p.walk_max_step_y_m, p.walk_max_step_y_m);
  }
  const float t_s = stance_s(p, type);
  const float r_m = mean_paw_radius_m(neutral_xy_m);
  c.vx_mps = sx / t_s;
  c.vy_mps = gc.side_rotation ? 0.0f : sy / t_s;
  c.yaw_rate_radps = gc.side_rotation && r_m > 0.0f ? sy / r_m / t_s : 0.0f;
  return c;
}

void velocity_init(VelocityState& s) {
  s = VelocityState{};
}

void velocity_step(const ControllerParams& p, VelocityState& s, const VelocityInput& in, const VelocityCommand& ref,
                   GaitCommand& gc) {
  const VelocityParams& v = p.velocity;
  odometry_step(p, s.odom, in, v.odom_filter_tau_s);

  // Acts only while a cyclic gait runs on a normal link; otherwise everything resets, so a
  // stop, a link hold or loss leaves nothing wound up.
  const bool run = v.enabled && in.walking && in.normal && in.gait_type != GaitType::kGiveHand;
  if (!run) {
    s.running = false;
    s.trim_x_mps = s.trim_y_mps = s.turn_i_radps = 0.0f;
    s.ref_x_mps = s.ref_y_mps = s.ref_yaw_rate_radps = 0.0f;
    s.heading_ref_rad = s.odom.yaw_rad;
    s.turning = false;
    return;
  }
  if (!s.running) {
    s.running = true;
    s.running_since_us = in.time_us;
    s.heading_ref_rad = s.odom.yaw_rad;
  }
  // The integrals start once the gait has settled into its stride.
  const bool settled = in.time_us - s.running_since_us >= v.settle_us;
  const float dt_s = settled ? in.dt_s : 0.0f;
  const float t_s = stance_s(p.gait, in.gait_type);
  const bool walk = in.gait_type == GaitType::kWalk;

  // The command through the odometry's low-pass: while the stick ramps the odometry lags
  // the command by the filter (0.4 s) and the body's own speed-up, and an error against the
  // command itself winds the trim up to its bound (the full-stick trot then overreaches).
  const float a = lowpass_gain(in.dt_s, v.odom_filter_tau_s);
  s.ref_x_mps += a * (ref.vx_mps - s.ref_x_mps);
  s.ref_y_mps += a * (ref.vy_mps - s.ref_y_mps);
  s.ref_yaw_rate_radps += a * (ref.yaw_rate_radps - s.ref_yaw_rate_radps);
  const float err_ref_x = v.speed_ref_filtered ? s.ref_x_mps : ref.vx_mps;
  const float err_ref_y = v.speed_ref_filtered ? s.ref_y_mps : ref.vy_mps;

  // Speed: fore-aft always, sideways unless the sideways stride turns the body; in the trots,
  // and in the walk only with walk_speed. The walk renews its stride one leg at a time, a
  // stride reaches every leg only after a whole cycle (2.5 s), and it leans the body over
  // its paws by design (up to 0.3 m/s sideways): a PI on the odometry chases the lean with
  // sideways strides and swings the fore-aft stride between 0 and its bound.
  // While the reach-aware levelling is cut (a climb where the legs cannot reach both the
  // levelled stance and the stride), the stride yields: at most the stick's, so the trim does
  // not take the reach the levelling needs (the body would pitch with the slope).
  // On a slope steeper than slope_yield_rad the stride yields too: down a ramp the stance paws
  // slide downhill (the odometry reads about half the body's speed) and up one the levelling
  // needs the legs' reach, so a lengthened stride tilts the body with the slope. With
  // slope_yield_up off a climb (the ground rising in the commanded direction) does not yield
  // to the slope; the reach yield then keeps the reach the levelling needs.
  const bool climbing = -in.ground_pitch_rad * ref.vx_mps > 0.0f;
  const bool on_slope = std::fabs(in.ground_pitch_rad) > v.slope_yield_rad && (v.slope_yield_up || !climbing);
  const bool yield = (v.yield_reach && in.reach_limited) || on_slope;
  if (!walk || v.walk_speed) {
    float max_x_m =
        walk ? (ref.vx_mps >= 0.0f ? p.gait.walk_max_step_fwd_m : p.gait.walk_max_step_back_m) : v.max_step_x_m;
    if (yield) max_x_m = std::min(max_x_m, std::fabs(ref.vx_mps) * t_s);
    gc.step_x_m =
        trim_axis(v, ref.vx_mps, err_ref_x, settled ? s.odom.vx_mps : err_ref_x, t_s, max_x_m, dt_s, s.trim_x_mps);
    if (!gc.side_rotation) {
      float max_y_m = walk ? p.gait.walk_max_step_y_m : v.max_step_y_m;
      if (yield) max_y_m = std::min(max_y_m, std::fabs(ref.vy_mps) * t_s);
      gc.step_y_m =
          trim_axis(v, ref.vy_mps, err_ref_y, settled ? s.odom.vy_mps : err_ref_y, t_s, max_y_m, dt_s, s.trim_y_mps);
    }
  } else {
    s.trim_x_mps = s.trim_y_mps = 0.0f;
  }

  // Heading: a commanded turn moves the reference at the commanded rate; when the turn
  // command returns to zero the heading of that moment is held. PI on the heading error,
  // the error bounded so a turn the legs cannot follow winds nothing up.
  // With the filtered reference the turn's reference rate takes the odometry's low-pass too:
  // the gait takes a new turn at each segment start, so the body follows a turn command's
  // ramp a stride late, and a reference moving at the commanded rate from the first step
  // winds up an error the loop then turns off with extra stride turn (paw slip).
  const bool turning = ref.yaw_rate_radps != 0.0f;
  const float ref_rate_radps = v.speed_ref_filtered ? s.ref_yaw_rate_radps : ref.yaw_rate_radps;
  if (turning) {
    s.heading_ref_rad = wrap_pi(s.heading_ref_rad + ref_rate_radps * in.dt_s);
  } else if (s.turning) {
    s.heading_ref_rad = s.odom.yaw_rad;
  }
  s.turning = turning;
  float e_rad = wrap_pi(s.heading_ref_rad - s.odom.yaw_rad);
  if (std::fabs(e_rad) > v.max_heading_error_rad) {
    e_rad = std::copysign(v.max_heading_error_rad, e_rad);
    s.heading_ref_rad = wrap_pi(s.odom.yaw_rad + e_rad);
  }
  // The gains are per stride: the gait takes a turn at each segment start and a stance pair
  // turns the body by it over its stance, so the part of the error corrected per stride is
  // the same for every gait's timing (a rate gain corrects 50 % more per stride at 0.6 s of
  // stance than at 0.4 s and overshoots the short trot while under-correcting the classic one).
  const float kp_per_s = v.heading_kp_per_stride / t_s;
  const float ki_per_s2 = v.heading_ki_per_stride2 / (t_s * t_s);
  s.turn_i_radps = clampf(s.turn_i_radps + ki_per_s2 * e_rad * dt_s, -v.max_turn_radps, v.max_turn_radps);
  const float turn_radps = clampf(kp_per_s * e_rad + s.turn_i_radps, -v.max_turn_radps, v.max_turn_radps);
  gc.turn_rad = turn_radps * t_s;
}

}  // namespace hyperdog::controller
