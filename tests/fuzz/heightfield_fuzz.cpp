// libFuzzer target: a heightfield file (HYPERDOG_HEIGHTFIELD_EXT: ".png" or ".csv") as a
// scenario's terrain piece reads it. Any file is a height grid or a ScenarioError naming it;
// any other exception, a crash or a sanitizer report is a finding.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/scenario/scenario.hpp"
#include "sim/yaml/scenario_error.hpp"
#include "tests/fuzz/fuzz_input.hpp"

using namespace hyperdog::sim;
using hyperdog::fuzz::broken;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string file = hyperdog::fuzz::input_file(data, size, HYPERDOG_HEIGHTFIELD_EXT);
  const bool image = std::string(HYPERDOG_HEIGHTFIELD_EXT) == ".png";
  const std::string yaml = "model: " HYPERDOG_ROOT
                           "/models/hyperdog.urdf\nduration_s: 1\nterrain:\n  pieces:\n"
                           "    - heightfield: {file: " +
                           file + ", cell_m: 0.05" + (image ? ", height_m: 0.2" : "") + "}\n";
  try {
    const Scenario s = parse_scenario(yaml, HYPERDOG_ROOT "/scenarios/fuzz.yaml");
    if (s.terrain.grids.size() != 1) broken("one heightfield piece, not one grid");
    const auto& g = s.terrain.grids[0];
    if (g.rows < 2 || g.cols < 2 || g.heights_m.size() != static_cast<size_t>(g.rows) * g.cols)
      broken("a height grid whose size does not match its heights");
    for (double h : g.heights_m)
      if (!std::isfinite(h) || (image && (h < 0.0 || h > 0.2))) broken("a height out of the file's range");
  } catch (const ScenarioError& e) {
    if (std::string(e.what()).find(file) == std::string::npos) broken("a ScenarioError that does not name the file");
  }
  return 0;
}
