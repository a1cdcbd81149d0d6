// hyperdog_gen_params URDF OUT_HEADER: writes the controller's model-derived parameters as a
// C++ header, for builds that cannot read the model file at run time (firmware, tests).

#include <cstdio>
#include <fstream>

#include "sim/model/loaded_model.hpp"
#include "sim/model/model_error.hpp"
#include "sim/twin/controller_params.hpp"

int main(int argc, char** argv) {
  using namespace hyperdog::sim;
  if (argc != 3) {
    std::fprintf(stderr, "usage: hyperdog_gen_params URDF OUT_HEADER\n");
    return 2;
  }
  try {
    const LoadedModel file = load_model(argv[1]);
    if (!file.twin) {
      std::fprintf(stderr, "error: %s: no <twin> element: the controller's parameters come from it\n", argv[1]);
      return 2;
    }
    const std::string text = controller_params_header(controller_params_from(file.spec, *file.twin),
                                                      leg_masses_from(file.spec, *file.twin), argv[1]);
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
