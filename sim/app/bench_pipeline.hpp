#pragma once
// hyperdog bench's whole-pipeline figure (bench_pipeline.cpp): a scenario through the run loop
// as `hyperdog run` runs it, next to the bench's trot workload, alternating repeat by repeat.

#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/app/commands.hpp"
#include "sim/model/loaded_model.hpp"
#include "sim/scenario/scenario.hpp"

namespace hyperdog::sim {

/// Medians over the bench's repeats [steps/s], and what the run wrote.
struct PipelineFigures {
  std::string path;         // the scenario file
  std::string scenario;     // its name
  int64_t steps = 0;        // physics steps of one run
  size_t rows = 0;          // telemetry rows of one run
  size_t expectations = 0;  // the scenario's expectations
  double bench_trot = 0.0;  // the bench's trot workload (`trot`, args.seconds after a 1 s settle)
  double bare = 0.0;        // the scenario's steps alone (ScenarioSim::step, nothing around it)
  double loop = 0.0;        // run_scenario's loop, as `hyperdog run` prints its steps/s
  double whole = 0.0;       // steps over the whole run: model load, world, loop, summary
  double ratio = 0.0;       // median over the repeats of loop / bench_trot
};

/// Runs args.pipeline_scenario (the bundled trot_forward.yaml when empty; with args.params_file) into a temporary
/// folder args.repeat times, each after one timed stretch of `trot` on `bench_model` and one bare pass of the scenario.
/// Throws ModelError, ScenarioError, RunError (also for a run that does not complete).
PipelineFigures measure_pipeline(const BenchArgs& args, const LoadedModel& bench_model, const Scenario& trot);

/// measure_pipeline, printed as the bench's last lines; kExitBadInput with a message on stderr
/// if the scenario cannot be run.
int bench_pipeline(const BenchArgs& args, const LoadedModel& bench_model, const Scenario& trot);

}  // namespace hyperdog::sim
