// Constant parameters of the HyperDog controller: geometry (from the model file), servo
// calibration (from the model file) and tuning constants (named defaults below).
#pragma once

#include <array>
#include <cstdint>

#include "hyperdog/controller/robot_layout.hpp"

namespace hyperdog::controller {

using Vec3f = std::array<float, 3>;

// ---- Named defaults (tuning constants, not robot geometry) ----
inline constexpr float kDegToRad = 0.017453292f;

// Teleop (spec teleop table).
inline constexpr uint32_t kToggleDebounce_us = 300000;  // min time between two toggles
inline constexpr float kAxisPressThreshold = 0.5f;      // |axis| counting as "pressed"
inline constexpr float kDefaultHeight_m = 0.220f;       // body height at start-up (see README)
inline constexpr float kDefaultSwingHeight_m = 0.050f;  // swing height at start-up
inline constexpr float kHeightStep_m = 0.005f;          // per gamepad message
inline constexpr float kHeightMin_m = 0.090f;
inline constexpr float kHeightMax_m = 0.250f;
inline constexpr float kSwingHeightMin_m = 0.010f;
inline constexpr float kSwingHeightClearance_m = 0.090f;  // swing height <= height - this
inline constexpr float kLowWalkHeight_m = 0.100f;         // walking below it raises the body
inline constexpr float kMaxRoll_rad = 45.0f * kDegToRad;
inline constexpr float kMaxPitch_rad = 40.0f * kDegToRad;
inline constexpr float kMaxYaw_rad = 50.0f * kDegToRad;
inline constexpr float kMaxStepX_m = 0.250f;
inline constexpr float kMaxStepY_m = 0.150f;
inline constexpr float kSlantStep_m = 0.005f;  // per gamepad message
inline constexpr float kMaxSlantX_m = 0.150f;
inline constexpr float kMaxSlantY_m = 0.100f;

// Gaits (spec gait table).
inline constexpr uint32_t kTrotCycle_us = 800000;
inline constexpr uint32_t kTrotSwing_us = 400000;
inline constexpr uint32_t kShortTrotCycle_us = 800000;
inline constexpr uint32_t kShortTrotSwing_us = 200000;
inline constexpr uint32_t kWalkBaseCycle_us = 1500000;  // four swing slots, without leans
inline constexpr uint32_t kWalkSwing_us = 300000;       // 0.2 x base cycle
inline constexpr uint32_t kWalkLean_us = 500000;        // each of the two body shifts
inline constexpr float kWalkLean_m = 0.050f;            // sideways body shift amplitude
inline constexpr float kWalkMaxStepFwd_m = 0.250f;      // walk-gait stride clamps: beyond them
inline constexpr float kWalkMaxStepBack_m = 0.080f;     // the 50 mm lean cannot keep the centre
inline constexpr float kWalkMaxStepY_m = 0.050f;        // of mass over the support triangle
inline constexpr float kWalkLeanRate_mps = 0.40f;       // limiter on the shift (walking)
inline constexpr float kShiftReturnRate_mps = 0.10f;    // shift back to 0 after stopping
inline constexpr float kGiveHandShiftX_m = -0.030f;     // body shift before lifting FR
inline constexpr float kGiveHandShiftY_m = 0.060f;
inline constexpr float kGiveHandLift_m = 0.100f;  // FR paw height while giving hand
inline constexpr float kGiveHandReach = 0.5f;     // paw offset = reach x step command
inline constexpr float kGiveHandPawRate_mps = 0.30f;
// Touchdown: a contact counts as an early touchdown only in the swing's descent, after this
// fraction of the swing time (earlier, the lift-off's own load is still on the leg).
inline constexpr float kTouchdownMinSwing = 0.6f;
// Touchdown: the swing's forward motion ends this long before its touchdown; the paw then
// comes down with the stance velocity, so the servos' lag (about 20 ms, plus the 20 ms PWM
// period) does not land it still moving forward. At most half the swing.
inline constexpr uint32_t kTouchdownSettle_us = 80000;
inline constexpr float kTouchdownSettleLift = 0.25f;  // the settle comes down from this x lift
// Touchdown matching: a stance heading to an end further than this off its lift-off point
// (-stride/2; it touched down elsewhere) is steered back to within it by the lift-off.
inline constexpr float kTouchdownMaxStanceGap_m = 0.02f;
// Trots: fraction of the walk's fore-aft balance shift they hold as well.
inline constexpr float kTrotBalanceShift = 0.0f;
// Linear swings: blend of the fore-aft and sideways progress from linear in time (0) to a
// smoothstep (1), so the paw rises before it moves forward and comes down nearly vertically.
inline constexpr float kSwingEase = 0.0f;
// Cyclic gaits: the gait's output held for this long, counted from the gait's start (0: a new
// output every step). At the servos' 20 ms PWM frame every frame carries one held output, the
// same sequence whatever the frame's phase to the gait (only delayed by it).
inline constexpr uint32_t kGaitFrameHold_us = 0;
// Climbing touchdowns: on a climb steeper than the on slope (the ground estimate under the
// stance paws) the trots land matched whatever touchdown_matching says; back to the
// configured touchdowns below the off slope (hysteresis, so a trot's sway does not toggle it).
inline constexpr bool kClimbMatching = true;
inline constexpr float kClimbOnSlope_rad = 0.20943951f;   // 12 deg
inline constexpr float kClimbOffSlope_rad = 0.15707963f;  // 9 deg
// Climbing swings: on a climb steeper than the ease slope (the same ground estimate) the linear
// swings are eased at least this much (swing_ease): a paw lands with the body's speed instead of
// the swing's, so the ramp's foot, below the matched touchdowns' on slope, is not lost to the
// landing kick. 0: the configured swing_ease everywhere.
inline constexpr float kClimbEase = 1.0f;
inline constexpr float kClimbEaseSlope_rad = 0.06981317f;  // 4 deg
// Climbing touchdowns, with a load: while they act, a contact in the swing's descent ends the
// swing (touchdown_from_contact), so a rear paw that meets the ramp early is not driven on into
// it, and the servo commands add the stance legs' deflection (compliance_compensation), so the
// loaded rear legs do not sag and pitch the body up over the diagonal.
inline constexpr bool kClimbTouchdownFromContact = true;
inline constexpr bool kClimbCompliance = true;
// Descending touchdowns: on a descent steeper than the on slope (the ground estimate falling
// away ahead) the trots land matched whatever touchdown_matching says; back to the configured
// touchdowns below the off slope (controller/README.md, "Descending touchdowns").
inline constexpr bool kDescentMatching = true;
inline constexpr float kDescentOnSlope_rad = 0.20943951f;   // 12 deg
inline constexpr float kDescentOffSlope_rad = 0.06981317f;  // 4 deg: on until the rear paws leave the ramp
// Classic-trot touchdowns: the classic trot (type 1) lands matched while the stick's strides
// (before any velocity trim) are at most the on stride, and with linear segments again above
// the off stride (hysteresis). Matched, its paws land without the kick that starts its roll
// and pitch sway; at 80 % of the full stride the matched trot loses its heading instead
// (controller/README.md, "Classic-trot touchdowns").
inline constexpr bool kTrotMatching = true;
inline constexpr float kTrotMatchingOnStride_m = 0.175f;    // 70 % of the full fore-aft stride
inline constexpr float kTrotMatchingOffStride_m = 0.1875f;  // 75 %
// While it lands matched the classic trot also holds at least this fraction of the balance
// shift (the centre of mass over the stance diagonal) and lifts its swings at most this high:
// over its 0.4 s swings the body tips about the stance diagonal toward the rear swinging paw,
// which touches down early and is dragged; the shift and the lower swing keep the body over
// the diagonal (controller/README.md, "Classic-trot touchdowns").
inline constexpr float kTrotMatchingBalanceShift = 0.75f;
inline constexpr float kTrotMatchingSwingHeight_m = 0.03f;
// Walk touchdowns: the walk lands matched whatever touchdown_matching says, and its servo
// commands add the stance legs' deflection under their weight shares (compliance_compensation
// in the walk alone): its stance paws slip 14 mm per step against 24-25 mm on linear
// touchdowns without the compensation (controller/README.md, "Walk touchdowns").
inline constexpr bool kWalkMatching = true;
inline constexpr bool kWalkCompliance = true;
// Short-swing-trot touchdowns: the short-swing trot (type 3) lands matched and holds this
// fraction of the balance shift (the centre of mass over the stance diagonal) unless its linear
// swings are eased (swing_ease configured, or the climbing swings on a climb): those lift
// before they move forward and clear a riser ahead, where the matched swing, moving forward
// as it rises, strikes it. Its linear touchdowns kick the landing paw forward and, the centre
// of mass ahead of the stance diagonal, the body tips onto the swinging front paw: the stance
// paws slip 34-40 mm per step forward and 55-61 mm backward against 5-6 mm matched with the
// shift. Off by default until the loop's steep climbs and the weak-servo rule keep up with it
// (controller/README.md, "Short-swing-trot touchdowns").
inline constexpr bool kShortTrotMatching = false;
inline constexpr float kShortTrotMatchingBalanceShift = 1.0f;
// Trotting in place: once a trot has run with the stick's strides within the rest stride (the
// stick centred) for the rest delay (a stride or a stop soon after is left alone), it lands
// matched with the rest settle and holds at least the rest fraction of the balance shift: the
// centre of mass over the stance diagonal and the swing paws set down slowly, so the body
// neither tips onto a swinging front paw nor is kicked by a landing (controller/README.md,
// "Trotting in place").
inline constexpr bool kRestTouchdowns = false;
inline constexpr float kRestMaxStride_m = 0.01f;  // stick strides up to this count as rest
inline constexpr uint32_t kRestDelay_us = 0;      // centred this long before the rest touchdowns act
inline constexpr float kRestSettle = 0.375f;      // matched settle at rest, fraction of the swing
inline constexpr float kRestBalanceShift = 1.0f;  // fraction of balance_shift_x_m held at rest

// Body planner rate limits (sticks and per-message steps become smooth motions).
inline constexpr float kPoseAngleRate_radps = 2.0f;
inline constexpr float kPoseHeightRate_mps = 0.25f;
inline constexpr float kPoseSlantRate_mps = 0.25f;

// Servo compliance compensation: a position servo holds a load torque only with a position
// error, torque / stiffness (RDS5160: 7 N·m over the 4 deg full-drive error less its 0.3 deg
// deadband, 108 N·m/rad). Under the body's weight the legs so deflect by 1-2 mm at the paw,
// splaying the stance paws outward, so the ground holds them with a standing squeeze (3-4 N
// sideways and fore-aft at 10-15 N of load) that slides whichever paw is unloaded. The
// command adds each stance leg's expected deflection under its share of the weight.
inline constexpr bool kComplianceCompensation = false;
inline constexpr float kComplianceStiffness_Nm_per_rad = 108.0f;
inline constexpr float kComplianceWeight_N = 49.0f;          // robot weight the stance legs share (5 kg)
inline constexpr uint32_t kComplianceLoadFilter_us = 30000;  // load share low-pass time

// Feedback.
inline constexpr float kAttitudeGain_per_s = 2.0f;  // integral gain on IMU roll/pitch
inline constexpr float kAttitudeMaxCorrection_rad = 20.0f * kDegToRad;
inline constexpr float kServoIdleCurrent_A = 0.15f;        // model: <servo_type idle_current_A>
inline constexpr float kContactCurrentRef_A = 0.50f;       // load current worth score 1
inline constexpr float kContactCompressionRef_m = 0.003f;  // leg compression worth score 1
inline constexpr float kContactOnScore = 1.0f;
inline constexpr float kContactOffScore = 0.6f;

// Levelling limits: a leak of the correction toward 0 and the legs' reach (level_reach.hpp).
inline constexpr float kAttitudeLeak_per_s = 0.0f;        // correction decay while levelling
inline constexpr float kLevelReachMargin_m = 0.015f;      // leg reach kept free of the correction
inline constexpr float kLevelReachHeightStep_m = 0.005f;  // link-lost height search step
inline constexpr float kLevelReachSlack_m = 0.002f;       // margin a short leg may still lose
inline constexpr float kLevelReachSwingFraction = 1.0f;   // of the swing height kept reachable
// Ground-following levelling: the correction kept near the one the ground under the stance
// paws asks for (level_reach.hpp, ground_window).
inline constexpr float kLevelGroundMargin_rad = 0.0f;  // correction's freedom around it
inline constexpr float kLevelGroundTau_s = 0.06f;      // ground estimate's time constant
inline constexpr float kLevelGroundShift = 0.5f;       // of the body's downhill offset shifted back uphill
inline constexpr float kLevelGroundMinSlope_rad = 7.0f * kDegToRad;      // acts on an axis sloped more than this
inline constexpr float kLevelGroundFullSlope_rad = 12.0f * kDegToRad;    // fully from this slope on
inline constexpr float kLevelGroundGentleMargin_rad = 5.0f * kDegToRad;  // freedom on gentler ground

// IMU plausibility (imu_check.hpp). Full scales: the MPU-9250 as the firmware sets it up
// (GYRO_CONFIG FS_SEL 2: +-1000 deg/s; ACCEL_CONFIG AFS_SEL 2: +-8 g).
inline constexpr float kGravity_mps2 = 9.81f;
inline constexpr uint32_t kImuFrozenTime_us = 100000;  // bit-identical readings this long: frozen
inline constexpr float kImuGyroFullScale_radps = 1000.0f * kDegToRad;
inline constexpr float kImuAccelFullScale_mps2 = 8.0f * kGravity_mps2;
inline constexpr float kImuSaturationFraction = 0.98f;            // |axis| from this fraction of full scale
inline constexpr uint32_t kImuSaturationTime_us = 50000;          // at full scale this long: saturated
inline constexpr uint32_t kImuConsistencyTime_us = 1000000;       // gyro-sum leak, accel low-pass
inline constexpr float kImuGyroTol_rad = 10.0f * kDegToRad;       // attitude change vs gyro integral
inline constexpr float kImuAccelTol_rad = 6.0f * kDegToRad;       // attitude vs gravity direction
inline constexpr float kImuAccelNormTol = 0.3f;                   // |accel| within this fraction of g
inline constexpr float kImuKinematicTol_rad = 30.0f * kDegToRad;  // attitude vs stance paws' plane
inline constexpr uint32_t kImuRecoverTime_us = 1000000;           // every check passing this long: plausible
inline constexpr float kImuFaultLeak_per_s = 1.0f;                // correction decay while implausible

// Failsafes.
inline constexpr uint32_t kLinkHold_us = 500000;    // no gamepad message: hold pose
inline constexpr uint32_t kLinkLost_us = 2000000;   // no gamepad message: lower, stop
inline constexpr float kLinkLostHeight_m = 0.100f;  // body height after link loss
inline constexpr float kFallTilt_rad = 60.0f * kDegToRad;
inline constexpr uint32_t kFallTime_us = 300000;
// Lowered failsafe pose (link lost, servo fault): the tilt its height search levels against is
// low-passed with this time constant; the raw IMU let a rocking body move its own height in
// height-search steps and so keep rocking.
inline constexpr float kFailsafeLevelTau_s = 0.5f;
inline constexpr uint32_t kControlPeriod_us = 1000;

// Velocity loop (leg odometry + IMU heading -> stride trim; controller/README.md).
inline constexpr bool kVelocityLoopEnabled = false;     // on: the strides are trimmed toward the commanded velocity
inline constexpr float kOdomFilterTau_s = 0.4f;         // odometry low-pass time constant
inline constexpr float kPawRadius_m = 0.020f;           // model: the paw link's collision sphere
inline constexpr float kSpeedKp = 0.3f;                 // stride trim per speed error [(m/s)/(m/s)]
inline constexpr bool kSpeedRefFiltered = false;        // on: the error compares the odometry with the command
                                                        // through the same low-pass
inline constexpr bool kWalkSpeedLoop = false;           // on: the speed loop trims the walk's strides too
inline constexpr bool kYieldReach = false;              // on: no stride beyond the stick's while the levelling
                                                        // is cut at the legs' reach
inline constexpr float kSpeedKi_per_s = 1.0f;           // integral gain on the speed error
inline constexpr float kMaxTrimRatio = 0.6f;            // trim at most this part of the command ...
inline constexpr float kMaxTrim_mps = 0.03f;            // ... plus this much
inline constexpr float kVelocityMaxStepX_m = 0.32f;     // trimmed fore-aft stride limit (leg reach)
inline constexpr float kVelocityMaxStepY_m = 0.20f;     // trimmed sideways stride limit (leg reach)
inline constexpr float kHeadingKp_per_stride = 1.2f;    // turn per stride per heading error [rad/rad]
inline constexpr float kHeadingKi_per_stride2 = 0.40f;  // integral gain, per stride of walking [rad/rad]
inline constexpr float kMaxTurn_radps = 0.8f;           // largest heading correction rate
inline constexpr float kMaxHeadingError_rad = 0.35f;    // heading error bound (turn reference follows)
inline constexpr uint32_t kVelocitySettle_us = 800000;  // walking this long before the integrals run
// A leg's readings held (dated before the step) for up to this long: the leg odometry
// extrapolates its last two samples (the firmware reads each leg every 4 ms, 8 ms across its
// PWM burst).
inline constexpr uint32_t kOdomSampleGap_us = 10000;
// Sideways the paw spheres roll as the hips turn the legs about x, which moves their centres
// by the paw radius per radian: counted, the odometry reads a sideways trot's speed, left out
// about 8 % low. Off by default: the loop's feature tests and scenario bounds are set on the
// fore-aft roll alone (controller/README.md, "Velocity loop").
inline constexpr bool kOdomSidewaysRoll = false;

// Slope yield: while the ground under the stance paws slopes more than this fore-aft, the
// trimmed stride is at most the stick's (on a descent the paws slide downhill and the leg
// odometry reads slow; on a climb the levelling needs the legs' reach).
inline constexpr float kSlopeYield_rad = 4.0f * kDegToRad;
// On a climb too (the ground rising in the commanded direction); off, a climb yields only to
// the levelling's reach (velocity.yield_reach).
inline constexpr bool kSlopeYieldUp = true;

// Roll foot placement (placement.hpp): the trots' swings land sideways against the body's
// roll rate. Off by default; placement time, filter, deadband and bound from sweeps of the
// full-stick trot (controller/README.md, "Roll foot placement").
inline constexpr bool kPlacementEnabled = false;
inline constexpr float kPlacementTime_s = 0.03f;         // landing offset per sideways speed [s]
inline constexpr float kPlacementFilter_s = 0.01f;       // roll rate low-pass time constant [s]
inline constexpr float kPlacementDeadband_radps = 0.0f;  // roll rates within this place nothing [rad/s]
inline constexpr float kPlacementMax_m = 0.01f;          // largest sideways offset [m]

// Yaw hold (yaw_hold.hpp): the body yawed over its paws against the IMU's heading error and
// yaw rate, so a touchdown's yaw kick is turned back inside the stance. On by default for the
// classic trot (gait 1) alone; the short-swing trot and the walk take it with `all_gaits`.
inline constexpr bool kYawHoldEnabled = true;
inline constexpr bool kYawHoldAllGaits = false;
inline constexpr float kYawHoldKp = 0.5f;                             // body yaw per heading error [rad/rad]
inline constexpr float kYawHoldKi_per_s = 10.0f;                      // integral gain [1/s]
inline constexpr float kYawHoldKd_s = 0.0f;                           // body yaw per yaw rate [rad/(rad/s)]
inline constexpr float kYawHoldMaxCorrection_rad = 8.0f * kDegToRad;  // largest body yaw over the paws
inline constexpr float kYawHoldMaxRate_radps = 2.0f;                  // fastest change of that yaw
inline constexpr float kYawHoldTurnPerStride = 1.0f;                  // stride turn per body yaw [rad/rad]

// Servo fault monitor (controller/README.md, "Servo fault monitor"). The servo's full-drive
// current from the RDS5160 rating (models/hyperdog.urdf): stall 7 N·m at 8.4 V, 0.15 s/60 deg.
inline constexpr uint32_t kFaultWindow_us = 40000;                 // command history: PWM frame + servo lag
inline constexpr uint32_t kFaultFilter_us = 20000;                 // speed and current filter time constant
inline constexpr float kFaultStallCurrent_A = 5.82f;               // full drive at rest (8.4 V / 1.444 ohm)
inline constexpr float kFaultNoLoadSpeed_radps = 6.98f;            // full drive draws nothing at this speed
inline constexpr float kFaultDeadCurrentMax_A = 0.05f;             // below the 0.15 A idle: unpowered
inline constexpr float kFaultDeadErrorMin_rad = 1.5f * kDegToRad;  // deadband 0.3 + pulse step 0.66 deg, with margin
inline constexpr uint32_t kFaultDeadTime_us = 100000;
// A powered servo draws its idle current or more; a healthy one's filtered current crosses
// below dead_current_max_A only as it turns from driving to braking, for at most 50 ms over the
// bundled scenarios. Held dead_quiet_time_us (150 ms separates them) it is dead whatever the
// error: a dead servo whose leg the others carry along its commanded path shows no tracking
// error. Off (0) by default: a board or a test bench that reads no servo current reads 0 A.
inline constexpr uint32_t kFaultDeadQuietTime_us = 0;
inline constexpr float kFaultStuckErrorMin_rad = 12.0f * kDegToRad;
inline constexpr float kFaultStuckMotionMax_rad = 4.0f * kDegToRad;  // a jam rocks ~2.5 deg at touchdowns
inline constexpr float kFaultStuckCurrentRatioMin = 0.6f;            // of the full-drive current
inline constexpr float kFaultStuckCurrentSpreadMax_A = 0.45f;        // a jam's current moves only with the battery
inline constexpr uint32_t kFaultStuckTime_us = 150000;
inline constexpr float kFaultWeakErrorMin_rad = 6.0f * kDegToRad;  // beyond the 4 deg full-drive error
inline constexpr float kFaultWeakFullDriveMin_A = 2.0f;            // judged only where full drive draws this
inline constexpr float kFaultWeakCurrentRatioMax = 0.55f;          // of the full-drive current
inline constexpr uint32_t kFaultWeakTime_us = 100000;

// ---- Parameter structs ----

/// Geometry of one leg, from the model's joint origins (no defaults: the loader fills it).
struct LegGeometry {
  Vec3f hip_pos_body_m{};     // hip (abduction) axis point in the body frame [m]
  float hip_link_m = 0;       // lateral hip axis -> upper axis, signed: + left legs [m]
  float upper_m = 0;          // upper axis -> knee axis [m]
  float lower_m = 0;          // knee axis -> paw centre [m]
  float pitch_axis_sign = 0;  // upper and knee axes are pitch_axis_sign * y (+1 or -1)
};

/// Joint range in joint space [rad], from the model's <limit lower upper>.
struct JointLimits {
  float min_rad = 0;
  float max_rad = 0;
};

/// Pulse <-> servo angle of one channel, in servo space (models/README.md <servo>).
struct ServoCalibration {
  float center_us = 1500;  // pulse at center_rad [us]
  float us_per_rad = 0;    // pulse slope [us/rad] (us_per_deg x 180/pi)
  float center_rad = 0;    // servo angle at center_us [rad]
  float direction = 1;     // +1 or -1
  float min_us = 500;      // pulse clamp [us]
  float max_us = 2500;
};

/// Teleop constants (spec teleop table).
struct TeleopParams {
  uint32_t toggle_debounce_us = kToggleDebounce_us;
  float axis_threshold = kAxisPressThreshold;
  float default_height_m = kDefaultHeight_m;
  float default_swing_height_m = kDefaultSwingHeight_m;
  float height_step_m = kHeightStep_m;
  float height_min_m = kHeightMin_m;
  float height_max_m = kHeightMax_m;
  float swing_height_min_m = kSwingHeightMin_m;
  float swing_height_clearance_m = kSwingHeightClearance_m;
  float low_walk_height_m = kLowWalkHeight_m;
  float max_roll_rad = kMaxRoll_rad;
  float max_pitch_rad = kMaxPitch_rad;
  float max_yaw_rad = kMaxYaw_rad;
  float max_step_x_m = kMaxStepX_m;
  float max_step_y_m = kMaxStepY_m;
  float slant_step_m = kSlantStep_m;
  float max_slant_x_m = kMaxSlantX_m;
  float max_slant_y_m = kMaxSlantY_m;
};

/// Gait constants (spec gait table); times in integer microseconds.
struct GaitParams {
  uint32_t trot_cycle_us = kTrotCycle_us;
  uint32_t trot_swing_us = kTrotSwing_us;
  uint32_t short_trot_cycle_us = kShortTrotCycle_us;
  uint32_t short_trot_swing_us = kShortTrotSwing_us;
  uint32_t walk_base_cycle_us = kWalkBaseCycle_us;
  uint32_t walk_swing_us = kWalkSwing_us;
  uint32_t walk_lean_us = kWalkLean_us;
  float walk_lean_m = kWalkLean_m;
  // Model-derived (the loader fills it): fore-aft body shift that puts the centre of mass
  // over the middle of the neutral support polygon, held while the walk gait runs [m].
  float balance_shift_x_m = 0;
  float walk_max_step_fwd_m = kWalkMaxStepFwd_m;
  float walk_max_step_back_m = kWalkMaxStepBack_m;
  float walk_max_step_y_m = kWalkMaxStepY_m;
  float walk_lean_rate_mps = kWalkLeanRate_mps;
  float shift_return_rate_mps = kShiftReturnRate_mps;
  float give_hand_shift_x_m = kGiveHandShiftX_m;
  float give_hand_shift_y_m = kGiveHandShiftY_m;
  float give_hand_lift_m = kGiveHandLift_m;
  float give_hand_reach = kGiveHandReach;
  float give_hand_paw_rate_mps = kGiveHandPawRate_mps;
  // Touchdown: swings that leave and land with the stance velocity (the paw's body-frame
  // velocity equal to the stance paws', so its velocity over the ground is ~0) and stances
  // that move every stance paw with the commanded body velocity; off: linear segments
  // (the default: controller/README.md, "Touchdown matching", says why).
  bool touchdown_matching = false;
  // A paw whose contact estimate comes on in the swing's descent touches down there: the
  // swing ends early and the paw stays where it landed (needs touchdown_matching).
  bool touchdown_from_contact = false;
  float touchdown_min_swing = kTouchdownMinSwing;               // fraction of the swing time
  uint32_t touchdown_settle_us = kTouchdownSettle_us;           // matched swing: final part at stance velocity
  float touchdown_settle_lift = kTouchdownSettleLift;           // its start height, a fraction of the lift
  float touchdown_max_stance_gap_m = kTouchdownMaxStanceGap_m;  // matched stance: end within this of -stride/2
  // Trot balance shift: the trots hold this fraction of balance_shift_x_m too, so the centre
  // of mass lies on the diagonal the two stance paws span (0: the body centred over the
  // neutral points, the centre of mass ahead of that line: the body tips toward the swinging
  // front paw, which lands early and is dragged).
  float trot_balance_shift = kTrotBalanceShift;
  // Linear swings: the paw's progress along the stride eased from linear (0) to a smoothstep
  // (1): it lifts before moving forward and lands nearly vertically (a riser in front of a
  // lift-off point or just past a landing point is not struck).
  float swing_ease = kSwingEase;
  // Classic-trot touchdowns: matched up to the on stride, linear above the off stride.
  bool trot_matching = kTrotMatching;
  float trot_matching_on_stride_m = kTrotMatchingOnStride_m;        // [m]
  float trot_matching_off_stride_m = kTrotMatchingOffStride_m;      // [m]
  float trot_matching_balance_shift = kTrotMatchingBalanceShift;    // least trot_balance_shift while matched
  float trot_matching_swing_height_m = kTrotMatchingSwingHeight_m;  // [m] highest swing lift while matched (0: none)
  // Frame hold: while a cyclic gait runs or stops, the gait is evaluated at t0 + k x this only
  // and its output held in between (controller/README.md, "Gait frame hold").
  uint32_t frame_hold_us = kGaitFrameHold_us;
  // Climbing touchdowns (kClimbMatching above): a linear swing still moves forward at its
  // full speed when it lands, and on a steep climb that kick drives the body down the ramp
  // while the stance paws already push near the friction limit, so they slide.
  bool climb_matching = kClimbMatching;
  float climb_on_slope_rad = kClimbOnSlope_rad;    // climb steeper than this: matched touchdowns
  float climb_off_slope_rad = kClimbOffSlope_rad;  // climb below this: the configured touchdowns
  // Climbing swings (kClimbEase above): the linear swings' least ease on a climb.
  float climb_ease = kClimbEase;                     // least swing_ease on a climb, 0..1
  float climb_ease_slope_rad = kClimbEaseSlope_rad;  // climb steeper than this: eased swings
  // While the climbing touchdowns act (kClimbTouchdownFromContact, kClimbCompliance above).
  bool climb_touchdown_from_contact = kClimbTouchdownFromContact;  // early touchdowns on a contact
  bool climb_compliance = kClimbCompliance;                        // servo compliance compensation
  // Descending touchdowns (kDescentMatching above): a linear swing's landing kick, sampled
  // by the PWM frame, pitches the body over its downhill paws, and at a descent's foot the
  // swing drags its paw over the flat that rises above the ramp's plane.
  bool descent_matching = kDescentMatching;
  float descent_on_slope_rad = kDescentOnSlope_rad;    // descent steeper than this: matched touchdowns
  float descent_off_slope_rad = kDescentOffSlope_rad;  // descent below this: the configured touchdowns
  // Trotting in place (kRestTouchdowns above).
  bool rest_touchdowns = kRestTouchdowns;
  float rest_max_stride_m = kRestMaxStride_m;    // stick strides (x, y or turn) within this: at rest [m]
  uint32_t rest_delay_us = kRestDelay_us;        // centred this long before it acts [us]
  float rest_settle = kRestSettle;               // matched settle while at rest, fraction of the swing
  float rest_balance_shift = kRestBalanceShift;  // least fraction of balance_shift_x_m at rest
  // Walk touchdowns (kWalkMatching above).
  bool walk_matching = kWalkMatching;      // the walk lands matched
  bool walk_compliance = kWalkCompliance;  // servo compliance compensation while walking
  // Short-swing-trot touchdowns (kShortTrotMatching above).
  bool short_trot_matching = kShortTrotMatching;
  float short_trot_matching_balance_shift = kShortTrotMatchingBalanceShift;  // least trot_balance_shift while matched
};

/// Body planner constants.
struct PlannerParams {
  float angle_rate_radps = kPoseAngleRate_radps;
  float height_rate_mps = kPoseHeightRate_mps;
  float slant_rate_mps = kPoseSlantRate_mps;
  // Servo compliance compensation (kComplianceCompensation above).
  bool compliance_compensation = kComplianceCompensation;
  float compliance_stiffness_Nm_per_rad = kComplianceStiffness_Nm_per_rad;  // servo torque per error [N·m/rad]
  float compliance_weight_N = kComplianceWeight_N;                          // weight on the stance legs [N]
  uint32_t compliance_load_filter_us = kComplianceLoadFilter_us;            // load share filter time [us]
};

/// Feedback constants: IMU levelling and paw contact detection.
struct FeedbackParams {
  bool attitude_enabled = true;  // IMU levelling on/off
  float attitude_gain_per_s = kAttitudeGain_per_s;
  float attitude_max_correction_rad = kAttitudeMaxCorrection_rad;
  float servo_idle_current_A = kServoIdleCurrent_A;
  float contact_current_ref_A = kContactCurrentRef_A;
  float contact_compression_ref_m = kContactCompressionRef_m;
  float contact_on_score = kContactOnScore;
  float contact_off_score = kContactOffScore;
  float attitude_leak_per_s = kAttitudeLeak_per_s;              // levelling: correction decay toward 0 [1/s]
  bool level_reach_enabled = true;                              // limit the correction to the legs' reach
  float level_reach_margin_m = kLevelReachMargin_m;             // reach left free at every paw target [m]
  float level_reach_height_step_m = kLevelReachHeightStep_m;    // link-lost height search step [m]
  float level_reach_slack_m = kLevelReachSlack_m;               // reach a short leg may still lose [m]
  float level_reach_swing_fraction = kLevelReachSwingFraction;  // of the swing lift kept reachable
  bool level_ground_enabled = false;                            // keep the correction near the ground's
  float level_ground_margin_rad = kLevelGroundMargin_rad;       // freedom around the ground's [rad]
  float level_ground_tau_s = kLevelGroundTau_s;                 // ground estimate time constant [s]
  float level_ground_shift = kLevelGroundShift;                 // of height x slope shifted uphill
  float level_ground_min_slope_rad = kLevelGroundMinSlope_rad;  // acts on an axis sloped more [rad]

