// The controller step: input checks, failsafes, teleop, gait, feedback, planner, IK, servos.
#include "hyperdog/controller/controller.hpp"

#include <algorithm>
#include <cmath>

#include "hyperdog/controller/level_reach.hpp"
#include "hyperdog/controller/scalar.hpp"
#include "hyperdog/controller/velocity_loop.hpp"

namespace hyperdog::controller {
namespace {

template <std::size_t N>
bool all_finite(const std::array<float, N>& v) {
  for (float x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

bool imu_finite(const Imu& imu) {
  return std::isfinite(imu.roll_rad) && std::isfinite(imu.pitch_rad) && std::isfinite(imu.yaw_rad) &&
         all_finite(imu.gyro_radps) && all_finite(imu.accel_mps2);
}

// Servo compliance compensation: the servo angles that leave each leg at its IK solution
// once its servos hold the leg's share of the weight. The ground pushes the paw up with
// load_N along the body's z (the body near level): joint torques tau = J^T f, J from the
// forward kinematics (finite differences); in servo space (knee servo = upper + knee) the
// upper servo carries tau_upper - tau_knee, the knee servo tau_knee. Each servo settles
// tau / stiffness past its command, so the command is moved back by that much.
void compensate_compliance(const ControllerParams& p, const std::array<float, kNumLegs>& load_N,
                           ControllerOutput& out) {
  constexpr float kDiff_rad = 1e-3f;
  const float k_Nm_per_rad = p.planner.compliance_stiffness_Nm_per_rad;
  for (int i = 0; i < kNumLegs; ++i) {
    const Vec3f q = {out.joint_angle_rad[3 * i], out.joint_angle_rad[3 * i + 1], out.joint_angle_rad[3 * i + 2]};
    const float z0_m = leg_fk(p.leg[i], q)[2];
    std::array<float, 3> tau_Nm{};
    for (int k = 0; k < 3; ++k) {
      Vec3f qk = q;
      qk[k] += kDiff_rad;
      tau_Nm[k] = load_N[i] * (leg_fk(p.leg[i], qk)[2] - z0_m) / kDiff_rad;
    }
    const float servo_tau_Nm[3] = {tau_Nm[0], tau_Nm[1] - tau_Nm[2], tau_Nm[2]};
    for (int k = 0; k < 3; ++k) out.servo_angle_rad[3 * i + k] -= servo_tau_Nm[k] / k_Nm_per_rad;
  }
}

// Each leg's share of the weight: the stance legs share it equally, filtered over
// compliance_load_filter_us (the load moves between legs over a touchdown, not at once).
void leg_load_step(const ControllerParams& p, const std::array<bool, kNumLegs>& in_swing, float dt_s,
                   std::array<float, kNumLegs>& load_N) {
  int stance = 0;
  for (bool sw : in_swing) stance += sw ? 0 : 1;
  const float tau_s = static_cast<float>(p.planner.compliance_load_filter_us) * 1e-6f;
  const float a = lowpass_gain(dt_s, tau_s);
  for (int i = 0; i < kNumLegs; ++i) {
    const float target_N = (in_swing[i] || stance == 0) ? 0.0f : p.planner.compliance_weight_N / stance;
    load_N[i] += a * (target_N - load_N[i]);
  }
}

// Pose over the paws -> IK -> joint, servo and pulse outputs (`load_N`: the legs' weight
// shares for the compliance compensation, null without it).
void solve_legs(const ControllerParams& p, const BodyPose& pose, const GaitOutput& gait, ControllerOutput& out,
                const std::array<float, kNumLegs>* load_N = nullptr) {
  body_paw_targets(p, pose, gait, out.paw_target_body_m);
  for (int i = 0; i < kNumLegs; ++i) {
    const LegIkResult ik = leg_ik(p.leg[i], &p.joint_limit[3 * i], out.paw_target_body_m[i]);
    out.ik_clamped[i] = ik.clamped;
    for (int k = 0; k < 3; ++k) out.joint_angle_rad[3 * i + k] = ik.joint_rad[k];
  }
  out.servo_angle_rad = servo_from_joint(out.joint_angle_rad);
  if (load_N) compensate_compliance(p, *load_N, out);
  for (int c = 0; c < kNumJoints; ++c) {
    out.pulse_us[c] = pulse_us_from_servo_angle(p.servo[c], out.servo_angle_rad[c]);
  }
}

// IMU plausibility from the reading and what the legs measure (the paws from the measured
// servo angles; stance: in contact, not swinging).
bool imu_plausible_step(const ControllerParams& p, ControllerState& s, const Imu& imu,
                        const std::array<Vec3f, kNumLegs>& paw_body_m, uint32_t dt_us) {
  ImuCheckLegs legs;
  legs.paw_body_m = paw_body_m;
  bool all = true;
  for (int i = 0; i < kNumLegs; ++i) {
    legs.stance[i] = s.contact.contact[i] && !s.last.in_swing[i];
    all = all && legs.stance[i];
  }
  legs.standing = all && !s.last.walking;
  return imu_check_step(p.imu_check, s.imu_check, imu, legs, dt_us);
}

// Pose with the IMU levelling correction added.
BodyPose levelled(const BodyPose& pose, const AttitudeState& a) {
  BodyPose b = pose;
  b.roll_rad += a.roll_correction_rad;
  b.pitch_rad += a.pitch_correction_rad;
  return b;
}

// The classic trot runs on its matched touchdowns (gait.trot_matching, stepped in
// slope_and_rest_gait_params).
bool classic_trot_matched(const ControllerState& s) {
  return s.trot_matched && s.gait.gait_type == GaitType::kTrot;
}

// The gait's parameters on this step: the configured ones, with the touchdowns and swings the
// ground and the stick ask for (the walk keeps its own). Steps the switches in `s` that choose them.
GaitParams slope_and_rest_gait_params(const ControllerParams& p, ControllerState& s, bool imu_usable,
                                      const GaitCommand& stick, uint64_t t_us) {
  // The slope switches run on the previous steps' ground estimate; held while the IMU is unusable.
  s.climbing = imu_usable ? climb_matching_step(p.gait, s.ground, s.climbing) : (s.climbing && p.gait.climb_matching);
  s.descending =
      imu_usable ? descent_matching_step(p.gait, s.ground, s.descending) : (s.descending && p.gait.descent_matching);
  GaitParams g = p.gait;
  if (s.gait.gait_type != GaitType::kWalk) {
    // Climbing touchdowns: on a steep climb the trots land matched, so a landing swing does not
    // kick the body down the ramp.
    if (s.climbing) {
      g.touchdown_matching = true;
      if (p.gait.climb_touchdown_from_contact) g.touchdown_from_contact = true;
    }
    // Climbing swings: from a gentler climb on, the linear swings land with the body's speed.
    g.swing_ease = climb_swing_ease(p.gait, s.ground);
    // Descending touchdowns: likewise on a steep descent, so a landing does not kick the body over
    // its downhill paws and a swing at the ramp's foot does not drag over the flat.
    if (s.descending) g.touchdown_matching = true;
  }
  // Walk touchdowns: the walk lands matched.
  if (p.gait.walk_matching && s.gait.gait_type == GaitType::kWalk) g.touchdown_matching = true;
  // Classic-trot touchdowns: the classic trot lands matched at the shorter strides.
  s.trot_matched = trot_matching_step(p.gait, stick, s.trot_matched);
  if (classic_trot_matched(s)) {
    g.touchdown_matching = true;
    g.trot_balance_shift = std::max(g.trot_balance_shift, p.gait.trot_matching_balance_shift);
  }
  // Short-swing-trot touchdowns: the short-swing trot lands matched, the centre of mass over the
  // stance diagonal, unless its linear swings are eased (configured, or the climbing swings'):
  // those lift before they move forward, so they clear a riser ahead.
  s.short_trot_matched = p.gait.short_trot_matching && s.gait.gait_type == GaitType::kShortTrot && g.swing_ease == 0.0f;
  if (s.short_trot_matched) {
    g.touchdown_matching = true;
    g.trot_balance_shift = std::max(g.trot_balance_shift, p.gait.short_trot_matching_balance_shift);
  }
  // Trotting in place: with the stick centred for a while the trots land matched and slowly, the
  // centre of mass over the stance diagonal (a stride brings the configured touchdowns back).
  if (gait_rest_step(p.gait, s.rest, stick, t_us)) g = rest_gait_params(g, stick.gait_type);
  return g;
}

}  // namespace

void init(const ControllerParams& p, ControllerState& s) {
  s = ControllerState{};
  teleop_init(p.teleop, s.teleop);
  gait_init(s.gait);
  velocity_init(s.velocity);
  s.pose.height_m = s.teleop.cmd.height_m;

  // Start-up output: standing at the default height.
  const GaitOutput gait{};
  s.last.body_pose = s.pose;
  s.last.command = s.teleop.cmd;
  s.last.servos_enabled = true;
  solve_legs(p, s.pose, gait, s.last);
}

void step(const ControllerParams& p, ControllerState& s, const ControllerInput& in, ControllerOutput& out) {
  bool rejected = false;

  // Time: the first step sets the origin of the link timer; time never runs backwards.
  uint64_t t_us = in.time_us;
  if (!s.started) {
    s.started = true;
    s.last_time_us = t_us;
    s.last_message_us = t_us;
    s.gait.last_us = t_us;
  }
  if (t_us < s.last_time_us) {
    rejected = true;
    t_us = s.last_time_us;
  }
  const uint64_t dt_us = t_us - s.last_time_us;
  const float dt_s = static_cast<float>(dt_us) * 1e-6f;
  s.last_time_us = t_us;

  // Gamepad: a message with a non-finite axis is dropped as if it never came.
  bool message = in.gamepad_message;
  if (message && !all_finite(in.gamepad.axes)) {
    message = false;
    rejected = true;
  }
  if (message) s.last_message_us = t_us;

  // IMU: used only when valid and finite.
  const Imu& imu = in.sensors.imu;
  const bool imu_ok = imu.valid && imu_finite(imu);
  if (imu.valid && !imu_ok) rejected = true;

  // IMU plausibility: a frozen, saturated or inconsistent IMU is used for nothing.
  const uint32_t check_dt_us = dt_us > 0xFFFFFFFFu ? 0xFFFFFFFFu : static_cast<uint32_t>(dt_us);
  // The paws from the measured servo angles, for the IMU check and the ground estimate.
  std::array<Vec3f, kNumLegs> paw_body_m{};
  if (imu_ok) paw_positions_from_servos(p, in.sensors.servo_angle_rad, paw_body_m);
  const bool imu_plausible = !imu_ok || imu_plausible_step(p, s, imu, paw_body_m, check_dt_us);
  const bool imu_usable = imu_ok && imu_plausible;

  // Fall: tilt above the threshold for the fall time; latched until righted + Start.
  if (imu_usable) {
    const float cos_tilt = std::cos(imu.roll_rad) * std::cos(imu.pitch_rad);
    const bool over = cos_tilt < std::cos(p.failsafe.fall_tilt_rad);
    if (over && !s.tilted) s.tilted_since_us = t_us;
    s.tilted = over;
    if (over && t_us - s.tilted_since_us >= p.failsafe.fall_time_us) s.fallen = true;
  }
  if (s.fallen) {
    const bool start = message && in.gamepad.buttons[kButtonStart] != 0;
    const bool start_edge = start && !s.fall_start_prev;
    if (message) s.fall_start_prev = start;
    if (!(start_edge && !s.tilted)) {
      out = s.last;
      out.servos_enabled = false;
      out.fall_detected = true;
      out.failsafe = FailsafeState::kFallen;
      out.input_rejected = rejected;
      out.walking = false;
      out.vx_mps = out.vy_mps = out.yaw_rate_radps = 0.0f;
      s.failsafe = FailsafeState::kFallen;
      s.last = out;
      return;
    }
    // Righted and Start pressed: restart inactive, standing, gait stopped.
    s.fallen = false;
    teleop_init(p.teleop, s.teleop);
    s.teleop.prev_pressed[0] = 1;  // this Start press is used up by the reset
    gait_init(s.gait);
    s.gait.last_us = t_us;
    message = false;
  }

  // Servo faults: the monitor on the previous command; a fault latches the servo-fault
  // failsafe until Start is pressed with every faulted channel tracking again.
  servo_faults_step(p.faults, s.faults, s.last.servos_enabled, s.last.servo_angle_rad, in.sensors.servo_angle_rad,
                    in.sensors.servo_current_A, t_us, dt_s);
  if (message) {
    const bool start = in.gamepad.buttons[kButtonStart] != 0;
    const bool start_edge = start && !s.fault_start_prev;
    s.fault_start_prev = start;
    if (start_edge && servo_faults_any(s.faults) && servo_faults_clear_possible(p.faults, s.faults)) {
      // Cleared: restart inactive, standing, gait stopped (as after a fall).
      servo_faults_clear(s.faults);
      teleop_init(p.teleop, s.teleop);
      s.teleop.prev_pressed[0] = 1;  // this Start press is used up by the reset
      gait_init(s.gait);
      s.gait.last_us = t_us;
      message = false;
    }
  }
  const bool servo_fault = servo_faults_any(s.faults);

  // Teleop: one update per received message.
  if (message) teleop_message(p.teleop, s.teleop, in.gamepad, t_us);
  if (servo_fault) teleop_force_stop(p.teleop, s.teleop, p.failsafe.link_lost_height_m);

  // Link failsafe: hold after link_hold_us, lower and stop after link_lost_us.
  const uint64_t silent_us = t_us - s.last_message_us;
  if (silent_us > p.failsafe.link_lost_us) {
    s.failsafe = FailsafeState::kLinkLost;
    teleop_force_stop(p.teleop, s.teleop, p.failsafe.link_lost_height_m);
  } else if (silent_us > p.failsafe.link_hold_us) {
    s.failsafe = FailsafeState::kLinkHold;
  } else {
    s.failsafe = FailsafeState::kNormal;
  }
  if (servo_fault) s.failsafe = FailsafeState::kServoFault;
  const TeleopCommands& cmd = s.teleop.cmd;
  const bool normal = s.failsafe == FailsafeState::kNormal;

  // Gait: runs only while active, walking and the link is fine.
  GaitCommand gc;
  gc.walk = cmd.active && cmd.walk && normal;
  gc.gait_type = cmd.gait_type;
  gc.step_x_m = normal ? cmd.step_x_m : 0.0f;
  gc.step_y_m = normal ? cmd.step_y_m : 0.0f;
  gc.swing_height_m = cmd.swing_height_m;
  gc.side_rotation = cmd.side_rotation;
  gc.contact = s.contact.contact;  // the previous step's estimate: a touchdown ends a swing early
  PlacementInput pin;
  pin.trotting = is_trot(s.gait.gait_type);
  pin.imu_usable = imu_usable;
  pin.gyro_x_radps = imu.gyro_radps[0];
  pin.height_m = cmd.height_m;
  pin.dt_s = dt_s;
  gc.placement_y_m = placement_step(p.placement, s.placement, pin);
  std::array<std::array<float, 2>, kNumLegs> neutral_xy_m{};
  for (int i = 0; i < kNumLegs; ++i) {
    const Vec3f n = neutral_paw_m(p, i, cmd.height_m);
    neutral_xy_m[i] = {n[0], n[1]};
  }
  // Velocity loop: leg odometry and the IMU heading trim the strides toward the command.
  const bool gait_running = s.gait.mode == GaitMode::kWalking && gc.walk && gc.gait_type == s.gait.gait_type;
  const GaitCommand stick = gc;
  VelocityInput vin;
  vin.servo_measured_rad = in.sensors.servo_angle_rad;
  vin.angle_read_us = in.sensors.angle_read_us;
  vin.contact = s.contact.contact;
  vin.in_swing = s.last.in_swing;
  vin.imu_ok = imu_ok;
  vin.imu_yaw_rad = imu.yaw_rad;
  vin.gyro_radps = imu.gyro_radps;
  vin.walking = gait_running;
  vin.normal = normal;
  vin.gait_type = s.gait.gait_type;
  vin.reach_limited = s.last.level_scale < 1.0f;
  vin.ground_pitch_rad = s.ground.valid && imu_usable ? ground_pitch_rad(s.ground) : 0.0f;
  vin.dt_s = dt_s;
  vin.time_us = t_us;
  const VelocityCommand stick_velocity =
      commanded_velocity(p.gait, s.gait.gait_type, gait_running, stick, neutral_xy_m);
  velocity_step(p, s.velocity, vin, stick_velocity, gc);

  // Yaw hold: while a cyclic gait runs with no turn commanded, the body is yawed over its
  // paws against the IMU's heading error (a touchdown's yaw kick turned back in the stance).
  YawHoldInput yin;
  yin.hold = gait_running && normal && s.gait.gait_type != GaitType::kGiveHand && stick_velocity.yaw_rate_radps == 0.0f;
  yin.classic_trot = s.gait.gait_type == GaitType::kTrot;
  yin.imu_usable = imu_usable;
  yin.imu_yaw_rad = imu.yaw_rad;
  yin.gyro_z_radps = imu.gyro_radps[2];
  yin.dt_s = dt_s;
  const float yaw_hold_rad = yaw_hold_step(p.yaw_hold, s.yaw_hold, yin);
  // The strides turn the paws after the body: the correction is handed over to the paws'
  // heading, so it unwinds before it reaches its bound.
  if (s.yaw_hold.active) gc.turn_rad += p.yaw_hold.turn_per_stride * yaw_hold_rad;

  const GaitParams gait_params = slope_and_rest_gait_params(p, s, imu_usable, stick, t_us);
  // The matched classic trot lifts its swings at most its own swing height (a swing in the air
  // keeps the lift it began with).
  if (classic_trot_matched(s) && p.gait.trot_matching_swing_height_m > 0.0f)
    gc.swing_height_m = std::min(gc.swing_height_m, p.gait.trot_matching_swing_height_m);
  const bool climbing_trot = s.climbing && s.gait.gait_type != GaitType::kWalk;  // before the gait may switch
  GaitOutput gait;
  gait_step(gait_params, s.gait, gc, neutral_xy_m, t_us, gait);
  if (p.velocity.enabled) {
    const VelocityCommand c = commanded_velocity(p.gait, s.gait.gait_type, gait.walking, stick, neutral_xy_m);
    gait.vx_mps = c.vx_mps;
    gait.vy_mps = c.vy_mps;
    gait.yaw_rate_radps = c.yaw_rate_radps;
  }

  // Body pose target: teleop commands; held on link hold; level and low on link loss.
  BodyPose target{cmd.height_m, cmd.roll_rad, cmd.pitch_rad, cmd.yaw_rad, cmd.slant_x_m, cmd.slant_y_m};
  if (s.failsafe == FailsafeState::kLinkHold) {
    target = s.pose;
  } else if (s.failsafe == FailsafeState::kLinkLost || s.failsafe == FailsafeState::kServoFault) {
    target = BodyPose{cmd.height_m, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
    // Reach-aware levelling: on a slope, the lowest height at which the legs reach with
    // the body level to gravity (the correction that zeroes the IMU's tilt).
    if (p.feedback.level_reach_enabled && p.feedback.attitude_enabled && imu_usable) {
      const float roll_c = s.pose.roll_rad + s.attitude.roll_correction_rad - imu.roll_rad;
      const float pitch_c = s.pose.pitch_rad + s.attitude.pitch_correction_rad - imu.pitch_rad;
      // The height search is a step function of the tilt: fed the raw IMU, a body rocking on
      // its lowered stance moved its own height and kept rocking; a low-pass breaks that loop.
      const float a = s.failsafe_tilt_valid ? lowpass_gain(dt_s, p.failsafe.level_tilt_tau_s) : 1.0f;
      s.failsafe_roll_c_rad += a * (roll_c - s.failsafe_roll_c_rad);
      s.failsafe_pitch_c_rad += a * (pitch_c - s.failsafe_pitch_c_rad);
      s.failsafe_tilt_valid = true;
      target.height_m = level_reach_height_m(p, target, cmd.height_m, p.teleop.height_max_m, s.failsafe_roll_c_rad,
                                             s.failsafe_pitch_c_rad, gait);
    }
  }
  if (s.failsafe != FailsafeState::kLinkLost && s.failsafe != FailsafeState::kServoFault) s.failsafe_tilt_valid = false;
  pose_follow(p.planner, s.pose, target, dt_s);

  // Feedback: paw contact from the servos, IMU levelling toward the commanded attitude.
  if (!contact_step(p, s.contact, in.sensors.servo_angle_rad, in.sensors.servo_current_A, s.last.servo_angle_rad)) {
    rejected = true;
  }
  const bool link_lost_levels = s.failsafe == FailsafeState::kLinkLost && p.feedback.level_reach_enabled;
  attitude_step(p.feedback, s.attitude, imu_usable && (normal || link_lost_levels), imu.roll_rad, imu.pitch_rad,
                s.pose.roll_rad, s.pose.pitch_rad, dt_s);
  if (imu_ok && !imu_plausible) attitude_leak(s.attitude, p.imu_check.fault_leak_per_s, dt_s);

  // Ground-following levelling: the slope under the stance paws (measured paw positions and
  // the IMU's attitude); while levelling, the correction stays near the one that slope asks for.
  if (imu_usable) {
    std::array<bool, kNumLegs> stance{};
    for (int i = 0; i < kNumLegs; ++i) stance[i] = s.contact.contact[i] && !s.last.in_swing[i];
    ground_step(p.feedback, s.ground, paw_body_m, stance, imu.roll_rad, imu.pitch_rad, dt_s);
  }
  if (p.feedback.level_ground_enabled && p.feedback.attitude_enabled && s.ground.valid && imu_usable &&
      (normal || link_lost_levels)) {
    ground_window(p.feedback, s.ground, s.attitude);
  }

  // Reach-aware levelling: a correction that tilts the body nose-down over its paws (on a
  // climb) keeps only the part every leg can reach over the commanded stride (the integrator
  // holds at that limit); one that lifts the nose (on a descent) or rolls is not cut, as a
  // cut would move the centre of mass toward the downhill paws.
  float level_scale = 1.0f;
  if (p.feedback.level_reach_enabled && s.attitude.pitch_correction_rad > 0.0f) {
    ReachEnvelope env;
    env.walking = gait.walking;
    env.half_stride_x_m = 0.5f * std::fabs(gc.step_x_m);
    env.half_stride_y_m = 0.5f * std::fabs(gc.step_y_m);
    env.lift_m = p.feedback.level_reach_swing_fraction * gc.swing_height_m;
    BodyPose rolled = s.pose;
    rolled.roll_rad += s.attitude.roll_correction_rad;
    level_scale = level_reach_scale(p, rolled, 0.0f, s.attitude.pitch_correction_rad, gait, env);
    s.attitude.pitch_correction_rad *= level_scale;
  }

  // Planner + IK + servo map (+ the servos' deflection under the legs' weight shares).
  out.body_pose = levelled(s.pose, s.attitude);
  out.body_pose.yaw_rad += yaw_hold_rad;
  if (p.feedback.level_ground_enabled && p.feedback.attitude_enabled && s.ground.valid && imu_usable) {
    ground_shift(p.feedback, s.ground, out.body_pose);
  }
  leg_load_step(p, gait.in_swing, dt_s, s.leg_load_N);
  // The compliance compensation: configured, while the climbing touchdowns act, or in the walk.
  const bool walking_walk =
      s.gait.gait_type == GaitType::kWalk && (s.gait.mode == GaitMode::kWalking || s.gait.mode == GaitMode::kStopping);
  const bool compensate = p.planner.compliance_compensation || (climbing_trot && p.gait.climb_compliance) ||
                          (walking_walk && p.gait.walk_compliance);
  solve_legs(p, out.body_pose, gait, out, compensate ? &s.leg_load_N : nullptr);

  // Last line of defence: never a non-finite servo command (hold the previous one).
  if (!all_finite(out.servo_angle_rad) || !all_finite(out.pulse_us)) {
    rejected = true;
    out.servo_angle_rad = s.last.servo_angle_rad;
    out.joint_angle_rad = s.last.joint_angle_rad;
    out.pulse_us = s.last.pulse_us;
  }

  // Status.
  out.servos_enabled = true;
  out.contact = s.contact.contact;
  out.in_swing = gait.in_swing;
  out.active = cmd.active;
  out.walking = gait.walking;
  out.gait_type = cmd.gait_type;
  out.failsafe = s.failsafe;
  out.fall_detected = false;
  out.input_rejected = rejected;
  for (int c = 0; c < kNumJoints; ++c) out.servo_fault[c] = s.faults.channel[c].kind;
  out.vx_mps = gait.vx_mps;
  out.vy_mps = gait.vy_mps;
  out.yaw_rate_radps = gait.yaw_rate_radps;
  out.shift_x_m = gait.shift_x_m;
  out.shift_y_m = gait.shift_y_m;
  out.roll_correction_rad = s.attitude.roll_correction_rad;
  out.pitch_correction_rad = s.attitude.pitch_correction_rad;
  out.command = cmd;
  out.imu_plausible = imu_plausible;
  out.imu_faults = s.imu_check.faults;
  out.level_scale = level_scale;
  out.ground_roll_rad = ground_roll_rad(s.ground);
  out.ground_pitch_rad = ground_pitch_rad(s.ground);
  out.odom_vx_mps = s.velocity.odom.vx_mps;
  out.odom_vy_mps = s.velocity.odom.vy_mps;
  out.odom_yaw_rate_radps = s.velocity.odom.yaw_rate_radps;
  out.gait_step_x_m = gc.step_x_m;
  out.gait_step_y_m = gc.step_y_m;
  out.gait_turn_rad = gc.turn_rad;
  out.yaw_hold_rad = yaw_hold_rad;
  out.climbing = s.climbing;
  out.trot_matched = classic_trot_matched(s);
  out.short_trot_matched = s.short_trot_matched;
  out.descending = s.descending;
  s.last = out;
}

}  // namespace hyperdog::controller
