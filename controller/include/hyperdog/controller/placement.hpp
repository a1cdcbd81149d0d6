// Roll foot placement: a trot's two stance paws lie on one diagonal, so nothing but the next
// touchdown holds the body from rolling about that line. While a trot runs, its linear swings
// land sideways by -time_s x height x (the body's roll rate beyond a deadband), bounded by
// max_m: toward the side the body is falling to, so the landing pair catches it. This is
// Raibert's lateral foot placement with the roll rate standing for the body's sideways speed
// over the stance diagonal (a body at height h rolling at w moves sideways at -w h).
#pragma once

#include "hyperdog/controller/params.hpp"

namespace hyperdog::controller {

/// Foot placement memory.
struct PlacementState {
  float roll_rate_radps = 0;  // low-passed IMU roll rate [rad/s]
};

/// What the placement reads.
struct PlacementInput {
  bool trotting = false;    // a trot (1 or 3) runs
  bool imu_usable = false;  // IMU valid, finite and plausible
  float gyro_x_radps = 0;   // IMU roll rate (body x) [rad/s]
  float height_m = 0;       // commanded body height [m]
  float dt_s = 0;           // time since the previous step [s]
};

/// One step: the IMU's roll rate is low-passed (filter_s); without a usable IMU the filter
/// decays to 0 (a 0 rate in). While `in.trotting` with `p.enabled`, returns the sideways
/// placement of the swings' landing points (body y, left positive) [m], else 0.
float placement_step(const PlacementParams& p, PlacementState& s, const PlacementInput& in);

}  // namespace hyperdog::controller
