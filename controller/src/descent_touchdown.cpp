// Descending touchdowns.
#include "hyperdog/controller/descent_touchdown.hpp"

namespace hyperdog::controller {

bool descent_matching_step(const GaitParams& p, const GroundState& g, bool descending) {
  if (!p.descent_matching || !g.valid) return false;
  const float descent_rad = ground_pitch_rad(g);
  if (descent_rad > p.descent_on_slope_rad) return true;
  if (descent_rad < p.descent_off_slope_rad) return false;
  return descending;
}

}  // namespace hyperdog::controller
