// Roll foot placement (placement.hpp).

#include "hyperdog/controller/placement.hpp"

#include "hyperdog/controller/scalar.hpp"

namespace hyperdog::controller {

float placement_step(const PlacementParams& p, PlacementState& s, const PlacementInput& in) {
  if (!p.enabled) {
    s.roll_rate_radps = 0.0f;
    return 0.0f;
  }
  // Without a usable IMU the filtered rate decays to 0, so a landing point moved by the
  // placement goes back over the filter time, not in one step.
  const float w_radps = in.imu_usable ? in.gyro_x_radps : 0.0f;
  s.roll_rate_radps += lowpass_gain(in.dt_s, p.filter_s) * (w_radps - s.roll_rate_radps);
  if (!in.trotting) return 0.0f;
  const float w = s.roll_rate_radps;
  const float beyond_radps = w - clampf(w, -p.deadband_radps, p.deadband_radps);
  return clampf(-p.time_s * in.height_m * beyond_radps, -p.max_m, p.max_m);
}

}  // namespace hyperdog::controller
