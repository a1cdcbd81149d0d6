// Placeholder until the section is implemented.

#include "sim/scenario/terrain_yaml.hpp"

namespace hyperdog::sim {

void read_terrain(YamlMap& top, Scenario&) {
  if (top.has("terrain")) top.fail("terrain", "not implemented yet");
}

}  // namespace hyperdog::sim
