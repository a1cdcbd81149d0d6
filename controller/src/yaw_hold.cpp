// Yaw hold: the body's yaw over its paws against the IMU's heading error and yaw rate.
#include "hyperdog/controller/yaw_hold.hpp"

#include "hyperdog/controller/scalar.hpp"

namespace hyperdog::controller {

void yaw_hold_init(YawHoldState& s) {
  s = YawHoldState{};
}

float yaw_hold_step(const YawHoldParams& p, YawHoldState& s, const YawHoldInput& in) {
  const float max_step_rad = p.max_rate_radps * in.dt_s;
  float target_rad = 0.0f;
  const bool gait_held = p.all_gaits || in.classic_trot;
  if (p.enabled && gait_held && in.hold && in.imu_usable) {
    // The heading of the moment the hold begins is held; the integral starts from the
    // correction still applied, so a hold taken up again does not jump.
    if (!s.active) {
      s.active = true;
      s.ref_rad = in.imu_yaw_rad;
      s.integral_rad = s.correction_rad;
    }
    const float e_rad = wrap_pi(in.imu_yaw_rad - s.ref_rad);
    const float max_rad = p.max_correction_rad;
    s.integral_rad = clampf(s.integral_rad - p.ki_per_s * e_rad * in.dt_s, -max_rad, max_rad);
    target_rad = clampf(s.integral_rad - p.kp * e_rad - p.kd_s * in.gyro_z_radps, -max_rad, max_rad);
  } else {
    s.active = false;
    s.integral_rad = 0.0f;
    s.ref_rad = in.imu_yaw_rad;
  }
  s.correction_rad += clampf(target_rad - s.correction_rad, -max_step_rad, max_step_rad);
  return s.correction_rad;
}

}  // namespace hyperdog::controller
