#pragma once
// `hyperdog equivalence BASELINE CANDIDATE`: are two suites' runs the same physics? Per
// scenario, each run metric's mean over the seeds of the candidate must lie within a bound of
// the baseline's mean: max(abs, rel * |baseline mean|). Made for two runs of the same
// scenarios and seeds with two physics settings (tools/physics-equivalence.sh: Bullet's
// contact rows against the compliant paw contact); sim/README.md, "Physics equivalence".

#include <cstdio>
#include <string>
#include <vector>

#include "sim/app/compare.hpp"

namespace hyperdog::sim {

/// One row of the check: a run metric (compare.hpp's `run.*` keys) and its bound. The rel
/// bound is a fraction of the baseline mean's magnitude; abs [the metric's unit] is the floor
/// where that mean is near zero (a stand's forward speed), so abs / rel is the magnitude below
/// which the bound is absolute.
struct EquivalenceBound {
  std::string key;           // "run.mean_forward_speed_mps"
  std::string label;         // "mean forward speed"
  std::string display_unit;  // the table's unit: "mm/s"
  double display_scale = 1;  // metric unit to display unit (1000: m to mm)
  Tolerance tolerance;       // max(abs, rel * |baseline mean|)
};

/// The physics bounds: forward speed 5 % (1 mm/s below 20 mm/s), mean base height 1 mm,
/// RMS roll and pitch 10 % (0.01 deg below 0.1 deg), mean stance slip 20 % (0.2 mm below 1 mm).
std::vector<EquivalenceBound> physics_equivalence_bounds();

/// One metric of one scenario, judged.
struct EquivalenceRow {
  EquivalenceBound bound;
  int n_base = 0, n_cand = 0;  // runs that measured it
  double base_mean = 0.0;      // [the metric's unit]
  double cand_mean = 0.0;
  double diff = 0.0;      // cand_mean - base_mean
  double limit = 0.0;     // bound.tolerance.of(base_mean)
  bool absolute = false;  // the abs floor, not the relative bound, gave the limit
  bool passed = false;
  std::string note;  // why it failed without a value ("no value in the candidate")
};

/// One scenario: its rows, or why it cannot be judged (only in one suite, other seeds).
struct ScenarioEquivalence {
  std::string name;
  std::vector<uint64_t> seeds;  // the completed runs' seeds (the baseline's)
  std::string problem;          // not empty: the scenario fails for this reason
  std::vector<EquivalenceRow> rows;
  bool passed() const;
};

struct EquivalenceReport {
  std::string base_label = "baseline", cand_label = "candidate";
  std::vector<ScenarioEquivalence> scenarios;  // by name, both suites' together
  bool passed() const;
  int failed_rows() const;  // rows that failed, and scenarios with a problem
};

/// Judges every scenario of either suite. A scenario fails when it is in one suite only, when
/// the two did not complete the same seeds (a mean over other runs is not the same mean), or
/// when a row fails; a row fails when its difference exceeds its limit or a side has no value.
EquivalenceReport check_equivalence(const LoadedSuite& base, const LoadedSuite& cand,
                                    const std::vector<EquivalenceBound>& bounds);

/// The tables, one per scenario, and a last line with the verdict.
void print_equivalence(const EquivalenceReport& r, FILE* out);

/// `hyperdog equivalence BASELINE CANDIDATE [--labels A,B]`: the tables of the physics
/// bounds on stdout; exit code 0 every row passed, 1 a row or a scenario failed, 2 bad input
/// (a missing folder, no or a bad suite.json, bad labels).
struct EquivalenceArgs {
  std::string baseline;   // a suite's --out folder
  std::string candidate;  // another, of the same scenarios and seeds
  std::string labels;     // "A,B": the two columns' names; empty: baseline, candidate
};
int equivalence_command(const EquivalenceArgs& args);

}  // namespace hyperdog::sim
