#pragma once
// The step benchmarks' workloads, one definition for `hyperdog bench` (bench.cpp) and the
// side-by-side benchmark against MuJoCo (hyperdog_bench_vs_mujoco, bench_vs_mujoco.cpp).

#include <functional>
#include <string>
#include <vector>

#include "sim/model/loaded_model.hpp"
#include "sim/scenario/params_yaml.hpp"
#include "sim/scenario/scenario.hpp"

namespace hyperdog::sim {

/// Physics steps each run takes untimed before it is timed (1 s: the robot settles, the
/// controller's gamepad script has started the gait).
inline constexpr int kBenchSettleSteps = 1000;

/// One workload: a scenario, and for the open-loop ones how the hold's targets move.
struct BenchWorkload {
  std::string name;   // as printed, e.g. "twin: stand (servo models hold)"
  std::string key;    // short, one word: stand, step_in_place, trot (twin), pd_stand, pd_step_in_place
  bool twin = false;  // runs the full twin (servo models, paws, battery, sensors; the controller for trot)
  Scenario scenario;
  /// Moves the hold's joint-space targets (per ModelSpec joint) for simulated time t before a
  /// step; empty for a fixed hold or the controller.
  std::function<void(double t_s, std::vector<double>& target)> targets;
};

/// The workloads of `hyperdog bench` for this model: the PD-hold physics ones, and with a
/// <twin> element the twin's (stand, step in place, trot with the controller); every
/// scenario's controller parameters are `params`.
std::vector<BenchWorkload> bench_workloads(const LoadedModel& file, const std::string& model_path,
                                           const ParamSettings& params);

/// The median of the values (the upper middle one of an even count).
double bench_median(std::vector<double> values);

}  // namespace hyperdog::sim
