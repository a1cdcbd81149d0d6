#pragma once
// The scenario for its seed: each `randomize:` range (scenarios/README.md, "randomize") drawn
// once and written where the scenario keeps that parameter, before the simulation is built,
// so everything downstream reads an ordinary scenario.
//
// Each range draws from its own stream, make_rng_stream(seed, randomize_stream_id(name))
// (sim/sensors/rng.hpp): a range added or removed leaves every other draw unchanged, and the
// same seed gives the same draws on every platform.

#include <cstdint>
#include <string_view>

#include "sim/scenario/scenario.hpp"

namespace hyperdog::sim {

/// The stream id of the range `name` ("ground_friction", "payload_offset_m.x").
uint64_t randomize_stream_id(std::string_view name);

/// The draw of `range` in the run with `seed`: uniform in [lo, hi] (lo when lo == hi);
/// pwm_phase_ms uniform over the whole physics steps of `timestep_s` in the range, in ms.
double draw_range(const RandomRange& range, uint64_t seed, double timestep_s);

/// `s` with its ranges drawn for s.seed and applied: ground_friction to the ground and every
/// terrain piece, robot_friction, a payload (payload_mass_kg at payload_offset_m, 0 where an
/// axis has no range) added to the disturbances, drop_m, yaw_deg added to the initial yaw; the
/// rest into s.randomize.variation, which the build applies to the model, the servos, the
/// sensors and the PWM frame. The draws are listed in s.randomize.draws and the ranges
/// emptied, so resolving a resolved scenario changes nothing. A scenario without ranges comes
/// back unchanged.
Scenario resolve_randomization(const Scenario& s);

}  // namespace hyperdog::sim
