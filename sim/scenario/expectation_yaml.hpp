#pragma once
// The scenario file's `expect` section -> Expectations, each parsed by its kind's row.

#include "sim/expect/kinds.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/yaml/yaml_reader.hpp"

namespace hyperdog::sim {

/// Reads `expect` from the top-level map into s.expectations when present, the kinds looked
/// up in `kinds`. Throws ScenarioError naming file, line and key.
void read_expectations(YamlMap& top, Scenario& s, ExpectationKinds kinds = expectation_kinds());

}  // namespace hyperdog::sim
