// libFuzzer target: a scenario file, every section, as `hyperdog run` and `suite` read it. Any
// input is a scenario or a ScenarioError naming the file; any other exception, a crash or a
// sanitizer report is a finding. The input sits in scenarios/, so `model: ../models/...`
// and heightfield files relative to it resolve as for the bundled scenarios.

#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/scenario/scenario.hpp"
#include "sim/yaml/scenario_error.hpp"
#include "tests/fuzz/fuzz_input.hpp"

using namespace hyperdog::sim;
using hyperdog::fuzz::broken;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string kPath = HYPERDOG_ROOT "/scenarios/fuzz.yaml";
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  try {
    const Scenario s = parse_scenario(yaml, kPath);
    if (!(s.duration_s > 0.0) || !(s.timestep_s > 0.0)) broken("a scenario without a positive duration and step");
    for (const auto& g : s.terrain.grids)
      if (g.rows < 2 || g.cols < 2 || g.heights_m.size() != static_cast<size_t>(g.rows) * g.cols)
        broken("a height grid whose size does not match its heights");
  } catch (const ScenarioError& e) {
    if (std::string(e.what()).find("fuzz.yaml") == std::string::npos)
      broken("a ScenarioError that does not name the file");
  }
  return 0;
}
