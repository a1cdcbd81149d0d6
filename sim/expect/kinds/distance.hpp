#pragma once
// `distance`: base displacement over the window, along a world heading or horizontal [m].

#include "sim/expect/expectation.hpp"

namespace hyperdog::sim {

struct DistanceParams final : ExpectationParams {
  Bounds bounds;               // min_m, max_m [m]
  bool has_direction = false;  // along direction_deg; without it the horizontal distance
  double direction_deg = 0.0;  // world heading, 0 = +x, 90 = +y [deg]
};

}  // namespace hyperdog::sim
