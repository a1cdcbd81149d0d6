#pragma once
// `no_fall`: the base never touches anything and the tilt stays <= tilt_deg.

#include "sim/expect/expectation.hpp"

namespace hyperdog::sim {

/// The tilt that counts as a fall by default (also the `fallen` event's).
inline constexpr double kFallTilt_deg = 60.0;

struct NoFallParams final : ExpectationParams {
  double tilt_deg = kFallTilt_deg;  // a tilt above this is a fall [deg]
};

}  // namespace hyperdog::sim
