// The HyperDog controller: one step function over constant params and mutable state,
// gamepad + sensors + time in, servo commands out. No heap, no clock, no exceptions.
//   teleop -> gait -> body planner (+ IMU levelling) -> IK -> servo map
#pragma once

#include <array>
#include <cstdint>

#include "hyperdog/controller/body_planner.hpp"
#include "hyperdog/controller/feedback.hpp"
#include "hyperdog/controller/gait.hpp"
#include "hyperdog/controller/ik.hpp"
#include "hyperdog/controller/imu_check.hpp"
#include "hyperdog/controller/level_reach.hpp"
#include "hyperdog/controller/params.hpp"
#include "hyperdog/controller/placement.hpp"
#include "hyperdog/controller/servo_faults.hpp"
#include "hyperdog/controller/servo_map.hpp"
#include "hyperdog/controller/teleop.hpp"
#include "hyperdog/controller/velocity_loop.hpp"
#include "hyperdog/controller/yaw_hold.hpp"

namespace hyperdog::controller {

/// Failsafe states (most severe wins: fallen, servo fault, link lost, link hold).
enum class FailsafeState : uint8_t {
  kNormal = 0,
  kLinkHold = 1,    // no gamepad message for > link_hold_us: gait stops, pose held
  kLinkLost = 2,    // no gamepad message for > link_lost_us: body lowered, teleop inactive
  kFallen = 3,      // tilt > fall_tilt_rad for fall_time_us: outputs frozen, servos off
  kServoFault = 4,  // a servo fault latched: gait stops, body lowered level, pose held
};

/// IMU reading (body attitude relative to gravity).
struct Imu {
  float roll_rad = 0, pitch_rad = 0, yaw_rad = 0;
  std::array<float, 3> gyro_radps{};  // body rates, body frame
  std::array<float, 3> accel_mps2{};  // specific force, body frame
  bool valid = false;                 // false: not used
};

/// Sensor feedback.
struct Sensors {
  std::array<float, kNumJoints> servo_angle_rad{};  // measured, servo space
  // When each leg's angles were read [us]; 0: at this step (a reader that reads every leg every
  // step leaves it 0; the firmware reads one leg per tick and holds the others' readings).
  std::array<uint64_t, kNumLegs> angle_read_us{};
  std::array<float, kNumJoints> servo_current_A{};  // per servo
  Imu imu{};
};

/// Everything the controller reads in one step.
struct ControllerInput {
  uint64_t time_us = 0;          // the only clock [us], non-decreasing
  bool gamepad_message = false;  // a new gamepad message arrived since the last step
  Gamepad gamepad{};             // latest gamepad state
  Sensors sensors{};
};

/// Everything the controller produces in one step.
struct ControllerOutput {
  std::array<float, kNumJoints> servo_angle_rad{};  // servo space: FR,FL,BR,BL x [hip, upper, upper+lower]
  std::array<float, kNumJoints> joint_angle_rad{};  // joint space: [hip, upper, knee]
  std::array<float, kNumJoints> pulse_us{};         // via calibration, clamped [us]
  bool servos_enabled = false;                      // false: servos should go limp
  std::array<Vec3f, kNumLegs> paw_target_body_m{};  // IK targets, body frame [m]
  std::array<bool, kNumLegs> ik_clamped{};          // target was outside the workspace
  std::array<bool, kNumLegs> contact{};             // paw contact estimate
  std::array<bool, kNumLegs> in_swing{};            // leg is swinging (or giving hand)
  // Status.
  bool active = false;                   // teleop Start toggle
  bool walking = false;                  // a cyclic gait is running
  GaitType gait_type = GaitType::kTrot;  // selected gait
  FailsafeState failsafe = FailsafeState::kNormal;
  bool fall_detected = false;
  bool input_rejected = false;                           // a non-finite / backward input was dropped
  std::array<ServoFaultKind, kNumJoints> servo_fault{};  // latched servo fault per channel
  // Commanded body motion.
  float vx_mps = 0, vy_mps = 0, yaw_rate_radps = 0;         // body velocity command
  BodyPose body_pose{};                                     // pose over the paws, incl. levelling
  float shift_x_m = 0, shift_y_m = 0;                       // gait body shift (walk lean, give hand) [m]
  float roll_correction_rad = 0, pitch_correction_rad = 0;  // IMU levelling part
  TeleopCommands command{};                                 // teleop commands in use
  // IMU plausibility and reach-aware levelling.
  bool imu_plausible = true;  // false: the IMU is not used for levelling or fall detection
  uint8_t imu_faults = 0;     // checks that failed (ImuFaultBits), held until the IMU recovers
  float level_scale = 1.0f;   // fraction of the levelling correction the legs' reach allows
  // Ground-following levelling: the slope under the stance paws (gravity frame).
  float ground_roll_rad = 0, ground_pitch_rad = 0;
  bool climbing = false;            // climbing touchdowns on (gait.climb_matching)
  bool descending = false;          // descending touchdowns on (gait.descent_matching)
  bool trot_matched = false;        // the classic trot lands with its matched touchdowns (gait.trot_matching)
  bool short_trot_matched = false;  // the short-swing trot lands matched (gait.short_trot_matching)
  // Velocity loop: leg odometry (body frame) and the strides the gait received.
  float odom_vx_mps = 0, odom_vy_mps = 0, odom_yaw_rate_radps = 0;  // estimate [m/s], [rad/s]
  float gait_step_x_m = 0, gait_step_y_m = 0, gait_turn_rad = 0;    // trimmed stride command [m], [rad]
  // Yaw hold: the body's yaw over its paws (part of body_pose.yaw_rad) [rad].
  float yaw_hold_rad = 0;
};

/// All mutable state, fixed size (the caller owns the single instance).
struct ControllerState {
  bool started = false;  // the first step has run
  uint64_t last_time_us = 0;
  uint64_t last_message_us = 0;  // last accepted gamepad message [us]
  TeleopState teleop{};
  GaitState gait{};
  BodyPose pose{};  // rate-limited commanded pose
  ContactState contact{};
  AttitudeState attitude{};
  GroundState ground{};             // slope under the stance paws
  bool climbing = false;            // climbing touchdowns on (climb_matching_step)
  bool descending = false;          // descending touchdowns on (descent_matching_step)
  bool trot_matched = false;        // classic-trot touchdowns on (trot_matching_step)
  bool short_trot_matched = false;  // short-swing-trot touchdowns on (slope_and_rest_gait_params)
  GaitRestState rest{};             // trotting in place (gait_rest_step)
  ImuCheckState imu_check{};
  VelocityState velocity{};
  YawHoldState yaw_hold{};
  PlacementState placement{};
  FailsafeState failsafe = FailsafeState::kNormal;
  // Lowered failsafe pose: the low-passed tilt its height search levels against.
  bool failsafe_tilt_valid = false;
  float failsafe_roll_c_rad = 0, failsafe_pitch_c_rad = 0;
  bool tilted = false;  // tilt above the fall threshold
  uint64_t tilted_since_us = 0;
  bool fallen = false;
  bool fall_start_prev = false;  // Start button at the previous message (fall reset)
  ControllerOutput last{};       // previous output (held when fallen)
  // Servo fault monitor and its latch.
  ServoFaultState faults{};
  bool fault_start_prev = false;  // Start button at the previous message (servo-fault reset)
  // Servo compliance compensation: each leg's filtered share of the weight [N].
  std::array<float, kNumLegs> leg_load_N{};
};

/// Reset `s` to start-up: inactive, standing at the default height.
void init(const ControllerParams& p, ControllerState& s);

/// One controller step at `in.time_us`. Allocates nothing.
void step(const ControllerParams& p, ControllerState& s, const ControllerInput& in, ControllerOutput& out);

}  // namespace hyperdog::controller
