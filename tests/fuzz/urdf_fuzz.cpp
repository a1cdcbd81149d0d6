// libFuzzer target: the model file (URDF + <twin>) as `hyperdog model-info` and `run` read it.
// Any input either loads into a consistent model or is a ModelError naming the file; any other
// exception, a crash or a sanitizer report is a finding. Relative mesh paths resolve against
// models/, so the bundled meshes are found.

#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/model/loaded_model.hpp"
#include "sim/model/model_error.hpp"
#include "tests/fuzz/fuzz_input.hpp"

using namespace hyperdog::sim;
using hyperdog::fuzz::broken;

namespace {

const std::string kPath = HYPERDOG_ROOT "/models/fuzz.urdf";

// Links in depth-first order from the root, joints linking them both ways.
void check(const ModelSpec& m) {
  if (m.links.empty() || m.links[0].parent_joint != -1) broken("links[0] is not the root");
  const int links = static_cast<int>(m.links.size()), joints = static_cast<int>(m.joints.size());
  if (joints != links - 1) broken("a tree has one joint fewer than links");
  for (int j = 0; j < joints; ++j) {
    const JointSpec& js = m.joints[j];
    if (js.parent_link < 0 || js.parent_link >= links || js.child_link <= js.parent_link || js.child_link >= links)
      broken("joint links out of order");
    if (m.links[js.child_link].parent_joint != j) broken("child link does not name its parent joint");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const LoadedModel m = parse_model(xml, kPath);
    check(m.spec);
  } catch (const ModelError& e) {
    if (std::string(e.what()).rfind(kPath, 0) != 0) broken("a ModelError that does not start with the file");
  }
  return 0;
}
