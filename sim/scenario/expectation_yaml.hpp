#pragma once
// The scenario file's `expect` section -> Expectations.

#include "sim/scenario/scenario.hpp"
#include "sim/scenario/yaml_reader.hpp"

namespace hyperdog::sim {

/// Reads `expect` from the top-level map into s.expectations when present.
/// Throws ScenarioError naming file, line and key.
void read_expectations(YamlMap& top, Scenario& s);

}  // namespace hyperdog::sim
