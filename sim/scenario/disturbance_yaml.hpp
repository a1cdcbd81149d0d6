#pragma once
// The scenario file's `disturbances` section -> Disturbances.

#include "sim/scenario/scenario.hpp"
#include "sim/yaml/yaml_reader.hpp"

namespace hyperdog::sim {

/// Reads `disturbances` from the top-level map into s.disturbances when present; times must
/// lie in [0, s.duration_s]. Throws ScenarioError naming file, line and key.
void read_disturbances(YamlMap& top, Scenario& s);

}  // namespace hyperdog::sim
