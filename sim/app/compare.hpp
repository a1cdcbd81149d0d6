#pragma once
// `hyperdog compare BASELINE CANDIDATE`: two suite output folders, scenario by scenario and
// metric by metric (every expectation's value and the run metrics of summary.json and
// telemetry.csv), with bootstrap intervals of the mean difference paired by seed, a verdict
// against per-metric tolerances, and the outputs: a table, compare.json, report.html,
// summary.md. The same loading gives `hyperdog suite`'s single-suite report.html.

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/app/compare_stats.hpp"
#include "sim/app/run_trace.hpp"
#include "sim/app/suite_report.hpp"

namespace hyperdog::sim {

/// Bad compare input: a missing folder, no suite.json, a malformed tolerance file.
class CompareError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How one metric is judged: its direction, the target of a range, its tolerance.
struct MetricRule {
  Direction direction = Direction::kNone;
  double target = 0.0;  // kTarget: the value closest is best [the metric's unit]
  Tolerance tolerance;
};

/// Tolerances and directions: defaults per unit, overrides per metric key (every scenario)
/// and per scenario and metric key. A metric key is an expectation's name or a run metric's
/// name ("run.max_abs_roll_deg").
struct Tolerances {
  std::map<std::string, Tolerance> by_unit;
  struct Override {
    std::optional<double> abs, rel, target;
    std::optional<Direction> direction;
  };
  std::map<std::string, Override> by_metric;
  std::map<std::string, std::map<std::string, Override>> by_scenario;
  /// The rule of `key` in `scenario`, starting from the metric's own direction and target.
  MetricRule rule(const std::string& scenario, const std::string& key, const std::string& unit, Direction dir,
                  double target) const;
};

/// The documented defaults: per unit an absolute and a relative tolerance
/// (deg 0.5 / 5 %, m 0.005 / 5 %, m/s 0.01 / 5 %, s 0.05 / 5 %, A 0.1 / 5 %, W 0.5 / 5 %,
/// J 2 / 5 %, any other unit 0 / 5 %).
Tolerances default_tolerances();
/// The defaults with the YAML file's sections over them:
///   units:     {deg: {abs: 1.0, rel: 0.1}, ...}
///   metrics:   {max_tilt: {abs: 1.0, direction: lower}, run.energy_J: {rel: 0.1}, ...}
///   scenarios: {trot_forward: {distance: {target: 1.0, direction: target}}, ...}
/// Strict: unknown keys, wrong types, negative tolerances are CompareError "FILE:LINE: ...".
Tolerances read_tolerances(const std::string& path);

/// A metric's values over one suite's runs of a scenario.
struct MetricSeries {
  std::string key;     // expectation name, or "run.<name>"
  std::string metric;  // what it measures ("max tilt", "mean forward speed")
  std::string unit;
  std::string kind;  // the expectation's kind, or "run"
  Direction direction = Direction::kNone;
  double target = 0.0;
  MetricSamples samples;
};

/// One suite's runs of one scenario.
struct ScenarioRuns {
  std::string name;
  std::vector<SuiteRow> rows;                // seed order
  std::vector<MetricSeries> metrics;         // expectations in file order, then the run metrics
  std::optional<uint64_t> plot_seed;         // the run whose telemetry is plotted
  std::shared_ptr<RunTrace> trace;           // that run's telemetry (null: none readable)
  std::string trace_note;                    // why there is none
  double mean_stance_slip_m = std::nan("");  // over the runs with a summary (the slip plot's fallback)
  int passed() const;
};

/// A suite output folder read back.
struct LoadedSuite {
  std::string dir;
  SuiteReport report;
  std::vector<std::pair<std::string, std::string>> provenance;  // suite.json's provenance, flattened
  std::vector<ScenarioRuns> scenarios;                          // by name
  const ScenarioRuns* find(const std::string& name) const;
};

/// Reads DIR/suite.json and every run's summary.json and telemetry.csv. The telemetry of the
/// run with `plot_seed` (per scenario, when it has one) is kept for the plots; with none, each
/// scenario's first seed. Throws CompareError (no folder, no or a bad suite.json).
/// A suite's --out folder's suite.json, read strictly; CompareError naming the folder or file.
SuiteReport read_suite_dir(const std::string& dir);
/// `report` is read_suite_dir(dir)'s (read once by a caller that needs it first).
LoadedSuite load_suite(const std::string& dir, SuiteReport report,
                       const std::map<std::string, uint64_t>& plot_seed = {});
LoadedSuite load_suite(const std::string& dir, const std::map<std::string, uint64_t>& plot_seed = {});

/// One metric of one scenario, baseline against candidate.
struct MetricComparison {
  std::string key, metric, unit, kind;
  MetricRule rule;
  double tolerance = 0.0;  // rule.tolerance.of(baseline mean)
  DiffCi raw;              // of the values
  DiffCi bad;              // of the badness in the rule's direction (the verdict's)
  Verdict verdict = Verdict::kMissing;
};

/// A scenario's overall status, in the report's order.
enum class ScenarioStatus { kNewlyFailing, kWorse, kBetter, kChanged, kSame, kOnlyBaseline, kOnlyCandidate };
const char* to_string(ScenarioStatus s);  // "newly_failing", "worse", "better", "changed", "same", ...

struct ScenarioComparison {
  std::string name;
  ScenarioStatus status = ScenarioStatus::kSame;
  const ScenarioRuns* base = nullptr;        // null: only in the candidate
  const ScenarioRuns* cand = nullptr;        // null: only in the baseline
  std::vector<std::string> outcome_changes;  // "seed 3: pass -> fail", "pass rate 1.00 -> 0.67"
  std::vector<MetricComparison> metrics;
};

struct Comparison {
  const LoadedSuite* base = nullptr;
  const LoadedSuite* cand = nullptr;  // null: a single suite's report
  int resamples = 0;
  std::vector<ScenarioComparison> scenarios;  // newly failing, worse, better, changed, same, the rest
  int count(ScenarioStatus s) const;
  /// 1 if any scenario newly fails or is worse, else 0.
  int exit_code() const;
};

/// Compares the two suites (`cand` null: only the baseline's values, every metric "missing").
Comparison compare_suites(const LoadedSuite& base, const LoadedSuite* cand, const Tolerances& tol, int resamples);

/// The outputs.
void print_comparison(const Comparison& c, FILE* out);
std::string comparison_json(const Comparison& c, const std::string& report_counts_json);
std::string comparison_markdown(const Comparison& c);

}  // namespace hyperdog::sim
