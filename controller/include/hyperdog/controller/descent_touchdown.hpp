// Descending touchdowns: on a steep descent the trots land matched.
#pragma once

#include "hyperdog/controller/level_reach.hpp"
#include "hyperdog/controller/params.hpp"

namespace hyperdog::controller {

/// Descending touchdowns: whether the trots land matched on this step, from the previous
/// step's `descending` and the ground estimate: on once the ground falls away ahead (pitch > 0)
/// more than gait.descent_on_slope_rad, off again once it falls less than
/// gait.descent_off_slope_rad; always false with gait.descent_matching off or no valid estimate.
bool descent_matching_step(const GaitParams& p, const GroundState& g, bool descending);

}  // namespace hyperdog::controller
