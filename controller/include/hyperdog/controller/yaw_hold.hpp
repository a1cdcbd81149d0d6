// Yaw hold: a fast heading correction inside the stance. While a cyclic gait runs, the body
// is yawed over its paws (the body pose's yaw, as the levelling rolls and pitches it) against
// the IMU's heading error and yaw rate, so a touchdown's yaw kick is turned back within the
// servos' lag instead of waiting for the next stride's turn (velocity loop).
#pragma once

#include "hyperdog/controller/params.hpp"

namespace hyperdog::controller {

/// Yaw hold memory.
struct YawHoldState {
  bool active = false;       // the hold acted at the previous step
  float ref_rad = 0;         // heading held (IMU yaw) [rad]
  float integral_rad = 0;    // integral part of the correction [rad]
  float correction_rad = 0;  // body yaw over the paws added to the pose [rad]
};

/// What the hold reads.
struct YawHoldInput {
  bool hold = false;          // a cyclic gait runs on a normal link with no turn commanded
  bool classic_trot = false;  // that gait is the classic trot (GaitType::kTrot)
  bool imu_usable = false;    // IMU valid, finite and plausible
  float imu_yaw_rad = 0;      // IMU heading [rad]
  float gyro_z_radps = 0;     // IMU yaw rate (body z) [rad/s]
  float dt_s = 0;             // time since the previous step [s]
};

/// Reset: no correction.
void yaw_hold_init(YawHoldState& s);

/// One step: while `in.hold` with a usable IMU (and the gait the classic trot unless
/// `all_gaits`), correction = -(kp e + ki integral of e + kd yaw rate), e the heading error
/// against the heading held since the hold began, bounded by `max_correction_rad` and moved at
/// most `max_rate_radps`; otherwise the correction returns to 0 at that rate and the held
/// heading follows the IMU. Returns the correction [rad].
float yaw_hold_step(const YawHoldParams& p, YawHoldState& s, const YawHoldInput& in);

}  // namespace hyperdog::controller
