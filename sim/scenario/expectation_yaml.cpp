// Placeholder until the section is implemented.

#include "sim/scenario/expectation_yaml.hpp"

namespace hyperdog::sim {

void read_expectations(YamlMap& top, Scenario&) {
  if (top.has("expect")) top.fail("expect", "not implemented yet");
}

}  // namespace hyperdog::sim
