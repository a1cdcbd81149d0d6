// hyperdog bench's whole-pipeline figure: a scenario run as `hyperdog run` runs it (telemetry
// into a temporary folder, expectations, stance slip, protections, divergence checks, summary),
// against the bench's trot workload and the same scenario's bare steps. The three alternate
// repeat by repeat, so that each repeat's ratio is taken under one machine load.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/app/bench_pipeline.hpp"
#include "sim/app/build_info.hpp"
#include "sim/app/commands.hpp"
#include "sim/model/model_error.hpp"
#include "sim/run/runner.hpp"

namespace hyperdog::sim {
namespace {

using Clock = std::chrono::steady_clock;

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// A folder of its own under the system's temporary folder, removed with everything in it.
class TempFolder {
 public:
  TempFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "hyperdog-bench-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw RunError(pattern + ": cannot create a temporary folder");
    path_ = pattern;
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Steps per second of `steps` bare ScenarioSim steps after a 1 s untimed settle (as the bench's
// workloads are timed).
double bare_rate(const Scenario& s, const LoadedModel& model, int64_t steps) {
  ScenarioSim sim(s, model);
  for (int k = 0; k < 1000; ++k) sim.step();
  const Clock::time_point t0 = Clock::now();
  for (int64_t k = 0; k < steps; ++k) sim.step();
  return static_cast<double>(steps) / std::chrono::duration<double>(Clock::now() - t0).count();
}

// The scenario's every step, bare: what its physics and twin cost without the run around them.
double bare_scenario_rate(const Scenario& s, const LoadedModel& model) {
  ScenarioSim sim(s, model);
  const auto steps = static_cast<int64_t>(std::llround(s.duration_s / s.timestep_s));
  const Clock::time_point t0 = Clock::now();
  for (int64_t k = 0; k < steps; ++k) sim.step();
  return static_cast<double>(steps) / std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

PipelineFigures measure_pipeline(const BenchArgs& args, const LoadedModel& bench_model, const Scenario& trot) {
  ScenarioOverrides overrides;
  overrides.params_file = args.params_file;
  PawContact contact{};
  if (parse_paw_contact(args.contact_model, contact)) overrides.contact_model = contact;  // bench --contact-model
  PipelineFigures f;
  f.path = args.pipeline_scenario.empty() ? std::string(HYPERDOG_SCENARIO_DIR) + "/trot_forward.yaml"
                                          : args.pipeline_scenario;
  const Scenario s = load_scenario(f.path, overrides);
  const TempFolder out;
  // The options `hyperdog run SCENARIO --out DIR --quiet` gives run_scenario.
  RunOptions o;
  o.out_dir = out.path();
  o.provenance.git_commit = git_commit();
  o.provenance.git_tree = git_tree();
  const auto trot_steps = static_cast<int64_t>(std::llround(args.seconds / trot.timestep_s));

  f.scenario = s.name;
  f.steps = static_cast<int64_t>(std::llround(s.duration_s / s.timestep_s));
  const LoadedModel scenario_model = load_model(s.model_path);
  std::vector<double> trot_rate, bare, loop, whole, ratio;
  for (int r = 0; r < args.repeat; ++r) {
    trot_rate.push_back(bare_rate(trot, bench_model, trot_steps));
    bare.push_back(bare_scenario_rate(s, scenario_model));
    // The whole run: model loading, the world's construction, the loop, the summary.
    const Clock::time_point t0 = Clock::now();
    const LoadedModel run_model = load_model(s.model_path);
    const RunResult res = run_scenario(s, run_model, o);
    const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (res.status != RunStatus::kCompleted) throw RunError(f.path + ": " + res.stop_reason);
    loop.push_back(res.steps_per_s);
    whole.push_back(static_cast<double>(res.steps) / wall_s);
    ratio.push_back(res.steps_per_s / trot_rate.back());
    f.rows = res.telemetry_rows;
    f.expectations = res.expectations.size();
  }
  f.bench_trot = median_of(trot_rate);
  f.bare = median_of(bare);
  f.loop = median_of(loop);
  f.whole = median_of(whole);
  f.ratio = median_of(ratio);
  return f;
}

int bench_pipeline(const BenchArgs& args, const LoadedModel& bench_model, const Scenario& trot) {
  PipelineFigures f;
  try {
    f = measure_pipeline(args, bench_model, trot);
  } catch (const std::exception& e) {  // ModelError, ScenarioError, RunError
    std::fprintf(stderr, "error: --pipeline: %s\n", e.what());
    return kExitBadInput;
  }
  std::printf("  pipeline: %s (%s) as `hyperdog run`: %lld steps, %zu telemetry rows, %zu expectations\n",
              f.scenario.c_str(), f.path.c_str(), static_cast<long long>(f.steps), f.rows, f.expectations);
  std::printf("  %-42s %8.0f steps/s  %6.1f us/step\n", "  bench trot, alternating with the run", f.bench_trot,
              1e6 / f.bench_trot);
  std::printf("  %-42s %8.0f steps/s  %6.1f us/step\n", "  the scenario's steps alone", f.bare, 1e6 / f.bare);
  std::printf("  %-42s %8.0f steps/s  %6.1f us/step\n", "  the run's loop (as `hyperdog run` prints)", f.loop,
              1e6 / f.loop);
  std::printf("  %-42s %8.0f steps/s  %6.1f us/step\n", "  the whole run (load, build, loop, summary)", f.whole,
              1e6 / f.whole);
  std::printf("  %-42s %8.2f us/step (loop minus steps alone)\n", "  the run's own work", 1e6 / f.loop - 1e6 / f.bare);
  std::printf("  %-42s %8.2f (median of the repeats' ratios)\n", "  run loop / bench trot", f.ratio);
  return kExitOk;
}

}  // namespace hyperdog::sim
