// hyperdog_gen_params URDF OUT_HEADER [--params FILE]: writes the controller's parameters
// (model-derived, and a parameter file's values over them) as a C++ header with the set's
// SHA-256, for builds that cannot read the model file at run time (firmware, tests).

#include <cstdio>
#include <cstring>
#include <fstream>

#include "sim/model/loaded_model.hpp"
#include "sim/model/model_error.hpp"
#include "sim/scenario/params_yaml.hpp"
#include "sim/twin/controller_params.hpp"

int main(int argc, char** argv) {
  using namespace hyperdog::sim;
  const bool with_params = argc == 5 && std::strcmp(argv[3], "--params") == 0;
  if (argc != 3 && !with_params) {
    std::fprintf(stderr, "usage: hyperdog_gen_params URDF OUT_HEADER [--params FILE]\n");
    return 2;
  }
  try {
    const LoadedModel file = load_model(argv[1]);
    if (!file.twin) {
      std::fprintf(stderr, "error: %s: no <twin> element: the controller's parameters come from it\n", argv[1]);
      return 2;
    }
    ParamsHeaderInput in;
    in.model = controller_params_from(file.spec, *file.twin);
    in.params = in.model;
    in.model_source = argv[1];
    if (with_params) {
      in.params_source = argv[4];
      apply_params(load_params_file(argv[4]), in.params, argv[4]);
    }
    in.sha256 = params_sha256(in.params);
    const std::string text = controller_params_header(in, leg_masses_from(file.spec, *file.twin));
    std::ofstream out(argv[2], std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) {
      std::fprintf(stderr, "error: %s: cannot write\n", argv[2]);
      return 2;
    }
  } catch (const ModelError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
