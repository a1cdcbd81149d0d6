#pragma once
// The hyperdog CLI's subcommands; each returns the process exit code.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/app/video.hpp"

namespace hyperdog::sim {

/// Exit codes shared by every subcommand.
constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;    // ran, an expectation failed
constexpr int kExitBadInput = 2;  // bad model, scenario, command line or output path
constexpr int kExitDiverged = 3;  // the simulation diverged (a non-finite or impossible state)
// A run or suite stopped by SIGINT, SIGTERM or SIGHUP exits with 128 + the signal.

int model_info_command(const std::string& urdf_path);

/// `hyperdog render-check`: a model's visuals against its collisions, rendered (render_check.hpp).
struct RenderCheckArgs {
  std::string urdf;
  double min_iou = 0.5;            // per link and view
  double min_shadow_iou = 0.5;     // the shadow
  bool raw_mesh_vertices = false;  // meshes without their scene graph (to see what the check catches)
  std::string out_dir;             // not empty: the views as PNG files
};
int render_check_command(const RenderCheckArgs& args);

struct RunArgs {
  std::string scenario;
  std::string out_dir;
  double telemetry_rate_Hz = 0.0;
  std::optional<uint64_t> seed;           // --seed: replaces the scenario's `seed`; none: the scenario's
  bool firmware = false;                  // firmware-in-the-loop
  bool quiet = false;                     // print nothing but errors
  bool progress = false;                  // progress lines on stderr even when it is not a terminal
  VideoArgs video;                        // --video / --frames and their render options
  std::string params_file;                // --params: controller parameters over the scenario's (empty: none)
  std::string mcap_path;                  // --mcap: the run as an MCAP file of ROS 2 messages (empty: none)
  std::string mcap_compression = "zstd";  // --mcap-compression: none or zstd
  std::string contact_model;              // --contact-model: solver or compliant over the scenario's (empty: none)
  bool draw_pwm_phase = false;            // --draw-pwm-phase: the PWM phase drawn from the seed (ScenarioOverrides)
};
int run_command(const RunArgs& args);

/// `hyperdog suite`: many scenarios, each `hyperdog run` in its own child process.
struct SuiteArgs {
  std::vector<std::string> inputs;  // scenario folders (their *.yaml, *.yml) and files
  std::string out_dir;              // OUT/<scenario>/ per run, OUT/suite.json
  std::string junit_path;           // empty: no JUnit file
  int jobs = 0;                     // runs at once; 0: the cores this process may use
  std::string shard = "1/1";        // K/N: the items i of the sorted selection with i % N == K - 1
  bool video = false;               // OUT/<scenario>/video.mp4 per run
  // --seeds N: every scenario runs with seeds seed_base .. seed_base + N - 1, each into
  // OUT/<scenario>/seed-<s>/; 0: once with its own seed, into OUT/<scenario>/.
  int seeds = 0;
  std::string seed_base = "1";   // --seed-base, as given (checked like a scenario's `seed`)
  render::RenderOptions render;  // passed to every run's video
  bool force = false;            // --force: write into an --out that holds another run's results
  bool firmware = false;         // --firmware: every run with the firmware in the loop (hold drives skipped)
  std::string params_file;       // --params: passed on to every run
  bool mcap = false;             // --mcap: OUT/<scenario>/run.mcap per run
  std::string mcap_compression = "zstd";
  std::string contact_model;    // --contact-model: passed on to every run (empty: each scenario's)
  bool draw_pwm_phase = false;  // --draw-pwm-phase: passed on to every run
};
int suite_command(const SuiteArgs& args);

/// `hyperdog merge`: the suite.json files of a sharded suite's shards into one report.
struct MergeArgs {
  std::vector<std::string> shard_dirs;  // each holds a suite.json (or is one)
  std::string junit_path;               // empty: no JUnit file
  std::string out_dir;                  // empty: no merged suite.json
};
int merge_command(const MergeArgs& args);

/// `hyperdog deploy-check`: the firmware images' hashes, the suite with the firmware in the
/// loop, and optionally a comparison with an earlier manifest's suite, in OUT/manifest.json.
struct DeployCheckArgs {
  std::vector<std::string> scenarios;        // folders and files; empty: the bundled scenarios/
  std::string params;                        // --params FILE for the suite; empty: none
  std::string firmware_dir;                  // the images' folder; empty: this build's firmware-arm/
  bool build = false;                        // build this build's images first (cmake --build)
  std::string baseline;                      // an earlier manifest.json to compare with; empty: none
  std::string out_dir = "out/deploy-check";  // OUT/manifest.json, OUT/suite/, OUT/compare/
  int jobs = 0;                              // the suite's --jobs; 0: its default
  bool force = false;                        // replace the results an earlier check left in OUT
};
/// Exit code: the suite's (0 every scenario passed in the loop, 1 one failed, 3 one diverged,
/// 128 + a signal), 1 if it passed but the comparison found a regression, 2 bad input.
int deploy_check_command(const DeployCheckArgs& args);

/// `hyperdog compare BASELINE CANDIDATE`: two suite output folders, scenario by scenario and
/// metric by metric (sim/app/compare.hpp); exit code 1 if a scenario newly fails or a metric
/// is worse beyond its tolerance, 2 on bad input.
struct CompareArgs {
  std::string baseline;    // a suite's --out folder
  std::string candidate;   // another
  std::string out_dir;     // empty: CANDIDATE/compare/
  std::string tolerances;  // a YAML file; empty: the defaults
  int bootstrap = 2000;    // resamples of the bootstrap
  bool quiet = false;      // no table
  bool video = false;      // OUT/<scenario>.mp4: the plotted runs' videos side by side
};
int compare_command(const CompareArgs& args);

struct BenchArgs {
  std::string model;
  double seconds = 5.0;  // simulated seconds timed per repeat
  int repeat = 5;        // repeats; the median is reported
  // --soak: one scenario through the run loop, this process's memory sampled as it goes.
  std::string soak_scenario;          // empty: the step benchmarks
  std::string soak_out = "out/soak";  // the run's summary.json and telemetry.csv
  double soak_sample_s = 60.0;        // simulated seconds between memory samples
  double max_rss_growth_KiB = 64.0;   // bound on the growth after the first sample interval
  std::string params_file;            // --params: controller parameters of the controller workloads and the soak
  bool vs_mujoco = false;             // --vs-mujoco: the side-by-side benchmark against MuJoCo instead
  std::string pipeline_scenario;      // --pipeline: the run-loop figure's scenario (empty: the bundled trot_forward)
  std::string contact_model;          // --contact-model: the workloads' paw contact (empty: the world's default)
  // --memory: peak RSS of `hyperdog run` (headless, --video) and of `hyperdog suite --jobs 2`.
  bool memory = false;
  std::string memory_scenario;  // the run's scenario; empty: the bundled trot_forward.yaml
  std::string memory_suite;     // the suite's folder; empty: the bundled scenarios/
};
/// `hyperdog bench`: the step benchmarks, or with `soak_scenario` the soak (bench_soak_command).
int bench_command(const BenchArgs& args);
/// `hyperdog bench --soak SCENARIO`: runs the scenario as `hyperdog run` does and prints VmRSS
/// and VmHWM every `soak_sample_s` of simulated time; exit code 1 if either grew by more than
/// `max_rss_growth_KiB` after the first interval (or an expectation failed), 3 if it diverged.
int bench_soak_command(const BenchArgs& args);
/// `hyperdog bench --vs-mujoco`: runs hyperdog_bench_vs_mujoco from this binary's folder with
/// --model, --seconds, --repeat and --params (it replaces this process); exit code 2 when it
/// is missing or the options conflict.
int bench_vs_mujoco_command(const BenchArgs& args);
/// `hyperdog bench --memory`: this binary's `run` (headless and with --video) and `suite --jobs 2`
/// in child processes, their peak resident memory and mapped shared objects (bench_memory.cpp).
/// Exit code 2 if a command could not run (bad input, a crash), else 0.
int bench_memory_command(const BenchArgs& args);

/// `hyperdog params`: the controller's parameter set of a model as a parameter file
/// (--dump), or a parameter file checked (--check); `params_file` over the model's (--params).
struct ParamsArgs {
  std::string model;
  bool dump = false;
  std::string check_file;   // --check FILE: validate only
  std::string params_file;  // --params FILE: dump the set with these values
};
int params_command(const ParamsArgs& args);

}  // namespace hyperdog::sim
