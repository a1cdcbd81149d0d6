// The tunables' table and the rules between them.

#include "hyperdog/controller/param_table.hpp"

#include <cstring>

namespace hyperdog::controller {
namespace {

// Angle bounds: pi, pi/2 and pi/4 rounded up to four decimals (readable in messages).
constexpr double kPi = 3.1416;
constexpr double kHalfPi = 1.5708;
constexpr double kQuarterPi = 0.7854;

}  // namespace

// One entry per field; the name is the member path unless given. The table's size is
// deduced: an entry too many or too few conflicts with kNumParams in the header.
#define HD_BOOL(field, desc)                                                                                          \
  {                                                                                                                   \
#field, #field, ParamType::kBool, "", 0, 1, desc, [](ControllerParams & p) { return &p.field; }, nullptr, nullptr \
  }
#define HD_U32(field, unit, lo, hi, desc)                            \
  {                                                                  \
#field, #field, ParamType::kUint32, unit, lo, hi, desc, nullptr, \
        [](ControllerParams & p) { return &p.field; }, nullptr       \
  }
#define HD_F32(field, unit, lo, hi, desc)                                    \
  {                                                                          \
#field, #field, ParamType::kFloat, unit, lo, hi, desc, nullptr, nullptr, \
        [](ControllerParams & p) { return &p.field; }                        \
  }
#define HD_SERVO_FIELD(ch, key, field, unit, lo, hi, desc)                                                      \
  {                                                                                                             \
    "servo." key "." #field, "servo[" #ch "]." #field, ParamType::kFloat, unit, lo, hi, desc, nullptr, nullptr, \
        [](ControllerParams& p) { return &p.servo[ch].field; }                                                  \
  }
#define HD_SERVO(ch, key)                                                                                   \
  HD_SERVO_FIELD(ch, key, center_us, "us", 100, 3000, "pulse at center_rad"),                               \
      HD_SERVO_FIELD(ch, key, us_per_rad, "us/rad", 100, 3000, "pulse slope (model: us_per_deg x 180/pi)"), \
      HD_SERVO_FIELD(ch, key, center_rad, "rad", -kPi, kPi, "servo angle at center_us (servo space)"),      \
      HD_SERVO_FIELD(ch, key, direction, "", -1, 1, "+1 or -1: the sense of the pulse slope"),              \
      HD_SERVO_FIELD(ch, key, min_us, "us", 100, 3000, "lowest pulse sent (clamp)"),                        \
      HD_SERVO_FIELD(ch, key, max_us, "us", 100, 3000, "highest pulse sent (clamp)")

const ParamDesc kParamTable[] = {
    HD_U32(control_period_us, "us", 500, 20000, "nominal step period of the controller"),
    // Teleop.
    HD_U32(teleop.toggle_debounce_us, "us", 0, 2000000, "minimum time between two accepted toggles of one button"),
    HD_F32(teleop.axis_threshold, "", 0.05, 0.95, "axis magnitude above which a d-pad or slant axis counts as pressed"),
    HD_F32(teleop.default_height_m, "m", 0.05, 0.30, "body height at start-up"),
    HD_F32(teleop.default_swing_height_m, "m", 0, 0.15, "swing height at start-up"),
    HD_F32(teleop.height_step_m, "m", 0.0005, 0.05, "body height change per gamepad message"),
    HD_F32(teleop.height_min_m, "m", 0.05, 0.30, "lowest commanded body height"),
    HD_F32(teleop.height_max_m, "m", 0.05, 0.30, "highest commanded body height"),
    HD_F32(teleop.swing_height_min_m, "m", 0, 0.15, "lowest swing height"),
    HD_F32(teleop.swing_height_clearance_m, "m", 0, 0.25, "swing height is at most body height minus this"),
    HD_F32(teleop.low_walk_height_m, "m", 0.05, 0.30, "walking below this height raises the body to it"),
    HD_F32(teleop.max_roll_rad, "rad", 0, kHalfPi, "body roll at full stick"),
    HD_F32(teleop.max_pitch_rad, "rad", 0, kHalfPi, "body pitch at full stick"),
    HD_F32(teleop.max_yaw_rad, "rad", 0, kHalfPi, "body yaw at full stick"),
    HD_F32(teleop.max_step_x_m, "m", 0, 0.40, "fore-aft stride at full stick"),
    HD_F32(teleop.max_step_y_m, "m", 0, 0.30, "sideways stride at full stick"),
    HD_F32(teleop.slant_step_m, "m", 0, 0.05, "body slant change per gamepad message"),
    HD_F32(teleop.max_slant_x_m, "m", 0, 0.30, "largest fore-aft body slant"),
    HD_F32(teleop.max_slant_y_m, "m", 0, 0.30, "largest sideways body slant"),
    // Gaits.
    HD_U32(gait.trot_cycle_us, "us", 100000, 10000000, "trot: cycle time"),
    HD_U32(gait.trot_swing_us, "us", 10000, 5000000, "trot: swing time (at most half the cycle)"),
    HD_U32(gait.short_trot_cycle_us, "us", 100000, 10000000, "short-swing trot: cycle time"),
    HD_U32(gait.short_trot_swing_us, "us", 10000, 5000000, "short-swing trot: swing time (at most half the cycle)"),
    HD_U32(gait.walk_base_cycle_us, "us", 200000, 20000000, "walk: four swing slots, without the two leans"),
    HD_U32(gait.walk_swing_us, "us", 10000, 5000000, "walk: swing time (at most one slot, a quarter base cycle)"),
    HD_U32(gait.walk_lean_us, "us", 10000, 5000000, "walk: duration of each of the two sideways body shifts"),
    HD_F32(gait.walk_lean_m, "m", 0, 0.10, "walk: sideways body shift amplitude"),
    HD_F32(gait.balance_shift_x_m, "m", -0.10, 0.10,
           "walk: fore-aft body shift held while walking (model: centre of mass over the support)"),
    HD_F32(gait.walk_max_step_fwd_m, "m", 0, 0.40, "walk: largest forward stride"),
    HD_F32(gait.walk_max_step_back_m, "m", 0, 0.40, "walk: largest backward stride"),
    HD_F32(gait.walk_max_step_y_m, "m", 0, 0.30, "walk: largest sideways or turning stride"),
    HD_F32(gait.walk_lean_rate_mps, "m/s", 0.01, 2, "walk: rate limit of the body shift"),
    HD_F32(gait.shift_return_rate_mps, "m/s", 0.01, 2, "rate of the body shift back to 0 after stopping"),
    HD_F32(gait.give_hand_shift_x_m, "m", -0.10, 0.10, "give hand: fore-aft body shift before lifting FR"),
    HD_F32(gait.give_hand_shift_y_m, "m", -0.10, 0.10, "give hand: sideways body shift before lifting FR"),
    HD_F32(gait.give_hand_lift_m, "m", 0, 0.20, "give hand: FR paw height"),
    HD_F32(gait.give_hand_reach, "", 0, 1, "give hand: paw offset per unit stride command"),
    HD_F32(gait.give_hand_paw_rate_mps, "m/s", 0.01, 2, "give hand: FR paw speed"),
    // Touchdown.
    HD_BOOL(gait.touchdown_matching, "swings land with the stance velocity; stances move with the body command"),
    HD_BOOL(gait.touchdown_from_contact, "a contact in the swing's descent ends the swing there (early touchdown)"),
    HD_F32(gait.touchdown_min_swing, "", 0, 1, "fraction of the swing after which a contact is a touchdown"),
    HD_U32(gait.touchdown_settle_us, "us", 0, 1000000,
           "matched swing: its last part (at most half) comes down at the stance velocity"),
    HD_F32(gait.touchdown_settle_lift, "", 0, 1,
           "matched swing: height the settle comes down from, a fraction of the lift"),
    HD_F32(gait.touchdown_max_stance_gap_m, "m", 0, 0.5,
           "matched stance: an end further off its lift-off point is steered back to this"),
    HD_F32(gait.trot_balance_shift, "", 0, 1,
           "trots: fraction of balance_shift_x_m they hold (centre of mass over the diagonal)"),
    HD_F32(gait.swing_ease, "", 0, 1,
           "linear swings: progress along the stride from linear (0) to smoothstep (1): lift first"),
    HD_U32(gait.frame_hold_us, "us", 0, 100000,
           "cyclic gaits: output held this long from the gait's start (the PWM frame; 0: every step)"),
    // Climbing touchdowns.
    HD_BOOL(gait.climb_matching, "trots land matched on a climb steeper than climb_on_slope_rad"),
    HD_F32(gait.climb_on_slope_rad, "rad", 0, 0.7854, "climbing touchdowns: ground climb above which they act"),
    HD_F32(gait.climb_off_slope_rad, "rad", 0, 0.7854,
           "climbing touchdowns: ground climb below which the configured touchdowns return"),
    HD_F32(gait.climb_ease, "", 0, 1, "climbing swings: least swing_ease of the linear swings on a climb (0: off)"),
    HD_F32(gait.climb_ease_slope_rad, "rad", 0, 0.7854, "climbing swings: ground climb above which they are eased"),
    HD_BOOL(gait.climb_touchdown_from_contact, "climbing touchdowns: a contact in the swing's descent ends the swing"),
    HD_BOOL(gait.climb_compliance, "climbing touchdowns: servo commands add the stance legs' deflection"),
    HD_BOOL(gait.descent_matching, "trots land matched on a descent steeper than descent_on_slope_rad"),
    HD_F32(gait.descent_on_slope_rad, "rad", 0, 0.7854, "descending touchdowns: ground descent above which they act"),
    HD_F32(gait.descent_off_slope_rad, "rad", 0, 0.7854,
           "descending touchdowns: ground descent below which the configured touchdowns return"),
    // Classic-trot touchdowns.
    HD_BOOL(gait.trot_matching, "the classic trot lands matched while the stick's strides are short"),
    HD_F32(gait.trot_matching_on_stride_m, "m", 0, 0.5,
           "classic-trot touchdowns: stick strides up to this land matched"),
    HD_F32(gait.trot_matching_off_stride_m, "m", 0, 0.5,
           "classic-trot touchdowns: stick strides beyond this land with linear segments again"),
    HD_F32(gait.trot_matching_balance_shift, "", 0, 1,
           "classic-trot touchdowns: least fraction of balance_shift_x_m held while landing matched"),
    HD_F32(gait.trot_matching_swing_height_m, "m", 0, 0.15,
           "classic-trot touchdowns: highest swing lift while landing matched (0: the command's)"),
    // Trotting in place.
    HD_BOOL(gait.rest_touchdowns,
            "trots with the stick centred land matched, slowly, the centre of mass on the diagonal"),
    HD_F32(gait.rest_max_stride_m, "m", 0, 0.05,
           "trotting in place: stick strides up to this count as the stick centred"),
    HD_U32(gait.rest_delay_us, "us", 0, 10000000, "trotting in place: the stick centred this long before it acts"),
    HD_F32(gait.rest_settle, "", 0, 0.5, "trotting in place: matched settle, fraction of the swing"),
    HD_F32(gait.rest_balance_shift, "", 0, 1, "trotting in place: least fraction of balance_shift_x_m held"),
    // Walk touchdowns.
    HD_BOOL(gait.walk_matching, "the walk lands matched whatever touchdown_matching says"),
    HD_BOOL(gait.walk_compliance, "the walk's servo commands add the stance legs' deflection"),
    // Short-swing-trot touchdowns.
    HD_BOOL(gait.short_trot_matching, "the short-swing trot lands matched unless its linear swings are eased"),
    HD_F32(gait.short_trot_matching_balance_shift, "", 0, 1,
           "short-swing-trot touchdowns: least fraction of balance_shift_x_m held while landing matched"),
    // Body planner.
    HD_F32(planner.angle_rate_radps, "rad/s", 0.01, 20, "rate limit of the body roll, pitch and yaw"),
    HD_F32(planner.height_rate_mps, "m/s", 0.01, 2, "rate limit of the body height"),
    HD_F32(planner.slant_rate_mps, "m/s", 0.01, 2, "rate limit of the body slant"),
    HD_BOOL(planner.compliance_compensation, "servo commands add each stance leg's deflection under its weight share"),
    HD_F32(planner.compliance_stiffness_Nm_per_rad, "N*m/rad", 1, 10000, "compliance: servo torque per position error"),
    HD_F32(planner.compliance_weight_N, "N", 0, 500, "compliance: robot weight shared by the stance legs"),
    HD_U32(planner.compliance_load_filter_us, "us", 0, 1000000, "compliance: low-pass time of each leg's load share"),
    // Feedback.
    HD_BOOL(feedback.attitude_enabled, "IMU levelling on or off"),
    HD_F32(feedback.attitude_gain_per_s, "1/s", 0, 20, "levelling: integral gain on the IMU roll and pitch"),
    HD_F32(feedback.attitude_max_correction_rad, "rad", 0, kQuarterPi, "levelling: largest correction"),
    HD_F32(feedback.servo_idle_current_A, "A", 0, 2, "contact: servo current without load (model: idle_current_A)"),
    HD_F32(feedback.contact_current_ref_A, "A", 0.01, 5, "contact: load current worth score 1"),
    HD_F32(feedback.contact_compression_ref_m, "m", 0.0001, 0.05, "contact: leg compression worth score 1"),
    HD_F32(feedback.contact_on_score, "", 0.05, 10, "contact: score at which a paw touches down"),
    HD_F32(feedback.contact_off_score, "", 0, 10, "contact: score at which a paw lifts off (below the on score)"),
    HD_F32(feedback.attitude_leak_per_s, "1/s", 0, 10, "levelling: decay of the correction toward 0 while levelling"),
    HD_BOOL(feedback.level_reach_enabled, "levelling: limit the correction to what every leg can reach"),
    HD_F32(feedback.level_reach_margin_m, "m", 0, 0.05, "levelling: leg reach kept free at every paw target"),
    HD_F32(feedback.level_reach_height_step_m, "m", 0.001, 0.05, "levelling: step of the link-lost height search"),
    HD_F32(feedback.level_reach_slack_m, "m", 0, 0.02,
           "levelling: reach a leg already short of the margin may still lose"),
    HD_F32(feedback.level_reach_swing_fraction, "", 0, 1, "levelling: fraction of the swing lift kept within reach"),
    HD_BOOL(feedback.level_ground_enabled,
            "levelling: keep the correction near what the ground under the paws asks for"),
    HD_F32(feedback.level_ground_margin_rad, "rad", 0, kQuarterPi,
           "levelling: largest difference of the correction from minus the ground's slope"),
    HD_F32(feedback.level_ground_tau_s, "s", 0, 5, "levelling: time constant of the ground slope estimate"),
    HD_F32(feedback.level_ground_shift, "", 0, 1.5,
           "levelling: fraction of height x ground slope the body is shifted uphill over its paws"),
    HD_F32(feedback.level_ground_min_slope_rad, "rad", 0, kQuarterPi,
           "levelling: ground slope (roll or pitch) above which the window and the shift act on it"),
    HD_F32(feedback.level_ground_full_slope_rad, "rad", 0, kQuarterPi,
           "levelling: ground slope from which the window has its margin and the shift acts in full"),
    HD_F32(feedback.level_ground_gentle_margin_rad, "rad", 0, kQuarterPi,
           "levelling: largest difference of the correction from minus the slope of gentler ground"),
    // IMU plausibility.
    HD_BOOL(imu_check.enabled, "IMU plausibility check on or off (off: every finite reading is used)"),
    HD_U32(imu_check.frozen_time_us, "us", 1000, 10000000, "IMU: bit-identical readings this long count as frozen"),
    HD_F32(imu_check.gyro_full_scale_radps, "rad/s", 1, 100, "IMU: gyro full scale (firmware: 1000 deg/s)"),
    HD_F32(imu_check.accel_full_scale_mps2, "m/s^2", 10, 500, "IMU: accelerometer full scale (firmware: 8 g)"),
    HD_F32(imu_check.saturation_fraction, "", 0.5, 1, "IMU: fraction of full scale counting as saturated"),
    HD_U32(imu_check.saturation_time_us, "us", 0, 10000000, "IMU: an axis at full scale this long: saturated"),
    HD_U32(imu_check.consistency_time_us, "us", 10000, 60000000, "IMU: gyro-sum leak and accelerometer low-pass time"),
    HD_F32(imu_check.gyro_tol_rad, "rad", 0.001, kQuarterPi, "IMU: largest attitude change unexplained by the gyro"),
    HD_F32(imu_check.accel_tol_rad, "rad", 0.001, kQuarterPi, "IMU: largest attitude error against the accelerometer"),
    HD_F32(imu_check.accel_norm_tol, "", 0.01, 1, "IMU: largest |accel| error while standing, fraction of g"),
    HD_F32(imu_check.kinematic_tol_rad, "rad", 0.01, kHalfPi, "IMU: largest attitude error against the stance paws"),
    HD_U32(imu_check.recover_time_us, "us", 0, 60000000, "IMU: every check passing this long: plausible again"),
    HD_F32(imu_check.fault_leak_per_s, "1/s", 0, 100, "IMU: decay of the levelling correction while implausible"),
    // Failsafes.
    HD_U32(failsafe.link_hold_us, "us", 10000, 60000000, "no gamepad message this long: gait stops, pose held"),
    HD_U32(failsafe.link_lost_us, "us", 10000, 60000000, "no gamepad message this long: body lowered, teleop off"),
    HD_F32(failsafe.link_lost_height_m, "m", 0.05, 0.30, "body height after link loss"),
    HD_F32(failsafe.fall_tilt_rad, "rad", 0.17, kHalfPi, "tilt counting as a fall"),
    HD_U32(failsafe.fall_time_us, "us", 0, 10000000, "tilt held this long: outputs frozen, servos off"),
    HD_F32(failsafe.level_tilt_tau_s, "s", 0, 5,
           "lowered failsafe pose: low-pass time constant of the tilt its height search levels against"),
    // Velocity loop.
    HD_BOOL(velocity.enabled, "velocity loop on or off (off: the gait gets the stick's strides)"),
    HD_F32(velocity.odom_filter_tau_s, "s", 0, 5, "leg odometry: low-pass time constant"),
    HD_F32(velocity.paw_radius_m, "m", 0, 0.05, "leg odometry: paw radius, the paw rolls on it (model: paw sphere)"),
    HD_U32(velocity.odom_sample_gap_us, "us", 0, 100000,
           "leg odometry: a leg's readings held this long (older than the step, `Sensors::angle_read_us`) are "
           "extrapolated from its last two samples (0: taken as they are)"),
    HD_BOOL(velocity.odom_sideways_roll,
            "leg odometry: the paws' roll as the hips turn the legs sideways counted (off: their fore-aft roll alone)"),
    HD_F32(velocity.speed_kp, "", 0, 5, "speed loop: proportional gain (m/s of trim per m/s of error)"),
    HD_BOOL(velocity.speed_ref_filtered,
            "speed loop: the error takes the command through the odometry's low-pass (off: the command itself)"),
    HD_F32(velocity.speed_ki_per_s, "1/s", 0, 20, "speed loop: integral gain"),
    HD_BOOL(velocity.walk_speed, "speed loop: trims the walk gait's strides too (off: the trots only)"),
    HD_BOOL(velocity.yield_reach,
            "speed loop: while the levelling is cut at the legs' reach, no stride longer than the stick's"),
    HD_F32(velocity.max_trim_ratio, "", 0, 2, "speed loop: largest trim as a part of the commanded speed"),
    HD_F32(velocity.max_trim_mps, "m/s", 0, 0.5, "speed loop: largest trim on top of the ratio (zero command)"),
    HD_F32(velocity.max_step_x_m, "m", 0, 0.4, "speed loop: largest trimmed fore-aft stride (trots; leg reach)"),
    HD_F32(velocity.max_step_y_m, "m", 0, 0.3, "speed loop: largest trimmed sideways stride (trots; leg reach)"),
    HD_F32(velocity.heading_kp_per_stride, "rad/rad", 0, 5, "heading loop: turn per stride (stance) per heading error"),
    HD_F32(velocity.heading_ki_per_stride2, "rad/rad", 0, 5,
           "heading loop: integral gain, turn per stride added per heading error and stride walked"),
    HD_F32(velocity.max_turn_radps, "rad/s", 0, 2, "heading loop: largest correcting turn rate"),
    HD_F32(velocity.max_heading_error_rad, "rad", 0.01, kPi, "heading loop: heading error bound"),
    HD_U32(velocity.settle_us, "us", 0, 10000000, "walking this long before the loop's integrals run"),
    HD_F32(velocity.slope_yield_rad, "rad", 0, kHalfPi,
           "speed loop: ground sloped more than this fore-aft: no stride longer than the stick's"),
    HD_BOOL(velocity.slope_yield_up, "speed loop: the slope yield on climbs too (off: descents alone)"),
    // Roll foot placement.
    HD_BOOL(placement.enabled, "roll foot placement on or off: the trots' swings land sideways against the roll rate"),
    HD_F32(placement.time_s, "s", 0, 0.2,
           "roll foot placement: landing offset per sideways speed (height x roll rate)"),
    HD_F32(placement.filter_s, "s", 0, 0.2, "roll foot placement: low-pass time constant of the roll rate"),
    HD_F32(placement.deadband_radps, "rad/s", 0, 5, "roll foot placement: roll rates within this place nothing"),
    HD_F32(placement.max_m, "m", 0, 0.05, "roll foot placement: largest sideways offset"),
    // Yaw hold.
    HD_BOOL(yaw_hold.enabled, "yaw hold on or off: the body yawed over its paws against the IMU's heading error"),
    HD_BOOL(yaw_hold.all_gaits, "yaw hold: in every cyclic gait (off: in the classic trot alone)"),
    HD_F32(yaw_hold.kp, "rad/rad", 0, 0.95, "yaw hold: body yaw per heading error"),
    HD_F32(yaw_hold.ki_per_s, "1/s", 0, 50, "yaw hold: integral gain on the heading error"),
    HD_F32(yaw_hold.kd_s, "s", 0, 0.5, "yaw hold: body yaw per IMU yaw rate"),
    HD_F32(yaw_hold.max_correction_rad, "rad", 0, 0.35, "yaw hold: largest body yaw over the paws"),
    HD_F32(yaw_hold.max_rate_radps, "rad/s", 0, 10, "yaw hold: fastest change of the body yaw over the paws"),
    HD_F32(yaw_hold.turn_per_stride, "rad/rad", 0, 2,
           "yaw hold: stride turn per body yaw over the paws (hands it over)"),
    // Servo fault monitor.
    HD_BOOL(faults.enabled, "servo fault monitor and its failsafe on or off"),
    HD_U32(faults.window_us, "us", 8, 500000, "servo faults: commands this old still count as tracked"),
    HD_U32(faults.filter_us, "us", 0, 500000, "servo faults: speed and current filter time constant"),
    HD_F32(faults.stall_current_A, "A", 0.1, 20, "servo faults: full-drive current at rest"),
    HD_F32(faults.no_load_speed_radps, "rad/s", 0.1, 100, "servo faults: speed at which full drive draws no current"),
    HD_F32(faults.dead_current_max_A, "A", 0, 5, "servo faults: dead below this current"),
    HD_F32(faults.dead_error_min_rad, "rad", 0, kHalfPi, "servo faults: dead above this tracking error"),
    HD_U32(faults.dead_time_us, "us", 0, 10000000, "servo faults: dead condition held this long"),
    HD_U32(faults.dead_quiet_time_us, "us", 0, 10000000,
           "servo faults: dead once the current stays below dead_current_max_A this long, whatever the error (0: off)"),
    HD_F32(faults.stuck_error_min_rad, "rad", 0, kHalfPi, "servo faults: stuck above this tracking error"),
    HD_F32(faults.stuck_motion_max_rad, "rad", 0, kHalfPi, "servo faults: stuck while the angle stays within this"),
    HD_F32(faults.stuck_current_ratio_min, "", 0, 2, "servo faults: stuck at this fraction of full drive and above"),
    HD_BOOL(faults.stuck_flat_current, "servo faults: stuck only while the filtered current stays flat"),
    HD_F32(faults.stuck_current_spread_max_A, "A", 0, 20,
           "servo faults: stuck while the current's spread since onset is within this"),
    HD_U32(faults.stuck_time_us, "us", 0, 10000000, "servo faults: stuck condition held this long"),
    HD_F32(faults.weak_error_min_rad, "rad", 0, kHalfPi, "servo faults: weak above this tracking error"),
    HD_F32(faults.weak_full_drive_min_A, "A", 0, 20, "servo faults: weak judged where full drive draws this"),
    HD_F32(faults.weak_current_ratio_max, "", 0, 2, "servo faults: weak below this fraction of full drive"),
    HD_U32(faults.weak_time_us, "us", 0, 10000000, "servo faults: weak condition held this long"),
    // Servo calibration per channel (3 * leg + k; servo space).
    HD_SERVO(0, "FR_hip"),
    HD_SERVO(1, "FR_upper"),
    HD_SERVO(2, "FR_knee"),
    HD_SERVO(3, "FL_hip"),
    HD_SERVO(4, "FL_upper"),
    HD_SERVO(5, "FL_knee"),
    HD_SERVO(6, "BR_hip"),
    HD_SERVO(7, "BR_upper"),
    HD_SERVO(8, "BR_knee"),
    HD_SERVO(9, "BL_hip"),
    HD_SERVO(10, "BL_upper"),
    HD_SERVO(11, "BL_knee"),
};

#undef HD_SERVO
#undef HD_SERVO_FIELD
#undef HD_F32
#undef HD_U32
#undef HD_BOOL

const ParamDesc* find_param(const char* name) {
  for (const ParamDesc& d : kParamTable)
    if (std::strcmp(d.name, name) == 0) return &d;
  return nullptr;
}

double param_value(const ParamDesc& d, const ControllerParams& p) {
  ControllerParams& q = const_cast<ControllerParams&>(p);  // the accessors only read here
  switch (d.type) {
    case ParamType::kBool:
      return *d.as_bool(q) ? 1.0 : 0.0;
    case ParamType::kUint32:
      return static_cast<double>(*d.as_uint32(q));
    case ParamType::kFloat:
      return static_cast<double>(*d.as_float(q));
  }
  return 0.0;
}

void set_param_value(const ParamDesc& d, ControllerParams& p, double v) {
  switch (d.type) {
    case ParamType::kBool:
      *d.as_bool(p) = v != 0.0;
      break;
    case ParamType::kUint32:
      *d.as_uint32(p) = static_cast<uint32_t>(v);
      break;
    case ParamType::kFloat:
      *d.as_float(p) = static_cast<float>(v);
      break;
  }
}

bool param_in_range(const ParamDesc& d, double v) {
  if (d.type == ParamType::kFloat) {
    const float f = static_cast<float>(v);
    return f >= static_cast<float>(d.min) && f <= static_cast<float>(d.max);
  }
  return v >= d.min && v <= d.max;
}

namespace {

// Collects broken rules up to the caller's capacity and counts all of them.
struct Conflicts {
  ParamConflict* out;
  int max;
  int n = 0;
  void add(const ParamDesc* key, const char* rule, const ParamDesc* other) {
    if (n < max) out[n] = {key, rule, other};
    ++n;
  }
};

const ParamDesc* param(const char* name) {
  return find_param(name);
}

}  // namespace

int check_param_relations(const ControllerParams& p, ParamConflict* out, int max) {
  Conflicts c{out, max};
  const GaitParams& g = p.gait;
  const TeleopParams& t = p.teleop;
  // Each trot pair swings while the other stands; a walk swing fits its slot.
  if (g.trot_swing_us > g.trot_cycle_us / 2)
    c.add(param("gait.trot_swing_us"), "must be at most half of", param("gait.trot_cycle_us"));
  if (g.short_trot_swing_us > g.short_trot_cycle_us / 2)
    c.add(param("gait.short_trot_swing_us"), "must be at most half of", param("gait.short_trot_cycle_us"));
  if (g.walk_swing_us > g.walk_base_cycle_us / 4)
    c.add(param("gait.walk_swing_us"), "must be at most a quarter of", param("gait.walk_base_cycle_us"));
  // Heights within the commanded range.
  if (!(t.height_min_m < t.height_max_m))
    c.add(param("teleop.height_min_m"), "must be less than", param("teleop.height_max_m"));
  if (t.default_height_m < t.height_min_m)
    c.add(param("teleop.default_height_m"), "must be at least", param("teleop.height_min_m"));
  if (t.default_height_m > t.height_max_m)
    c.add(param("teleop.default_height_m"), "must be at most", param("teleop.height_max_m"));
  if (t.default_swing_height_m < t.swing_height_min_m)
    c.add(param("teleop.default_swing_height_m"), "must be at least", param("teleop.swing_height_min_m"));
  if (p.failsafe.link_lost_height_m < t.height_min_m)
    c.add(param("failsafe.link_lost_height_m"), "must be at least", param("teleop.height_min_m"));
  if (p.failsafe.link_lost_height_m > t.height_max_m)
    c.add(param("failsafe.link_lost_height_m"), "must be at most", param("teleop.height_max_m"));
  // Failsafe stages in order; contact hysteresis.
  if (!(p.failsafe.link_hold_us < p.failsafe.link_lost_us))
    c.add(param("failsafe.link_hold_us"), "must be less than", param("failsafe.link_lost_us"));
  if (!(p.feedback.contact_off_score < p.feedback.contact_on_score))
    c.add(param("feedback.contact_off_score"), "must be less than", param("feedback.contact_on_score"));
  if (!(p.gait.climb_off_slope_rad <= p.gait.climb_on_slope_rad))
    c.add(param("gait.climb_off_slope_rad"), "must be at most", param("gait.climb_on_slope_rad"));
  if (!(p.gait.descent_off_slope_rad <= p.gait.descent_on_slope_rad))
    c.add(param("gait.descent_off_slope_rad"), "must be at most", param("gait.descent_on_slope_rad"));
  if (!(p.gait.trot_matching_off_stride_m >= p.gait.trot_matching_on_stride_m))
    c.add(param("gait.trot_matching_off_stride_m"), "must be at least", param("gait.trot_matching_on_stride_m"));
  // Servo channels: a sign, and the centre inside the clamp.
  for (int ch = 0; ch < kNumJoints; ++ch) {
    const ServoCalibration& s = p.servo[ch];
    const ParamDesc* e = &kParamTable[kServoParamBase + 6 * ch];
    if (s.direction != 1.0f && s.direction != -1.0f) c.add(e + 3, "must be -1 or +1", nullptr);
    if (!(s.min_us < s.max_us)) c.add(e + 4, "must be less than", e + 5);
    if (s.center_us < s.min_us) c.add(e, "must be at least", e + 4);
    if (s.center_us > s.max_us) c.add(e, "must be at most", e + 5);
  }
  return c.n;
}

}  // namespace hyperdog::controller
