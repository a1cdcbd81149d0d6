#pragma once
// The scenario file's `terrain` section -> TerrainSpec (scenarios/README.md, "terrain").

#include "sim/scenario/scenario.hpp"
#include "sim/yaml/yaml_reader.hpp"

namespace hyperdog::sim {

/// Reads `terrain` from the top-level map into s.terrain when present (the ground's default
/// friction is s.ground_friction). Files (heightfield images, CSV) resolve against the
/// scenario's folder. Throws ScenarioError naming file, line and key.
void read_terrain(YamlMap& top, Scenario& s);

}  // namespace hyperdog::sim
