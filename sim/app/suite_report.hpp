#pragma once
// The result of a scenario suite (one shard, or shards merged): one row per scenario, the
// summary table, suite.json (written by `hyperdog suite`, read by `hyperdog merge`) and JUnit.

#include <cstdint>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/app/sweep_stats.hpp"

namespace hyperdog::sim {

/// A suite.json that is missing, malformed or inconsistent; a bad suite command line.
class SuiteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A scenario's result: its expectations passed or failed; it could not run or crashed
/// (error); its simulation diverged (exit code 3); it was stopped by a signal (interrupted);
/// the suite was stopped before it started (not run); the suite's drive cannot run it (skipped:
/// `suite --firmware` and a servo-hold or PD-hold scenario).
enum class Outcome { kPass, kFail, kError, kDiverged, kInterrupted, kNotRun, kSkipped };
const char* to_string(Outcome o);  // "pass", "fail", "error", "diverged", "interrupted", "not_run", "skipped"
const char* label(Outcome o);  // the table's: "PASS", "FAIL", "ERROR", "DIVERGED", "INTERRUPTED", "NOT RUN", "SKIPPED"

struct FailedExpectation {
  std::string name;    // the expectation's name
  std::string reason;  // its one-line reason from summary.json
};

/// One expectation's measured value in a completed run (summary.json's `value`).
struct MetricValue {
  std::string name;    // the expectation's name
  std::string metric;  // what it measures
  std::string unit;
  double value = 0.0;   // NaN: the run measured none
  bool passed = false;  // the expectation's verdict
};

/// Where a suite's results come from: the build that ran them, and the drive it was asked for.
/// What differs per run (seed, model file hash, drive) is in each row.
struct SuiteProvenance {
  std::string git_commit = "unknown";  // the build's `git rev-parse HEAD`
  std::string git_tree = "unknown";    // "clean", "dirty", "unknown"
  bool firmware = false;               // `suite --firmware`: every run with the firmware in the loop
  std::string firmware_sha256;         // with firmware: the firmware build's source hash; else empty
};

/// One run of the suite: a scenario, or with --seeds a (scenario, seed) pair.
struct SuiteRow {
  int64_t index = 0;                 // position in the whole sorted selection (all shards); with --seeds N the
                                     // scenario's position times N plus the seed's
  std::string name;                  // the scenario's name: its output folder and testcase name
  std::string file;                  // the scenario file, as given
  std::optional<uint64_t> seed;      // the run's seed; none: not known (a file that does not parse)
  std::vector<MetricValue> metrics;  // kPass, kFail: every expectation's value, file order
  Outcome outcome = Outcome::kError;
  int exit_code = -1;                       // of `hyperdog run`; -1: not run, or killed by a signal
  int signal = 0;                           // the signal that killed the run (a crash), 0: none
  double sim_time_s = 0.0;                  // simulated time (0 without a summary)
  double wall_time_s = 0.0;                 // the run's process, start to exit
  std::vector<FailedExpectation> failures;  // kFail: every failed expectation, file order
  std::string error;     // kError, kDiverged, kInterrupted, kNotRun: one line (bad scenario, crash, run error,
                         // "run diverged at t = ...", "run interrupted at t = ...")
  std::string log_tail;  // kError, kDiverged: the last lines of run.log (empty if not run)
  // From the run's summary.json (empty, 0 without one):
  std::string model;             // the model file the run used
  std::string model_sha256;      // its SHA-256
  std::string drive;             // "controller", "firmware", "servo hold", "PD hold" (skipped: the scenario's)
  int64_t events = 0;            // protection events the run recorded
  std::string first_event;       // the first one's message, e.g. "firmware latched ... at t = 1.230 s"
  std::string params_sha256;     // the controller parameter set's SHA-256 (empty: a hold drive)
  std::string params_overrides;  // its values unlike the model's, as compact JSON ({"key": value, ...})
};

/// A suite run or a merge of shards. Rows are sorted by index.
struct SuiteReport {
  int shard_index = 1;                // K of --shard K/N (a merge: 1)
  int shard_count = 1;                // N (a merge: 1)
  int64_t selection_size = 0;         // scenarios in the whole selection, every shard
  int jobs = 1;                       // runs at once (a merge: the largest of the shards')
  double wall_time_s = 0.0;           // first start to last exit (a merge: the shards' sum)
  int shards_merged = 0;              // 0: a suite run; else the number of shard files merged
  double longest_shard_wall_s = 0.0;  // a merge: the slowest shard's wall time
  int seeds = 0;                      // --seeds N: each scenario N times; 0: once, with its own seed
  uint64_t seed_base = 1;             // --seed-base: the sweep's seeds are seed_base .. seed_base + seeds - 1
  SuiteProvenance provenance;
  std::vector<SuiteRow> rows;
};

/// One expectation's values over a scenario's completed runs.
struct MetricAggregate {
  std::string name;    // the expectation's name
  std::string metric;  // what it measures
  std::string unit;
  SampleStats stats;  // over the completed runs that measured a value
};

/// A scenario's runs in a seed sweep. The metric statistics count only the completed runs
/// (pass or fail); error, diverged, interrupted and not-run ones are counted here and left out.
struct ScenarioAggregate {
  std::string name;
  int runs = 0;  // rows of this scenario
  int passed = 0;
  int failed = 0;
  int errors = 0;
  int diverged = 0;
  int interrupted = 0;
  int not_run = 0;
  int skipped = 0;
  double pass_rate = 0.0;                // passed / runs
  std::vector<MetricAggregate> metrics;  // by (name, metric), in the order of their first appearance
};

/// The rows grouped by scenario name, in the order of their first row.
std::vector<ScenarioAggregate> aggregate_scenarios(const SuiteReport& r);

/// A row's name in the table, the progress lines and JUnit: the scenario's name, and in a
/// seed sweep its seed, e.g. "trot_forward[seed=3]".
std::string run_name(const SuiteReport& r, const SuiteRow& row);

struct SuiteTotals {
  int passed = 0;
  int failed = 0;
  int errors = 0;
  int diverged = 0;
  int interrupted = 0;
  int not_run = 0;
  int skipped = 0;
  double sim_time_s = 0.0;  // sum over the rows
};
SuiteTotals totals(const SuiteReport& r);

/// 2 if any row is an error, interrupted or not run, else 3 if any diverged, else 1 if any
/// failed, else 0.
int exit_code_of(const SuiteReport& r);

/// The first failed expectation's reason (kFail), the error or why it stopped (the others), or "";
/// a run that did not pass and recorded a protection event names the first one before it.
std::string first_reason(const SuiteRow& row);

/// The table (scenario, result, sim time, wall time, x real time, reason) and the
/// aggregate line: counts, total simulated and wall time, sum of sim time / suite wall time.
/// A seed sweep adds a table per scenario: runs, passed, pass rate, and each expectation's
/// n, mean, standard deviation and 95 % confidence interval.
void print_table(const SuiteReport& r, FILE* out);

/// Writes suite.json (throws SuiteError if the file cannot be written).
void write_suite_json(const SuiteReport& r, const std::string& path);
/// Reads a suite.json written by write_suite_json (or an older format: hyperdog-suite-2, no
/// provenance, no events, no per-metric verdicts (taken from the failures); hyperdog-suite-1,
/// also no seeds, no metrics); throws SuiteError naming the file. The per-scenario
/// aggregates are not read: aggregate_scenarios computes them from the rows.
SuiteReport read_suite_json(const std::string& path);

}  // namespace hyperdog::sim
