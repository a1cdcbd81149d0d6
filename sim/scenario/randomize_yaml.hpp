#pragma once
// The scenario file's `randomize` section -> Randomization (scenarios/README.md, "randomize").

#include "sim/scenario/scenario.hpp"
#include "sim/yaml/yaml_reader.hpp"

namespace hyperdog::sim {

/// Each key's valid values (a range's min and max both lie in them).
inline constexpr double kMaxLinkMassScale = 10.0;
inline constexpr double kMaxServoTorqueScale = 4.0;
inline constexpr double kMaxServoDeadband_deg = 10.0;
inline constexpr double kMaxSensorNoiseScale = 100.0;
inline constexpr double kPwmFrame_ms = 20.0;  // the 50 Hz servo frame: a phase lies in [0, 20) ms
inline constexpr double kMaxDrop_m = 5.0;

/// Reads `randomize` from the top-level map into s.randomize when present; call after the
/// `initial` section and the timestep are read (drop_m and pwm_phase_ms are checked against
/// them). Throws ScenarioError naming file, line and key.
void read_randomize(YamlMap& top, Scenario& s);

/// Adds a `pwm_phase_ms` range over the whole 20 ms frame ([0, 20 ms - timestep], each whole
/// physics step alike) unless the section has one; call after read_randomize. The range has
/// line 0 (it comes from the command line, `--draw-pwm-phase`).
void add_pwm_phase_range(Scenario& s);

}  // namespace hyperdog::sim
