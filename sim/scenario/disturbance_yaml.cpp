// Placeholder until the section is implemented.

#include "sim/scenario/disturbance_yaml.hpp"

namespace hyperdog::sim {

void read_disturbances(YamlMap& top, Scenario&) {
  if (top.has("disturbances")) top.fail("disturbances", "not implemented yet");
}

}  // namespace hyperdog::sim
