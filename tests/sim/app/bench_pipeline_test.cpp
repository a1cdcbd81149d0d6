// hyperdog bench's whole-pipeline figure: a short scenario through the run loop, its figures
// and what the bench prints.

#include "sim/app/bench_pipeline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/model/loaded_model.hpp"
#include "tests/common/run_command.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

// The bench's trot workload, shortened: Start, Back (walk), right stick forward.
Scenario trot(const std::string& model_path) {
  Scenario s;
  s.path = "(test)";
  s.model_path = model_path;
  s.duration_s = 100.0;
  s.drive = Drive::kController;
  using K = GamepadEvent::Kind;
  s.gamepad.events = {{0.1, K::kTap, 7, 0, 0, 0}, {0.5, K::kTap, 6, 0, 0, 0}, {0.6, K::kSet, 4, 0.4, 0, 0}};
  return s;
}

// trot_forward, shortened to 2 s, with three expectations; written once into the test's folder.
std::string pipeline_scenario() {
  const fs::path dir = fs::temp_directory_path() / "hyperdog_bench_pipeline_test";
  fs::create_directories(dir);
  const fs::path file = dir / "trot_2s.yaml";
  std::ofstream(file) << "name: trot_2s\nmodel: " << HYPERDOG_MODEL
                      << "\nseed: 1\nduration_s: 2.0\ninitial: {drop_m: 0.002}\n"
                         "gamepad:\n  rate_Hz: 20\n  events:\n    - {t: 0.2, tap: start}\n    - {t: 0.5, tap: y}\n"
                         "    - {t: 0.8, tap: back}\n    - {t: 1.0, axis: right_y, ramp_to: 0.4, over: 0.5}\n"
                         "telemetry: {rate_Hz: 100}\n"
                         "expect:\n  - no_fall: {}\n  - max_tilt: {max_deg: 20}\n  - max_stance_slip: {max_m: 0.5}\n";
  return file.string();
}

TEST(BenchPipeline, RunsTheScenarioAsARunAndLeavesNoFolder) {
  BenchArgs args;
  args.seconds = 0.2;
  args.repeat = 3;
  args.pipeline_scenario = pipeline_scenario();
  const LoadedModel model = load_model(HYPERDOG_MODEL);
  // The run's temporary folder goes under TMPDIR: one of the test's own, empty at the end.
  const fs::path tmp = fs::temp_directory_path() / "hyperdog_bench_pipeline_test" / "tmp";
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  const char* old_tmpdir = std::getenv("TMPDIR");
  const std::string saved = old_tmpdir ? old_tmpdir : "";
  setenv("TMPDIR", tmp.c_str(), 1);
  const PipelineFigures f = measure_pipeline(args, model, trot(HYPERDOG_MODEL));
  if (old_tmpdir)
    setenv("TMPDIR", saved.c_str(), 1);
  else
    unsetenv("TMPDIR");
  EXPECT_EQ(f.scenario, "trot_2s");
  EXPECT_EQ(f.steps, 2000);
  EXPECT_EQ(f.rows, 201u);  // 100 Hz over 2 s and the initial row: the run wrote its telemetry
  EXPECT_EQ(f.expectations, 3u);
  // Rates, not bounds on them (no test asserts on wall-clock time): positive and finite; the whole
  // run does the loop's work and more, so its rate is the lower.
  for (double rate : {f.bench_trot, f.bare, f.loop, f.whole, f.ratio}) {
    EXPECT_GT(rate, 0.0);
    EXPECT_TRUE(std::isfinite(rate));
  }
  EXPECT_LT(f.whole, f.loop);
  EXPECT_TRUE(fs::is_empty(tmp)) << fs::directory_iterator(tmp)->path();
}

TEST(BenchPipeline, AScenarioThatCannotRunIsAnError) {
  BenchArgs args;
  args.seconds = 0.1;
  args.repeat = 1;
  args.pipeline_scenario = "/nonexistent/scenario.yaml";
  const LoadedModel model = load_model(HYPERDOG_MODEL);
  EXPECT_THROW(measure_pipeline(args, model, trot(HYPERDOG_MODEL)), ScenarioError);
  EXPECT_EQ(bench_pipeline(args, model, trot(HYPERDOG_MODEL)), kExitBadInput);
}

// The bench's last lines: the pipeline against the trot, and their ratio.
TEST(BenchPipeline, TheBenchPrintsTheFigureAndTheRatio) {
  const test::CommandResult r = test::run_command(std::string(HYPERDOG_BIN) +
                                                  " bench --seconds 0.05 --repeat 1 --pipeline " + pipeline_scenario());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* line : {"pipeline: trot_2s (", "as `hyperdog run`: 2000 steps, 201 telemetry rows, 3 expectations",
                           "bench trot, alternating with the run", "the scenario's steps alone",
                           "the run's loop (as `hyperdog run` prints)", "the run's own work", "run loop / bench trot"})
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
  const test::CommandResult bad = test::run_command(std::string(HYPERDOG_BIN) + " bench --pipeline /nonexistent.yaml");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("/nonexistent.yaml"), std::string::npos) << bad.output;
}

// --contact-model: every step workload on the chosen paw contact, each robot still standing.
TEST(BenchPipeline, TheContactModelOptionReachesEveryWorkload) {
  for (const char* model : {"solver", "compliant"}) {
    const test::CommandResult r =
        test::run_command(std::string(HYPERDOG_BIN) + " bench --seconds 0.05 --repeat 1 --contact-model " + model +
                          " --pipeline " + pipeline_scenario());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find(std::string("paw contact: ") + model), std::string::npos) << r.output;
    int standing = 0;
    for (size_t at = r.output.find("base z 0.2"); at != std::string::npos; at = r.output.find("base z 0.2", at + 1))
      ++standing;
    EXPECT_EQ(standing, 5) << "every workload's robot up, at 0.2x m\n" << r.output;
  }
  const test::CommandResult bad = test::run_command(std::string(HYPERDOG_BIN) + " bench --contact-model rows");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--contact-model"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace hyperdog::sim
