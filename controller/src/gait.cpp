// Gait generator. Each leg runs segments from where the paw is (swing: lift-off point ->
// +stride/2 with a lift; stance: the paw moves back with the body command), so starting,
// stopping and gait changes never jump. Phase = integer microseconds. With touchdown matching
// a swing leaves and lands with the stance velocity and a contact can end it early; without
// it both are linear segments (stance: touch-down point -> -stride/2).
#include "hyperdog/controller/gait.hpp"

#include <algorithm>
#include <cmath>

#include "hyperdog/controller/scalar.hpp"

namespace hyperdog::controller {
namespace {

constexpr float kPi = 3.14159265f;
constexpr float kReachedTolerance_m = 1e-5f;

// Move `v` toward `target` by at most `max_step`.
float approach(float v, float target, float max_step) {
  return v + clampf(target - v, -max_step, max_step);
}

// Phase within the cycle of the running gait [us].
uint32_t cycle_phase_us(const GaitSchedule& sch, uint64_t t0_us, uint64_t time_us) {
  return static_cast<uint32_t>((time_us - t0_us + sch.start_phase_us) % sch.cycle_us);
}

// Walk gait: sideways body shift for a phase (toward the left legs while right legs swing).
float walk_lean_m(const GaitParams& p, uint32_t phase_us) {
  const uint32_t slot_us = p.walk_base_cycle_us / 4;
  const uint32_t lean_us = p.walk_lean_us;
  const float a = p.walk_lean_m;
  if (phase_us < lean_us) return -a * std::cos(kPi * static_cast<float>(phase_us) / lean_us);
  if (phase_us < lean_us + 2 * slot_us) return a;
  if (phase_us < 2 * lean_us + 2 * slot_us) {
    const uint32_t t_us = phase_us - lean_us - 2 * slot_us;
    return a * std::cos(kPi * static_cast<float>(t_us) / lean_us);
  }
  return -a;
}

// Stride vector of a leg: straight, sideways, or tangential (turning on the spot).
// `turn_rad` adds a turn about the body origin to either.
std::array<float, 2> stride_m(const GaitCommand& cmd, const std::array<float, 2>& n, float yaw_per_stride_rad) {
  if (cmd.turn_rad == 0.0f) {
    if (!cmd.side_rotation) return {cmd.step_x_m, cmd.step_y_m};
    return {cmd.step_x_m - yaw_per_stride_rad * n[1], yaw_per_stride_rad * n[0]};
  }
  const float yaw_rad = cmd.turn_rad + (cmd.side_rotation ? yaw_per_stride_rad : 0.0f);
  const float y_m = cmd.side_rotation ? 0.0f : cmd.step_y_m;
  return {cmd.step_x_m - yaw_rad * n[1], y_m + yaw_rad * n[0]};
}

// Cubic Hermite from p0 (slope m0) to p1 (slope m1), slopes per unit of u in [0, 1].
float hermite(float p0, float m0, float p1, float m1, float u) {
  const float u2 = u * u, u3 = u2 * u;
  return (2.0f * u3 - 3.0f * u2 + 1.0f) * p0 + (u3 - 2.0f * u2 + u) * m0 + (-2.0f * u3 + 3.0f * u2) * p1 +
         (u3 - u2) * m1;
}

// Matched swing lift over the flight, u in [0, 1]: up as a sine, down as a half cosine to
// `end_m` (the height the settle comes down from), so it arrives there without vertical speed.
float matched_lift(float lift_m, float end_m, float u) {
  if (u < 0.5f) return lift_m * std::sin(kPi * u);
  return end_m + (lift_m - end_m) * 0.5f * (1.0f + std::cos(2.0f * kPi * (u - 0.5f)));
}

// Position of a leg's segment at `time_us` (z from the swing's lift). A matched swing is a
// cubic in x and y that leaves and lands with the stance velocity `v_mps`; a matched stance
// is integrated step by step (step_cyclic_legs), so its position is the leg's offset.
Vec3f eval_segment(const GaitLegState& l, uint64_t time_us) {
  if (!l.moving) return {l.start_m[0], l.start_m[1], l.z_start_m};
  if (l.matched && !l.in_swing) return l.offset_m;
  float u = 1.0f;
  if (l.end_us > l.begin_us && time_us < l.end_us) {
    u = static_cast<float>(time_us - l.begin_us) / static_cast<float>(l.end_us - l.begin_us);
  }
  if (l.matched) {
    // The flight: a cubic to the point the settle starts from; then the settle: with the
    // stance velocity, straight down from a fraction of the lift to the ground.
    const uint64_t flight_end_us = l.end_us - l.settle_us;
    const float settle_s = static_cast<float>(l.settle_us) * 1e-6f;
    const float settle_z_m = l.settle_us > 0 ? l.settle_lift * l.lift_m : 0.0f;
    const float ex = l.target_m[0] - l.v_mps[0] * settle_s, ey = l.target_m[1] - l.v_mps[1] * settle_s;
    if (time_us >= flight_end_us || flight_end_us <= l.begin_us) {
      const uint64_t t_us = std::min(time_us, l.end_us);
      const float since_s = t_us > flight_end_us ? static_cast<float>(t_us - flight_end_us) * 1e-6f : 0.0f;
      const float w = settle_s > 0.0f ? since_s / settle_s : 1.0f;
      return {ex + l.v_mps[0] * since_s, ey + l.v_mps[1] * since_s, settle_z_m * (1.0f - w)};
    }
    const float flight_s = static_cast<float>(flight_end_us - l.begin_us) * 1e-6f;
    const float uf = static_cast<float>(time_us - l.begin_us) / static_cast<float>(flight_end_us - l.begin_us);
    const float mx = l.v_mps[0] * flight_s, my = l.v_mps[1] * flight_s;
    const float x = hermite(l.start_m[0], mx, ex, mx, uf);
    const float y = hermite(l.start_m[1], my, ey, my, uf);
    return {x, y, l.z_start_m * (1.0f - uf) + matched_lift(l.lift_m, settle_z_m, uf)};
  }
  // A swing's progress along the stride eased toward a smoothstep (lift first, land vertically).
  const float ux = l.in_swing ? u + l.ease * (u * u * (3.0f - 2.0f * u) - u) : u;
  const float x = l.start_m[0] + (l.target_m[0] - l.start_m[0]) * ux;
  const float y = l.start_m[1] + (l.target_m[1] - l.start_m[1]) * ux;
  const float z = (l.in_swing && u < 1.0f) ? l.lift_m * std::sin(kPi * u) : 0.0f;
  return {x, y, z};
}

// Freeze a leg where it is (no further motion until a new segment starts); a matched leg
// keeps its height (a paw that landed early on something higher stays on it).
void hold_leg(GaitLegState& l) {
  l.start_m = {l.offset_m[0], l.offset_m[1]};
  l.z_start_m = l.matched ? l.offset_m[2] : 0.0f;
  l.offset_m[2] = l.z_start_m;
  l.moving = false;
  l.in_swing = false;
  l.landed_early = false;
}

// Cyclic gaits, linear segments: start segments on schedule changes.
void step_linear_legs(const GaitParams& p, GaitState& s, const GaitCommand& cmd,
                      const std::array<std::array<float, 2>, kNumLegs>& neutral_xy_m, float yaw_per_stride_rad,
                      uint64_t time_us) {
  const GaitSchedule sch = gait_schedule(p, s.gait_type);
  const uint32_t phase_us = cycle_phase_us(sch, s.t0_us, time_us);
  for (int i = 0; i < kNumLegs; ++i) {
    GaitLegState& l = s.leg[i];
    const uint32_t rel_us = (phase_us + sch.cycle_us - sch.swing_start_us[i]) % sch.cycle_us;
    const bool want_swing = rel_us < sch.swing_us;
    const Vec3f now_m = eval_segment(l, time_us);
    // A matched stance (the touchdowns were matched until now) goes on as a linear one from
    // where its paw is; a matched swing ends as it began.
    const bool matched_stance = l.matched && !l.in_swing;
    if (!l.moving || want_swing != l.in_swing || matched_stance) {
      const std::array<float, 2> stride = stride_m(cmd, neutral_xy_m[i], yaw_per_stride_rad);
      const float sign = want_swing ? 0.5f : -0.5f;
      const uint32_t left_us = want_swing ? sch.swing_us - rel_us : sch.cycle_us - rel_us;
      l.in_swing = want_swing;
      l.moving = true;
      l.matched = false;
      l.begin_us = time_us;
      l.end_us = time_us + left_us;
      l.start_m = {now_m[0], now_m[1]};
      l.target_m = {sign * stride[0], sign * stride[1]};
      l.lift_m = cmd.swing_height_m;
      l.ease = want_swing ? p.swing_ease : 0.0f;
    }
    // A linear swing's landing point follows the placement (a matched swing lands as planned);
    // the stance after it starts from where the paw landed.
    if (l.in_swing && !l.matched) {
      l.target_m[1] += cmd.placement_y_m - l.placed_y_m;
      l.placed_y_m = cmd.placement_y_m;
    } else {
      l.placed_y_m = 0.0f;
    }
    l.offset_m = eval_segment(l, time_us);
  }
}

// Cyclic gaits, matched touchdown: every stance paw moves with the commanded body velocity
// (all of them alike, so they agree with one rigid body motion); a swing leaves and lands with
// that velocity; a contact in the swing's descent is an early touchdown.
void step_matched_legs(const GaitParams& p, GaitState& s, const GaitCommand& cmd,
                       const std::array<std::array<float, 2>, kNumLegs>& neutral_xy_m, float yaw_per_stride_rad,
                       uint64_t time_us, float dt_s) {
  const GaitSchedule sch = gait_schedule(p, s.gait_type);
  const uint32_t phase_us = cycle_phase_us(sch, s.t0_us, time_us);
  const float stance_s = static_cast<float>(sch.cycle_us - sch.swing_us) * 1e-6f;
  for (int i = 0; i < kNumLegs; ++i) {
    GaitLegState& l = s.leg[i];
    const uint32_t rel_us = (phase_us + sch.cycle_us - sch.swing_start_us[i]) % sch.cycle_us;
    const bool want_swing = rel_us < sch.swing_us;
    const std::array<float, 2> stride = stride_m(cmd, neutral_xy_m[i], yaw_per_stride_rad);
    const std::array<float, 2> v_mps = {-stride[0] / stance_s, -stride[1] / stance_s};
    const bool stance_running = l.moving && l.matched && !l.in_swing;

    // Where the paw is now: a running stance advances by this step's motion. A stance heading
    // to an end more than touchdown_max_stance_gap_m off its lift-off point -stride/2 (it
    // touched down elsewhere: the stick reversed during the swing, or the gait started mid
    // stance) closes the excess over the time left, so stance paws stay within the stride of
    // their neutral points; nearer ends (the stick ramping) keep the body velocity.
    Vec3f now_m = eval_segment(l, time_us);
    if (stance_running) {
      now_m[0] += v_mps[0] * dt_s;
      now_m[1] += v_mps[1] * dt_s;
      if (time_us < l.end_us) {
        const float left_s = static_cast<float>(l.end_us - time_us) * 1e-6f;
        const float k = dt_s / (left_s + dt_s);
        const float max_gap_m = p.touchdown_max_stance_gap_m;
        for (int a = 0; a < 2; ++a) {
          const float gap_m = -0.5f * stride[a] - (now_m[a] + v_mps[a] * left_s);
          now_m[a] += k * (gap_m - clampf(gap_m, -max_gap_m, max_gap_m));
        }
      }
    }

    // A linear swing under way when the touchdowns turn matched ends as it began (restarted
    // mid-air, it would rise again and land in what is left of the swing); a linear stance
    // goes on as a matched one from where its paw is.
    const bool in_swing_window = l.in_swing || l.landed_early;
    const bool linear_stance = !l.matched && !l.in_swing;
    if (!l.moving || linear_stance || want_swing != in_swing_window) {
      // A new segment from where the paw is.
      const uint32_t left_us = want_swing ? sch.swing_us - rel_us : sch.cycle_us - rel_us;
      l.in_swing = want_swing;
      l.landed_early = false;
      l.moving = true;
      l.matched = true;
      l.begin_us = time_us;
      l.end_us = time_us + left_us;
      l.start_m = {now_m[0], now_m[1]};
      l.z_start_m = now_m[2];
      l.target_m = {0.5f * stride[0], 0.5f * stride[1]};
      l.v_mps = v_mps;
      l.lift_m = cmd.swing_height_m;
      l.settle_us = want_swing ? std::min(p.touchdown_settle_us, left_us / 2) : 0;
      l.settle_lift = p.touchdown_settle_lift;
    } else if (l.in_swing && l.matched && p.touchdown_from_contact && cmd.contact[i] && l.end_us > l.begin_us &&
               static_cast<float>(time_us - l.begin_us) >=
                   p.touchdown_min_swing * static_cast<float>(l.end_us - l.begin_us)) {
      // Early touchdown: a stance from here until the scheduled lift-off.
      l.in_swing = false;
      l.landed_early = true;
      l.begin_us = time_us;
      l.end_us = time_us + (sch.swing_us - rel_us) + (sch.cycle_us - sch.swing_us);
      l.start_m = {now_m[0], now_m[1]};
      l.z_start_m = now_m[2];
    }

    if (l.in_swing) {
      l.offset_m = eval_segment(l, time_us);
    } else {
      // Stance: the paw's height blends from its touchdown height to 0 by the lift-off.
      float left = 0.0f;
      if (l.end_us > l.begin_us && time_us < l.end_us) {
        left = static_cast<float>(l.end_us - time_us) / static_cast<float>(l.end_us - l.begin_us);
      }
      l.offset_m = {now_m[0], now_m[1], l.z_start_m * left};
    }
  }
}

// Stopping: swinging legs finish their swing, then hold; stance legs already hold.
void step_stopping_legs(GaitState& s, uint64_t time_us) {
  for (GaitLegState& l : s.leg) {
    l.offset_m = eval_segment(l, time_us);
    if (l.in_swing && time_us >= l.end_us) hold_leg(l);
  }
}

// Give hand: shift the body off FR, then FR follows the stride command in the air.
void step_give_hand(const GaitParams& p, GaitState& s, const GaitCommand& cmd, float dt_s) {
  GaitLegState& fr = s.leg[kLegFR];
  const bool giving = s.mode == GaitMode::kGiveHand;
  const float hand_x = fr.start_m[0], hand_y = fr.start_m[1];
  const bool paw_home = std::fabs(fr.offset_m[0] - hand_x) < kReachedTolerance_m &&
                        std::fabs(fr.offset_m[1] - hand_y) < kReachedTolerance_m &&
                        fr.offset_m[2] < kReachedTolerance_m;

  // Body shift: toward the give-hand lean while giving, back to 0 once the paw is home.
  const float gx = (giving || !paw_home) ? p.give_hand_shift_x_m : 0.0f;
  const float gy = (giving || !paw_home) ? p.give_hand_shift_y_m : 0.0f;
  const float max_shift_m = p.shift_return_rate_mps * dt_s;
  s.shift_x_m = approach(s.shift_x_m, gx, max_shift_m);
  s.shift_y_m = approach(s.shift_y_m, gy, max_shift_m);
  const bool shifted = std::fabs(s.shift_x_m - p.give_hand_shift_x_m) < kReachedTolerance_m &&
                       std::fabs(s.shift_y_m - p.give_hand_shift_y_m) < kReachedTolerance_m;

  // FR paw: follows the stride command once the body is shifted, else goes home.
  Vec3f target = {hand_x, hand_y, 0.0f};
  if (giving && shifted) {
    target = {hand_x + p.give_hand_reach * cmd.step_x_m, hand_y + p.give_hand_reach * cmd.step_y_m, p.give_hand_lift_m};
  }
  const float dx = target[0] - fr.offset_m[0], dy = target[1] - fr.offset_m[1];
  const float dz = target[2] - fr.offset_m[2];
  const float dist_m = std::sqrt(dx * dx + dy * dy + dz * dz);
  const float max_move_m = p.give_hand_paw_rate_mps * dt_s;
  const float k = dist_m > max_move_m ? max_move_m / dist_m : 1.0f;
  fr.offset_m = {fr.offset_m[0] + k * dx, fr.offset_m[1] + k * dy, fr.offset_m[2] + k * dz};
  fr.in_swing = dist_m > kReachedTolerance_m || fr.offset_m[2] > kReachedTolerance_m;

  // Done: paw home and body back.
  if (!giving && paw_home && s.shift_x_m == 0.0f && s.shift_y_m == 0.0f) {
    fr.offset_m = target;
    fr.in_swing = false;
    s.mode = GaitMode::kStopped;
  }
}

}  // namespace

GaitSchedule gait_schedule(const GaitParams& p, GaitType type) {
  GaitSchedule sch;
  if (type == GaitType::kWalk) {
    const uint32_t slot_us = p.walk_base_cycle_us / 4;
    const uint32_t lean_us = p.walk_lean_us;
    sch.cycle_us = p.walk_base_cycle_us + 2 * lean_us;
    sch.swing_us = p.walk_swing_us;
    // BR, FR after the first lean; BL, FL after the second.
    sch.swing_start_us[kLegBR] = lean_us;
    sch.swing_start_us[kLegFR] = lean_us + slot_us;
    sch.swing_start_us[kLegBL] = 2 * lean_us + 2 * slot_us;
    sch.swing_start_us[kLegFL] = 2 * lean_us + 3 * slot_us;
    sch.start_phase_us = lean_us / 2;  // mid first lean: the shift profile is 0 there
    return sch;
  }
  const bool short_swing = type == GaitType::kShortTrot;
  sch.cycle_us = short_swing ? p.short_trot_cycle_us : p.trot_cycle_us;
  sch.swing_us = short_swing ? p.short_trot_swing_us : p.trot_swing_us;
  // FR + BL, then FL + BR half a cycle later.
  sch.swing_start_us = {0, sch.cycle_us / 2, sch.cycle_us / 2, 0};
  sch.start_phase_us = 0;
  return sch;
}

bool gait_rest_step(const GaitParams& p, GaitRestState& s, const GaitCommand& stick, uint64_t time_us) {
  const bool centred = p.rest_touchdowns && stick.walk && is_trot(stick.gait_type) &&
                       std::fabs(stick.step_x_m) <= p.rest_max_stride_m &&
                       std::fabs(stick.step_y_m) <= p.rest_max_stride_m;
  if (centred && !s.centred) s.since_us = time_us;
  s.centred = centred;
  return centred && time_us - s.since_us >= p.rest_delay_us;
}

bool trot_matching_step(const GaitParams& p, const GaitCommand& stick, bool on) {
  if (!p.trot_matching || !stick.walk || stick.gait_type != GaitType::kTrot) return false;
  const float stride_m = std::max(std::fabs(stick.step_x_m), std::fabs(stick.step_y_m));
  return stride_m <= (on ? p.trot_matching_off_stride_m : p.trot_matching_on_stride_m);
}

GaitParams rest_gait_params(const GaitParams& p, GaitType type) {
  GaitParams r = p;
  r.touchdown_matching = true;
  const float swing_us = static_cast<float>(gait_schedule(p, type).swing_us);
  r.touchdown_settle_us = static_cast<uint32_t>(p.rest_settle * swing_us + 0.5f);
  r.trot_balance_shift = std::max(p.trot_balance_shift, p.rest_balance_shift);
  return r;
}

void gait_init(GaitState& s) {
  s = GaitState{};
}

void gait_step(const GaitParams& p, GaitState& s, const GaitCommand& cmd_in,
               const std::array<std::array<float, 2>, kNumLegs>& neutral_xy_m, uint64_t now_us, GaitOutput& out) {
  // Frame hold: a running or stopping cyclic gait moves on only at t0 + k x frame_hold_us, so
  // a PWM frame of that period carries each output once whatever its phase to the gait.
  uint64_t time_us = now_us;
  const bool cyclic = s.mode == GaitMode::kWalking || s.mode == GaitMode::kStopping;
  if (p.frame_hold_us > 0 && cyclic && now_us >= s.t0_us) {
    time_us = s.t0_us + (now_us - s.t0_us) / p.frame_hold_us * p.frame_hold_us;
    if (time_us == s.held_us) {
      out = s.held_out;
      return;
    }
  }
  // The walk gait's strides stay where its lean keeps the centre of mass supported.
  GaitCommand cmd = cmd_in;
  if (s.gait_type == GaitType::kWalk || (s.mode == GaitMode::kStopped && cmd.gait_type == GaitType::kWalk)) {
    cmd.step_x_m = clampf(cmd.step_x_m, -p.walk_max_step_back_m, p.walk_max_step_fwd_m);
    cmd.step_y_m = clampf(cmd.step_y_m, -p.walk_max_step_y_m, p.walk_max_step_y_m);
  }
  const float dt_s = time_us > s.last_us ? static_cast<float>(time_us - s.last_us) * 1e-6f : 0.0f;
  s.last_us = time_us;
  const bool want_cyclic = cmd.walk && cmd.gait_type != GaitType::kGiveHand;
  const bool want_hand = cmd.walk && cmd.gait_type == GaitType::kGiveHand;

  // Turning on the spot: yaw per stride so that the mean paw moves by step_y.
  float r_sum_m = 0.0f;
  for (const auto& n : neutral_xy_m) r_sum_m += std::sqrt(n[0] * n[0] + n[1] * n[1]);
  const float yaw_per_stride_rad = r_sum_m > 0.0f ? cmd.step_y_m / (r_sum_m / kNumLegs) : 0.0f;

  // Mode transitions.
  switch (s.mode) {
    case GaitMode::kStopped:
      if (want_cyclic) {
        s.mode = GaitMode::kWalking;
        s.gait_type = cmd.gait_type;
        s.t0_us = time_us;
        for (GaitLegState& l : s.leg) hold_leg(l);
      } else if (want_hand) {
        s.mode = GaitMode::kGiveHand;
        s.gait_type = GaitType::kGiveHand;
        for (GaitLegState& l : s.leg) hold_leg(l);
      }
      break;
    case GaitMode::kWalking:
      if (!want_cyclic || cmd.gait_type != s.gait_type) {
        s.mode = GaitMode::kStopping;
        for (GaitLegState& l : s.leg) {
          if (!l.in_swing) hold_leg(l);
        }
      }
      break;
    case GaitMode::kGiveHand:
      if (!want_hand) s.mode = GaitMode::kGiveHandEnd;
      break;
    case GaitMode::kGiveHandEnd:
      if (want_hand) s.mode = GaitMode::kGiveHand;
      break;
    case GaitMode::kStopping:
      break;
  }

  // Legs.
  bool any_swing = false;
  if (s.mode == GaitMode::kWalking && p.touchdown_matching) {
    step_matched_legs(p, s, cmd, neutral_xy_m, yaw_per_stride_rad, time_us, dt_s);
  } else if (s.mode == GaitMode::kWalking) {
    step_linear_legs(p, s, cmd, neutral_xy_m, yaw_per_stride_rad, time_us);
  } else if (s.mode == GaitMode::kStopping) {
    step_stopping_legs(s, time_us);
  } else if (s.mode == GaitMode::kGiveHand || s.mode == GaitMode::kGiveHandEnd) {
    step_give_hand(p, s, cmd, dt_s);
  }
  for (const GaitLegState& l : s.leg) any_swing = any_swing || l.in_swing;
  if (s.mode == GaitMode::kStopping && !any_swing) s.mode = GaitMode::kStopped;

  // Body shift of the cyclic gaits: the walk gait's lean; back to 0 otherwise.
  const bool hand = s.mode == GaitMode::kGiveHand || s.mode == GaitMode::kGiveHandEnd;
  if (!hand) {
    const float max_return_m = p.shift_return_rate_mps * dt_s;
    // The walk gait (statically stable) carries the centre of mass over the middle of the
    // support fore-aft and leans it sideways before each pair of single-leg swings.
    const bool walk = s.mode == GaitMode::kWalking && s.gait_type == GaitType::kWalk;
    if (walk) s.shift_x_m = approach(s.shift_x_m, p.balance_shift_x_m, max_return_m);
    // The trots can hold (a fraction of) the same fore-aft shift: the centre of mass then lies
    // on the diagonal of the two stance paws.
    const bool trot = s.mode == GaitMode::kWalking && !walk;
    if (walk) {
      const GaitSchedule sch = gait_schedule(p, s.gait_type);
      const float lean_m = walk_lean_m(p, cycle_phase_us(sch, s.t0_us, time_us));
      s.shift_y_m = approach(s.shift_y_m, lean_m, p.walk_lean_rate_mps * dt_s);
    } else if (trot && p.trot_balance_shift > 0.0f) {
      s.shift_x_m = approach(s.shift_x_m, p.trot_balance_shift * p.balance_shift_x_m, max_return_m);
      s.shift_y_m = approach(s.shift_y_m, 0.0f, max_return_m);
    } else if (!(s.mode == GaitMode::kStopping && any_swing)) {
      s.shift_x_m = approach(s.shift_x_m, 0.0f, max_return_m);
      s.shift_y_m = approach(s.shift_y_m, 0.0f, max_return_m);
    }
  }

  // Output.
  for (int i = 0; i < kNumLegs; ++i) {
    out.paw_offset_m[i] = s.leg[i].offset_m;
    out.in_swing[i] = s.leg[i].in_swing;
  }
  out.shift_x_m = s.shift_x_m;
  out.shift_y_m = s.shift_y_m;
  out.walking = s.mode == GaitMode::kWalking;
  out.vx_mps = out.vy_mps = out.yaw_rate_radps = 0.0f;
  if (out.walking) {
    const GaitSchedule sch = gait_schedule(p, s.gait_type);
    const float stance_s = static_cast<float>(sch.cycle_us - sch.swing_us) * 1e-6f;
    out.vx_mps = cmd.step_x_m / stance_s;
    out.vy_mps = cmd.side_rotation ? 0.0f : cmd.step_y_m / stance_s;
    out.yaw_rate_radps = cmd.side_rotation ? yaw_per_stride_rad / stance_s : 0.0f;
  }
  s.held_us = time_us;
  s.held_out = out;
}

}  // namespace hyperdog::controller
