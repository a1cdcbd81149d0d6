// The equivalence check of two suites' run metrics, and its tables.

#include "sim/app/equivalence.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "sim/app/commands.hpp"

namespace hyperdog::sim {
namespace {

bool completed(Outcome o) {
  return o == Outcome::kPass || o == Outcome::kFail;
}

// The seeds of a scenario's completed runs, ascending.
std::vector<uint64_t> completed_seeds(const ScenarioRuns& s) {
  std::vector<uint64_t> seeds;
  for (const SuiteRow& r : s.rows)
    if (completed(r.outcome)) seeds.push_back(r.seed.value_or(0));
  std::sort(seeds.begin(), seeds.end());
  return seeds;
}

const MetricSamples* samples_of(const ScenarioRuns& s, const std::string& key) {
  for (const MetricSeries& m : s.metrics)
    if (m.key == key) return &m.samples;
  return nullptr;
}

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

std::string seeds_text(const std::vector<uint64_t>& seeds) {
  if (seeds.empty()) return "none";
  bool consecutive = true;
  for (size_t i = 1; i < seeds.size(); ++i) consecutive = consecutive && seeds[i] == seeds[i - 1] + 1;
  if (consecutive && seeds.size() > 2) return std::to_string(seeds.front()) + ".." + std::to_string(seeds.back());
  std::string t;
  for (uint64_t s : seeds) {
    if (!t.empty()) t += ',';
    t += std::to_string(s);
  }
  return t;
}

EquivalenceRow judge(const EquivalenceBound& b, const ScenarioRuns& base, const ScenarioRuns& cand) {
  EquivalenceRow row;
  row.bound = b;
  const MetricSamples* sb = samples_of(base, b.key);
  const MetricSamples* sc = samples_of(cand, b.key);
  row.n_base = sb ? static_cast<int>(sb->values.size()) : 0;
  row.n_cand = sc ? static_cast<int>(sc->values.size()) : 0;
  if (row.n_base == 0 || row.n_cand == 0) {
    row.note = row.n_base == 0 && row.n_cand == 0 ? "no value in either suite"
               : row.n_base == 0                  ? "no value in the baseline"
                                                  : "no value in the candidate";
    return row;
  }
  if (row.n_base != row.n_cand)
    row.note = "measured by " + std::to_string(row.n_base) + " and " + std::to_string(row.n_cand) + " runs";
  row.base_mean = mean(sb->values);
  row.cand_mean = mean(sc->values);
  row.diff = row.cand_mean - row.base_mean;
  row.limit = b.tolerance.of(row.base_mean);
  row.absolute = b.tolerance.abs >= b.tolerance.rel * std::fabs(row.base_mean);
  row.passed = row.note.empty() && std::fabs(row.diff) <= row.limit;
  return row;
}

}  // namespace

std::vector<EquivalenceBound> physics_equivalence_bounds() {
  // Relative bounds where the quantity is clearly non-zero; the absolute floor is the relative
  // bound of a small magnitude (abs = rel * that magnitude), so the bound is continuous.
  return {
      {"run.mean_forward_speed_mps", "mean forward speed", "mm/s", 1000.0, {0.001, 0.05}},  // 1 mm/s below 20 mm/s
      {"run.mean_height_m", "mean base height", "mm", 1000.0, {0.001, 0.0}},
      {"run.rms_roll_deg", "RMS roll", "deg", 1.0, {0.01, 0.10}},                    // 0.01 deg below 0.1 deg
      {"run.rms_pitch_deg", "RMS pitch", "deg", 1.0, {0.01, 0.10}},                  // 0.01 deg below 0.1 deg
      {"run.mean_stance_slip_m", "mean stance slip", "mm", 1000.0, {0.0002, 0.20}},  // 0.2 mm below 1 mm
  };
}

bool ScenarioEquivalence::passed() const {
  return problem.empty() && std::all_of(rows.begin(), rows.end(), [](const EquivalenceRow& r) { return r.passed; });
}

bool EquivalenceReport::passed() const {
  return std::all_of(scenarios.begin(), scenarios.end(), [](const ScenarioEquivalence& s) { return s.passed(); });
}

int EquivalenceReport::failed_rows() const {
  int n = 0;
  for (const ScenarioEquivalence& s : scenarios) {
    if (!s.problem.empty()) ++n;
    for (const EquivalenceRow& r : s.rows) n += r.passed ? 0 : 1;
  }
  return n;
}

EquivalenceReport check_equivalence(const LoadedSuite& base, const LoadedSuite& cand,
                                    const std::vector<EquivalenceBound>& bounds) {
  EquivalenceReport rep;
  std::set<std::string> names;
  for (const ScenarioRuns& s : base.scenarios) names.insert(s.name);
  for (const ScenarioRuns& s : cand.scenarios) names.insert(s.name);
  for (const std::string& name : names) {
    ScenarioEquivalence e;
    e.name = name;
    const ScenarioRuns* b = base.find(name);
    const ScenarioRuns* c = cand.find(name);
    if (!b || !c) {
      e.problem = std::string("only in the ") + (b ? "baseline" : "candidate");
      rep.scenarios.push_back(std::move(e));
      continue;
    }
    e.seeds = completed_seeds(*b);
    const std::vector<uint64_t> cand_seeds = completed_seeds(*c);
    if (e.seeds.empty()) e.problem = "no completed run in the baseline";
    if (e.seeds != cand_seeds)
      e.problem = "the suites completed other runs: seeds " + seeds_text(e.seeds) + " in the baseline, " +
                  seeds_text(cand_seeds) + " in the candidate";
    for (const EquivalenceBound& bound : bounds) e.rows.push_back(judge(bound, *b, *c));
    rep.scenarios.push_back(std::move(e));
  }
  return rep;
}

void print_equivalence(const EquivalenceReport& r, FILE* out) {
  const int label_width = static_cast<int>(std::max<size_t>(12, std::max(r.base_label.size(), r.cand_label.size())));
  for (const ScenarioEquivalence& s : r.scenarios) {
    std::fprintf(out, "%s: %s", s.name.c_str(), s.passed() ? "PASS" : "FAIL");
    if (!s.seeds.empty())
      std::fprintf(out, " (%zu run%s each, seeds %s)", s.seeds.size(), s.seeds.size() == 1 ? "" : "s",
                   seeds_text(s.seeds).c_str());
    std::fprintf(out, "\n");
    if (!s.problem.empty()) std::fprintf(out, "  FAIL: %s\n", s.problem.c_str());
    if (s.rows.empty()) continue;
    std::fprintf(out, "  %-20s %-5s %*s %*s %10s %9s %-24s %s\n", "metric", "unit", label_width, r.base_label.c_str(),
                 label_width, r.cand_label.c_str(), "diff", "diff %", "bound", "verdict");
    for (const EquivalenceRow& row : s.rows) {
      const EquivalenceBound& b = row.bound;
      if (row.n_base == 0 || row.n_cand == 0) {
        std::fprintf(out, "  %-20s %-5s  FAIL: %s\n", b.label.c_str(), b.display_unit.c_str(), row.note.c_str());
        continue;
      }
      const double k = b.display_scale;
      char pct[32] = "-";
      if (row.base_mean != 0.0) std::snprintf(pct, sizeof pct, "%+.2f %%", 100.0 * row.diff / std::fabs(row.base_mean));
      char bound[64];
      if (row.absolute)
        std::snprintf(bound, sizeof bound, "+-%.4f (abs)", row.limit * k);
      else
        std::snprintf(bound, sizeof bound, "+-%.4f (%g %%)", row.limit * k, 100.0 * b.tolerance.rel);
      std::fprintf(out, "  %-20s %-5s %*.4f %*.4f %+10.4f %9s %-24s %s", b.label.c_str(), b.display_unit.c_str(),
                   label_width, row.base_mean * k, label_width, row.cand_mean * k, row.diff * k, pct, bound,
                   row.passed ? "PASS" : "FAIL");
      if (!row.note.empty()) std::fprintf(out, " (%s)", row.note.c_str());
      std::fprintf(out, "\n");
    }
  }
  const int failed = r.failed_rows();
  std::fprintf(out, "equivalence: %s, %zu scenario%s, %d failing row%s\n", r.passed() ? "PASS" : "FAIL",
               r.scenarios.size(), r.scenarios.size() == 1 ? "" : "s", failed, failed == 1 ? "" : "s");
}

int equivalence_command(const EquivalenceArgs& args) {
  try {
    EquivalenceReport r =
        check_equivalence(load_suite(args.baseline), load_suite(args.candidate), physics_equivalence_bounds());
    if (!args.labels.empty()) {
      const size_t comma = args.labels.find(',');
      if (comma == std::string::npos || comma == 0 || comma + 1 == args.labels.size() ||
          args.labels.find(',', comma + 1) != std::string::npos)
        throw CompareError("--labels '" + args.labels + "': must be two names, A,B");
      r.base_label = args.labels.substr(0, comma);
      r.cand_label = args.labels.substr(comma + 1);
    }
    print_equivalence(r, stdout);
    return r.passed() ? kExitOk : kExitFailed;
  } catch (const CompareError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace hyperdog::sim
