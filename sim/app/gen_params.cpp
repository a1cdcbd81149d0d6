// hyperdog_gen_params URDF OUT_HEADER: writes the controller's model-derived parameters as a
// C++ header, for builds that cannot read the model file at run time (firmware, tests).

#include <cstdio>
#include <fstream>

#include "sim/model/controller_params.hpp"
#include "sim/model/model_error.hpp"

int main(int argc, char** argv) {
  using namespace hyperdog::sim;
  if (argc != 3) {
    std::fprintf(stderr, "usage: hyperdog_gen_params URDF OUT_HEADER\n");
    return 2;
  }
  try {
    const ModelSpec model = load_urdf(argv[1]);
    const TwinSpec twin = parse_twin_spec_file(argv[1]);
    const std::string text = controller_params_header(controller_params_from(model, twin), leg_masses_from(model, twin), argv[1]);
    std::ofstream out(argv[2], std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) {
      std::fprintf(stderr, "error: %s: cannot write\n", argv[2]);
      return 2;
    }
  } catch (const ModelError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
