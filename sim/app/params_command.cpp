// hyperdog params: the controller's parameter set as a parameter file (--dump), or a
// parameter file checked against the table and the model's values (--check).

#include <cstdio>

#include "sim/app/commands.hpp"
#include "sim/model/loaded_model.hpp"
#include "sim/model/model_error.hpp"
#include "sim/scenario/params_yaml.hpp"
#include "sim/twin/controller_params.hpp"

namespace hyperdog::sim {

int params_command(const ParamsArgs& args) {
  if (args.dump == !args.check_file.empty()) {
    std::fprintf(stderr, "error: hyperdog params: give --dump or --check FILE (one of them)\n");
    return kExitBadInput;
  }
  try {
    const LoadedModel file = load_model(args.model);
    if (!file.twin) throw ModelError(args.model + ": no <twin> element: the controller's parameters come from it");
    const controller::ControllerParams model = controller_params_from(file.spec, *file.twin);
    controller::ControllerParams p = model;
    const std::string path = args.dump ? args.params_file : args.check_file;
    ParamSettings settings;
    if (!path.empty()) {
      settings = load_params_file(path);
      apply_params(settings, p, path);
    }
    const std::string sha = params_sha256(p);
    if (args.check_file.empty()) {
      std::vector<std::string> heading = {
          "HyperDog controller parameters (hyperdog params --dump): every tunable, with its value.",
          "Model: " + args.model + (path.empty() ? "" : "; values from " + path),
          "Each comment: what the key does; its range and unit. A file may give any subset of the",
          "keys (the rest keep the model's values): hyperdog run SCENARIO --params FILE.",
          "sha256 of this set: " + sha};
      std::fputs(params_yaml(p, heading).c_str(), stdout);
    } else {
      const auto diff = param_differences(model, p);
      std::printf("%s: ok, %zu of %d parameters differ from the model's; sha256 %s\n", path.c_str(), diff.size(),
                  controller::kNumParams, sha.c_str());
      for (const auto& [name, value] : diff) std::printf("  %s: %s\n", name.c_str(), value.c_str());
    }
    return kExitOk;
  } catch (const ModelError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  }
  return kExitBadInput;
}

}  // namespace hyperdog::sim
