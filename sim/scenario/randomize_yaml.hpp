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

}  // namespace hyperdog::sim