  // Ground-following hand-over: the window's margin and the shift blend in with the slope.
  float level_ground_full_slope_rad = kLevelGroundFullSlope_rad;        // fully from this slope [rad]
  float level_ground_gentle_margin_rad = kLevelGroundGentleMargin_rad;  // window below min slope [rad]
};

/// IMU plausibility constants (imu_check.hpp).
struct ImuCheckParams {
  bool enabled = true;                                    // check on/off (off: the IMU is trusted)
  uint32_t frozen_time_us = kImuFrozenTime_us;            // [us]
  float gyro_full_scale_radps = kImuGyroFullScale_radps;  // [rad/s]
  float accel_full_scale_mps2 = kImuAccelFullScale_mps2;  // [m/s^2]
  float saturation_fraction = kImuSaturationFraction;     // of full scale
  uint32_t saturation_time_us = kImuSaturationTime_us;    // [us]
  uint32_t consistency_time_us = kImuConsistencyTime_us;  // [us]
  float gyro_tol_rad = kImuGyroTol_rad;                   // [rad]
  float accel_tol_rad = kImuAccelTol_rad;                 // [rad]
  float accel_norm_tol = kImuAccelNormTol;                // fraction of g
  float kinematic_tol_rad = kImuKinematicTol_rad;         // [rad]
  uint32_t recover_time_us = kImuRecoverTime_us;          // [us]
  float fault_leak_per_s = kImuFaultLeak_per_s;           // [1/s]
};

/// Failsafe constants.
struct FailsafeParams {
  uint32_t link_hold_us = kLinkHold_us;
  uint32_t link_lost_us = kLinkLost_us;
  float link_lost_height_m = kLinkLostHeight_m;
  float fall_tilt_rad = kFallTilt_rad;
  uint32_t fall_time_us = kFallTime_us;
  float level_tilt_tau_s = kFailsafeLevelTau_s;  // lowered pose: low-pass of the tilt its height levels against [s]
};

/// Velocity loop constants: leg odometry and the stride / heading trim.
struct VelocityParams {
  bool enabled = kVelocityLoopEnabled;                    // loop on/off (off: the gait gets the stick's strides)
  float odom_filter_tau_s = kOdomFilterTau_s;             // odometry low-pass time constant [s]
  float paw_radius_m = kPawRadius_m;                      // the paw rolls on it (model-derived) [m]
  uint32_t odom_sample_gap_us = kOdomSampleGap_us;        // held readings extrapolated this long (0: raw) [us]
  bool odom_sideways_roll = kOdomSidewaysRoll;            // the paws' roll with the hips counted
  float speed_kp = kSpeedKp;                              // proportional gain [(m/s)/(m/s)]
  bool speed_ref_filtered = kSpeedRefFiltered;            // error against the low-passed command (off: the command)
  float speed_ki_per_s = kSpeedKi_per_s;                  // integral gain [1/s]
  bool walk_speed = kWalkSpeedLoop;                       // speed loop in the walk gait (off: trots only)
  bool yield_reach = kYieldReach;                         // reach-cut levelling: the stride at most the stick's
  float max_trim_ratio = kMaxTrimRatio;                   // |trim| <= ratio x |command| + max_trim_mps
  float max_trim_mps = kMaxTrim_mps;                      // [m/s]
  float max_step_x_m = kVelocityMaxStepX_m;               // trimmed stride limits (trot gaits) [m]
  float max_step_y_m = kVelocityMaxStepY_m;               // [m]
  float heading_kp_per_stride = kHeadingKp_per_stride;    // turn per stride per heading error [rad/rad]
  float heading_ki_per_stride2 = kHeadingKi_per_stride2;  // integral gain per stride of walking [rad/rad]
  float max_turn_radps = kMaxTurn_radps;                  // largest heading correction [rad/s]
  float max_heading_error_rad = kMaxHeadingError_rad;     // [rad]
  uint32_t settle_us = kVelocitySettle_us;                // integrals start this long after the gait [us]
  float slope_yield_rad = kSlopeYield_rad;                // fore-aft slope beyond it: stride at most the stick's [rad]
  bool slope_yield_up = kSlopeYieldUp;                    // the slope yield on climbs too (off: descents alone)
};

/// Roll foot placement constants (placement.hpp).
struct PlacementParams {
  bool enabled = kPlacementEnabled;                 // placement on/off (off: the swings land as planned)
  float time_s = kPlacementTime_s;                  // landing offset per sideways speed [s]
  float filter_s = kPlacementFilter_s;              // roll rate low-pass time constant [s]
  float deadband_radps = kPlacementDeadband_radps;  // roll rates within this place nothing [rad/s]
  float max_m = kPlacementMax_m;                    // largest sideways offset [m]
};

/// Yaw hold constants (yaw_hold.hpp).
struct YawHoldParams {
  bool enabled = kYawHoldEnabled;                        // hold on/off (off: no body yaw added)
  bool all_gaits = kYawHoldAllGaits;                     // every cyclic gait (off: the classic trot alone)
  float kp = kYawHoldKp;                                 // body yaw per heading error [rad/rad]
  float ki_per_s = kYawHoldKi_per_s;                     // integral gain [1/s]
  float kd_s = kYawHoldKd_s;                             // body yaw per yaw rate [rad/(rad/s)]
  float max_correction_rad = kYawHoldMaxCorrection_rad;  // largest body yaw over the paws [rad]
  float max_rate_radps = kYawHoldMaxRate_radps;          // fastest change of it [rad/s]
  float turn_per_stride = kYawHoldTurnPerStride;         // stride turn per body yaw over the paws [rad/rad]
};

/// Servo fault monitor constants (servo_faults.hpp).
struct ServoFaultParams {
  bool enabled = true;                                         // monitor and its failsafe on/off
  uint32_t window_us = kFaultWindow_us;                        // commands this old still count as tracked [us]
  uint32_t filter_us = kFaultFilter_us;                        // speed and current filter time constant [us]
  float stall_current_A = kFaultStallCurrent_A;                // full-drive current at rest [A]
  float no_load_speed_radps = kFaultNoLoadSpeed_radps;         // full-drive current falls to 0 at this speed [rad/s]
  float dead_current_max_A = kFaultDeadCurrentMax_A;           // dead: current below this [A] ...
  float dead_error_min_rad = kFaultDeadErrorMin_rad;           // ... with a tracking error above this [rad]
  uint32_t dead_time_us = kFaultDeadTime_us;                   // ... held this long [us]
  uint32_t dead_quiet_time_us = kFaultDeadQuietTime_us;        // dead: current below the above this long (0: off) [us]
  float stuck_error_min_rad = kFaultStuckErrorMin_rad;         // stuck: error above this [rad] ...
  float stuck_motion_max_rad = kFaultStuckMotionMax_rad;       // ... the angle within this of its onset value [rad] ...
  float stuck_current_ratio_min = kFaultStuckCurrentRatioMin;  // ... current at least this x full drive ...
  bool stuck_flat_current = true;                              // ... and, when on, the filtered current flat:
  float stuck_current_spread_max_A = kFaultStuckCurrentSpreadMax_A;  // its filtered max - min at most this [A] ...
  uint32_t stuck_time_us = kFaultStuckTime_us;                       // ... held this long [us]
  float weak_error_min_rad = kFaultWeakErrorMin_rad;                 // weak: error above this [rad] ...
  float weak_full_drive_min_A = kFaultWeakFullDriveMin_A;            // ... where full drive draws at least this [A] ...
  float weak_current_ratio_max = kFaultWeakCurrentRatioMax;          // ... current below this x full drive ...
  uint32_t weak_time_us = kFaultWeakTime_us;                         // ... held this long [us]
};

/// Everything constant. Geometry, limits, neutral points and calibration come from the
/// model file (a loader fills them); the rest are the named defaults above.
struct ControllerParams {
  std::array<LegGeometry, kNumLegs> leg{};            // per leg, FR FL BR BL
  std::array<JointLimits, kNumJoints> joint_limit{};  // joint space, 3 * leg + k
  float neutral_x_front_m = 0;                        // <gait neutral_x_front_m>: paw x offset from the hip [m]
  float neutral_x_back_m = 0;                         // <gait neutral_x_back_m>
  std::array<ServoCalibration, kNumJoints> servo{};   // per channel, servo space
  uint32_t control_period_us = kControlPeriod_us;     // nominal step period [us]
  TeleopParams teleop{};
  GaitParams gait{};
  PlannerParams planner{};
  FeedbackParams feedback{};
  ImuCheckParams imu_check{};
  FailsafeParams failsafe{};
  VelocityParams velocity{};
  YawHoldParams yaw_hold{};
  PlacementParams placement{};
  ServoFaultParams faults{};
};

}  // namespace hyperdog::controller
