// Suite rows: the table, suite.json out and back in.

#include "sim/app/suite_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <type_traits>

#include "sim/run/json_format.hpp"
#include "sim/run/output_file.hpp"

namespace hyperdog::sim {
namespace {

// The format written; the ones before provenance (no provenance, events or per-metric
// verdicts) and before seed sweeps (no seeds, no metrics) are still read.
constexpr char kFormat[] = "hyperdog-suite-3";
constexpr char kFormatWithoutProvenance[] = "hyperdog-suite-2";
constexpr char kFormatWithoutSeeds[] = "hyperdog-suite-1";
constexpr size_t kMaxReasonChars = 120;  // the table's reason column

// One line, at most n characters.
std::string one_line(std::string s, size_t n) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  if (s.size() > n) s = s.substr(0, n - 3) + "...";
  return s;
}

// Strict field access on a parsed suite.json: a missing key or a wrong type names the file.
class Fields {
 public:
  Fields(const nlohmann::json& node, const std::string& path, std::string where)
      : node_(node), path_(path), where_(std::move(where)) {
    if (!node_.is_object()) fail("", "must be an object");
  }
  const nlohmann::json& get(const char* key) const {
    const auto it = node_.find(key);
    if (it == node_.end() || it->is_null()) fail(key, "missing");
    return *it;
  }
  // A key that must be present and may be null: null gives nullptr.
  const nlohmann::json* nullable(const char* key) const {
    const auto it = node_.find(key);
    if (it == node_.end()) fail(key, "missing");
    return it->is_null() ? nullptr : &*it;
  }
  std::string string(const char* key) const {
    const nlohmann::json& n = get(key);
    if (!n.is_string()) fail(key, "must be a string");
    return n.get<std::string>();
  }
  /// An integer field must hold an integer that fits T; a floating-point one any number.
  template <class T>
  T number(const char* key) const {
    const nlohmann::json& n = get(key);
    if constexpr (std::is_integral_v<T>) {
      using L = std::numeric_limits<T>;
      if (n.is_number_unsigned() && n.get<uint64_t>() <= static_cast<uint64_t>(L::max()))
        return static_cast<T>(n.get<uint64_t>());
      if (n.is_number_integer() && !n.is_number_unsigned() && n.get<int64_t>() >= L::min() &&
          n.get<int64_t>() <= L::max())
        return static_cast<T>(n.get<int64_t>());
      fail(key, "must be an integer");
    } else {
      if (n.is_number()) return n.get<T>();
      fail(key, "must be a number");
    }
  }
  /// A non-negative integer of at most 64 bits (a seed).
  uint64_t unsigned64(const char* key) const {
    const nlohmann::json& n = get(key);
    if (!n.is_number_unsigned()) fail(key, "must be a non-negative integer");
    return n.get<uint64_t>();
  }
  /// A number, or null for none (NaN).
  double number_or_null(const char* key) const {
    const auto it = node_.find(key);
    if (it == node_.end()) fail(key, "missing");
    if (it->is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!it->is_number()) fail(key, "must be a number or null");
    return it->get<double>();
  }
  bool has(const char* key) const { return node_.find(key) != node_.end(); }
  /// The value at `key`, null if it is absent.
  const nlohmann::json& get_or_null(const char* key) const {
    static const nlohmann::json kNull;
    const auto it = node_.find(key);
    return it == node_.end() ? kNull : *it;
  }
  const nlohmann::json& array(const char* key) const {
    const nlohmann::json& n = get(key);
    if (!n.is_array()) fail(key, "must be an array");
    return n;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    const std::string field = where_ + (key.empty() || where_.empty() ? "" : ".") + key;
    throw SuiteError(path_ + ": " + (field.empty() ? "" : field + ": ") + what +
                     " (not a suite.json written by `hyperdog suite`?)");
  }

 private:
  const nlohmann::json& node_;
  const std::string& path_;
  std::string where_;
};

Outcome outcome_of(const Fields& f, const char* key) {
  const std::string s = f.string(key);
  for (Outcome o : {Outcome::kPass, Outcome::kFail, Outcome::kError, Outcome::kDiverged, Outcome::kInterrupted,
                    Outcome::kNotRun, Outcome::kSkipped})
    if (s == to_string(o)) return o;
  f.fail(key, "must be pass, fail, error, diverged, interrupted, not_run or skipped, not '" + s + "'");
}

}  // namespace

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::kPass:
      return "pass";
    case Outcome::kFail:
      return "fail";
    case Outcome::kError:
      return "error";
    case Outcome::kDiverged:
      return "diverged";
    case Outcome::kInterrupted:
      return "interrupted";
    case Outcome::kNotRun:
      return "not_run";
    case Outcome::kSkipped:
      return "skipped";
  }
  return "error";
}

const char* label(Outcome o) {
  switch (o) {
    case Outcome::kPass:
      return "PASS";
    case Outcome::kFail:
      return "FAIL";
    case Outcome::kError:
      return "ERROR";
    case Outcome::kDiverged:
      return "DIVERGED";
    case Outcome::kInterrupted:
      return "INTERRUPTED";
    case Outcome::kNotRun:
      return "NOT RUN";
    case Outcome::kSkipped:
      return "SKIPPED";
  }
  return "ERROR";
}

SuiteTotals totals(const SuiteReport& r) {
  SuiteTotals t;
  for (const SuiteRow& row : r.rows) {
    t.passed += row.outcome == Outcome::kPass;
    t.failed += row.outcome == Outcome::kFail;
    t.errors += row.outcome == Outcome::kError;
    t.diverged += row.outcome == Outcome::kDiverged;
    t.interrupted += row.outcome == Outcome::kInterrupted;
    t.not_run += row.outcome == Outcome::kNotRun;
    t.skipped += row.outcome == Outcome::kSkipped;
    t.sim_time_s += row.sim_time_s;
  }
  return t;
}

int exit_code_of(const SuiteReport& r) {
  const SuiteTotals t = totals(r);
  if (t.errors > 0 || t.interrupted > 0 || t.not_run > 0) return 2;
  return t.diverged > 0 ? 3 : (t.failed > 0 ? 1 : 0);
}

std::string first_reason(const SuiteRow& row) {
  if (row.outcome == Outcome::kPass) return "";
  std::string why = row.error;
  if (row.outcome == Outcome::kFail)
    why = row.failures.empty() ? "" : row.failures.front().name + ": " + row.failures.front().reason;
  // The first protection that acted comes first: it is often why the expectation failed.
  if (!row.first_event.empty()) why = row.first_event + (why.empty() ? "" : "; " + why);
  return why;
}

std::vector<ScenarioAggregate> aggregate_scenarios(const SuiteReport& r) {
  std::vector<ScenarioAggregate> out;
  std::map<std::string, size_t> scenario_of;  // name -> its position in out
  // Each scenario's metric values, by (expectation, metric), in the order they first appear.
  std::vector<std::vector<std::vector<double>>> values;
  for (const SuiteRow& row : r.rows) {
    const auto [it, fresh] = scenario_of.emplace(row.name, out.size());
    if (fresh) {
      out.push_back({});
      out.back().name = row.name;
      values.emplace_back();
    }
    ScenarioAggregate& a = out[it->second];
    ++a.runs;
    a.passed += row.outcome == Outcome::kPass;
    a.failed += row.outcome == Outcome::kFail;
    a.errors += row.outcome == Outcome::kError;
    a.diverged += row.outcome == Outcome::kDiverged;
    a.interrupted += row.outcome == Outcome::kInterrupted;
    a.not_run += row.outcome == Outcome::kNotRun;
    a.skipped += row.outcome == Outcome::kSkipped;
    if (row.outcome != Outcome::kPass && row.outcome != Outcome::kFail) continue;  // not completed
    for (const MetricValue& m : row.metrics) {
      size_t k = 0;
      while (k < a.metrics.size() && (a.metrics[k].name != m.name || a.metrics[k].metric != m.metric)) ++k;
      if (k == a.metrics.size()) {
        a.metrics.push_back({m.name, m.metric, m.unit, {}});
        values[it->second].emplace_back();
      }
      if (std::isfinite(m.value)) values[it->second][k].push_back(m.value);
    }
  }
  for (size_t i = 0; i < out.size(); ++i) {
    out[i].pass_rate = out[i].runs > 0 ? static_cast<double>(out[i].passed) / out[i].runs : 0.0;
    for (size_t k = 0; k < out[i].metrics.size(); ++k) out[i].metrics[k].stats = sample_stats(values[i][k]);
  }
  return out;
}

std::string run_name(const SuiteReport& r, const SuiteRow& row) {
  if (r.seeds == 0 || !row.seed) return row.name;
  return row.name + "[seed=" + std::to_string(*row.seed) + "]";
}

namespace {

// A statistic for the table: "-" for none.
std::string stat_text(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// The seed sweep's table: per scenario its runs, and each expectation's statistics.
void print_sweep_table(const SuiteReport& r, FILE* out) {
  const std::vector<ScenarioAggregate> aggregates = aggregate_scenarios(r);
  std::fprintf(out, "\nper scenario, seeds %llu..%llu (statistics over the completed runs):\n",
               static_cast<unsigned long long>(r.seed_base),
               static_cast<unsigned long long>(r.seed_base + static_cast<uint64_t>(r.seeds) - 1));
  size_t w = std::string("scenario").size();
  for (const ScenarioAggregate& a : aggregates) w = std::max(w, a.name.size());
  const int wi = static_cast<int>(w);
  std::fprintf(out, "%-*s  %5s %6s %9s  %s\n", wi, "scenario", "runs", "passed", "pass rate", "not completed");
  for (const ScenarioAggregate& a : aggregates) {
    std::string other;
    for (auto [count, what] : {std::pair{a.errors, "error"},
                               {a.diverged, "diverged"},
                               {a.interrupted, "interrupted"},
                               {a.not_run, "not run"},
                               {a.skipped, "skipped"}})
      if (count > 0) other += (other.empty() ? "" : ", ") + std::to_string(count) + " " + what;
    std::fprintf(out, "%-*s  %5d %6d %9.2f  %s\n", wi, a.name.c_str(), a.runs, a.passed, a.pass_rate,
                 other.empty() ? "-" : other.c_str());
    for (const MetricAggregate& m : a.metrics) {
      const SampleStats& st = m.stats;
      std::fprintf(out, "  %s (%s [%s]): n %lld, mean %s, sd %s, 95 %% CI ", m.name.c_str(), m.metric.c_str(),
                   m.unit.c_str(), static_cast<long long>(st.n), stat_text(st.mean).c_str(), stat_text(st.sd).c_str());
      if (std::isfinite(st.ci95_low))
        std::fprintf(out, "[%s, %s]\n", stat_text(st.ci95_low).c_str(), stat_text(st.ci95_high).c_str());
      else
        std::fprintf(out, "-\n");
    }
  }
}

}  // namespace

void print_table(const SuiteReport& r, FILE* out) {
  // Rows: the name column as wide as the longest name.
  size_t w = std::string("scenario").size();
  for (const SuiteRow& row : r.rows) w = std::max(w, run_name(r, row).size());
  const int wi = static_cast<int>(w);
  size_t rw = std::string("result").size();  // the result column as wide as its longest label
  for (const SuiteRow& row : r.rows) rw = std::max(rw, std::string(label(row.outcome)).size());
  const int wr = static_cast<int>(rw);
  std::fprintf(out, "%-*s  %-*s %9s %9s %12s  %s\n", wi, "scenario", wr, "result", "sim [s]", "wall [s]", "x real time",
               "reason");
  for (const SuiteRow& row : r.rows) {
    char rtf[32] = "-";
    if (row.sim_time_s > 0.0 && row.wall_time_s > 0.0)
      std::snprintf(rtf, sizeof rtf, "%.1f", row.sim_time_s / row.wall_time_s);
    std::fprintf(out, "%-*s  %-*s %9.2f %9.2f %12s  %s\n", wi, run_name(r, row).c_str(), wr, label(row.outcome),
                 row.sim_time_s, row.wall_time_s, rtf, one_line(first_reason(row), kMaxReasonChars).c_str());
  }
  // The aggregate: simulated seconds per second of the suite's wall time.
  const SuiteTotals t = totals(r);
  const double rtf = r.wall_time_s > 0.0 ? t.sim_time_s / r.wall_time_s : 0.0;
  std::fprintf(out, "%d passed, %d failed, %d error%s", t.passed, t.failed, t.errors, t.errors == 1 ? "" : "s");
  // The other outcomes only when there are some: a suite that ran to the end prints the same line.
  if (t.diverged > 0) std::fprintf(out, ", %d diverged", t.diverged);
  if (t.interrupted > 0) std::fprintf(out, ", %d interrupted", t.interrupted);
  if (t.not_run > 0) std::fprintf(out, ", %d not run", t.not_run);
  if (t.skipped > 0) std::fprintf(out, ", %d skipped", t.skipped);
  std::fprintf(out, " of %zu; %.2f s simulated in %.2f s wall", r.rows.size(), t.sim_time_s, r.wall_time_s);
  if (r.shards_merged > 0)
    std::fprintf(out, " summed over %d shards (longest %.2f s)", r.shards_merged, r.longest_shard_wall_s);
  std::fprintf(out, ": %.1fx real time", rtf);
  if (r.shards_merged == 0) {
    std::fprintf(out, " (%d job%s", r.jobs, r.jobs == 1 ? "" : "s");
    if (r.shard_count > 1)
      std::fprintf(out, ", shard %d/%d of %lld", r.shard_index, r.shard_count,
                   static_cast<long long>(r.selection_size));
    std::fprintf(out, ")");
  }
  std::fprintf(out, "\n");
  // Where the results come from.
  std::fprintf(out, "drive: %s; build: commit %s (tree %s)",
               r.provenance.firmware ? "firmware in the loop" : "in-process controller",
               r.provenance.git_commit.c_str(), r.provenance.git_tree.c_str());
  if (r.provenance.firmware) std::fprintf(out, ", firmware sources sha256 %s", r.provenance.firmware_sha256.c_str());
  std::fprintf(out, "\n");
  if (r.seeds > 0) print_sweep_table(r, out);
}

void write_suite_json(const SuiteReport& r, const std::string& path) {
  const SuiteTotals t = totals(r);
  OrderedJson j = OrderedJson::object();
  j["format"] = kFormat;
  j["shard"] = {{"index", r.shard_index}, {"count", r.shard_count}};
  j["selection_size"] = r.selection_size;
  j["jobs"] = r.jobs;
  j["shards_merged"] = r.shards_merged;
  j["longest_shard_wall_s"] = json_number(r.longest_shard_wall_s);
  if (r.seeds > 0)
    j["seeds"] = {{"count", r.seeds}, {"base", r.seed_base}};
  else
    j["seeds"] = nullptr;
  const SuiteProvenance& pv = r.provenance;
  j["provenance"] = {{"git_commit", pv.git_commit},
                     {"git_tree", pv.git_tree},
                     {"drive", pv.firmware ? "firmware" : "controller"},
                     {"firmware_sha256", pv.firmware ? OrderedJson(pv.firmware_sha256) : OrderedJson(nullptr)}};
  OrderedJson results = OrderedJson::array();
  for (const SuiteRow& row : r.rows) {
    OrderedJson failures = OrderedJson::array();
    for (const FailedExpectation& f : row.failures) failures.push_back({{"name", f.name}, {"reason", f.reason}});
    OrderedJson x = OrderedJson::object();
    x["index"] = row.index;
    x["name"] = row.name;
    x["file"] = row.file;
    x["seed"] = row.seed ? OrderedJson(*row.seed) : OrderedJson(nullptr);
    x["result"] = to_string(row.outcome);
    x["exit_code"] = row.exit_code;
    x["signal"] = row.signal;
    x["sim_time_s"] = json_number(row.sim_time_s);
    x["wall_time_s"] = json_number(row.wall_time_s);
    x["failures"] = std::move(failures);
    x["error"] = row.error;
    x["log_tail"] = row.log_tail;
    x["model"] = row.model;
    x["model_sha256"] = row.model_sha256;
    x["drive"] = row.drive;
    x["events"] = row.events;
    x["first_event"] = row.first_event;
    x["params_sha256"] = row.params_sha256.empty() ? OrderedJson(nullptr) : OrderedJson(row.params_sha256);
    x["params_overrides"] =
        row.params_overrides.empty() ? OrderedJson(nullptr) : OrderedJson::parse(row.params_overrides);
    OrderedJson metrics = OrderedJson::array();
    for (const MetricValue& m : row.metrics)
      metrics.push_back({{"name", m.name},
                         {"metric", m.metric},
                         {"unit", m.unit},
                         {"value", json_number(m.value)},
                         {"passed", m.passed}});
    x["metrics"] = std::move(metrics);
    results.push_back(std::move(x));
  }
  j["results"] = std::move(results);
  // A sweep's statistics per scenario (read back from the rows, not from here).
  OrderedJson scenarios = OrderedJson::array();
  if (r.seeds > 0)
    for (const ScenarioAggregate& a : aggregate_scenarios(r)) {
      OrderedJson metrics = OrderedJson::array();
      for (const MetricAggregate& m : a.metrics)
        metrics.push_back({{"name", m.name},
                           {"metric", m.metric},
                           {"unit", m.unit},
                           {"n", m.stats.n},
                           {"mean", json_number(m.stats.mean)},
                           {"sd", json_number(m.stats.sd)},
                           {"ci95", {json_number(m.stats.ci95_low), json_number(m.stats.ci95_high)}}});
      OrderedJson x = OrderedJson::object();
      x["name"] = a.name;
      x["runs"] = a.runs;
      x["passed"] = a.passed;
      x["failed"] = a.failed;
      x["errors"] = a.errors;
      x["diverged"] = a.diverged;
      x["interrupted"] = a.interrupted;
      x["not_run"] = a.not_run;
      x["skipped"] = a.skipped;
      x["pass_rate"] = json_number(a.pass_rate);
      x["metrics"] = std::move(metrics);
      scenarios.push_back(std::move(x));
    }
  j["scenarios"] = std::move(scenarios);
  j["aggregate"] = {{"passed", t.passed},
                    {"failed", t.failed},
                    {"errors", t.errors},
                    {"diverged", t.diverged},
                    {"interrupted", t.interrupted},
                    {"not_run", t.not_run},
                    {"skipped", t.skipped},
                    {"sim_time_s", json_number(t.sim_time_s)},
                    {"wall_time_s", json_number(r.wall_time_s)},
                    {"realtime_factor", json_number(r.wall_time_s > 0.0 ? t.sim_time_s / r.wall_time_s : 0.0)}};
  // Written whole to suite.json.partial, then renamed: a suite.json is always complete.
  try {
    write_file_atomically(path, json_text(j));
  } catch (const OutputError& e) {
    throw SuiteError(e.what());
  }
}

SuiteReport read_suite_json(const std::string& path) {
  nlohmann::json root;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SuiteError(path + ": not found (no suite.json: did that shard run?)");
    try {
      root = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {  // a syntax error, or a number out of range
      throw SuiteError(path + ": malformed JSON: " + e.what());
    }
  }
  const Fields top(root, path, "");
  const std::string format = top.string("format");
  if (format != kFormat && format != kFormatWithoutProvenance && format != kFormatWithoutSeeds)
    top.fail("format",
             std::string("must be ") + kFormat + " (or " + kFormatWithoutProvenance + ", " + kFormatWithoutSeeds + ")");
  const bool with_seeds = format != kFormatWithoutSeeds;
  const bool with_provenance = format == kFormat;
  SuiteReport r;
  const Fields shard(top.get("shard"), path, "shard");
  r.shard_index = shard.number<int>("index");
  r.shard_count = shard.number<int>("count");
  if (r.shard_count < 1 || r.shard_index < 1 || r.shard_index > r.shard_count)
    shard.fail("", "must be 1 <= index <= count");
  r.selection_size = top.number<int64_t>("selection_size");
  r.jobs = top.number<int>("jobs");
  r.shards_merged = top.number<int>("shards_merged");
  r.longest_shard_wall_s = top.number<double>("longest_shard_wall_s");
  r.wall_time_s = Fields(top.get("aggregate"), path, "aggregate").number<double>("wall_time_s");
  if (with_seeds) {
    if (!top.has("seeds")) top.fail("seeds", "missing");
    if (!top.get_or_null("seeds").is_null()) {
      const Fields seeds(top.get("seeds"), path, "seeds");
      r.seeds = seeds.number<int>("count");
      r.seed_base = seeds.unsigned64("base");
      if (r.seeds < 1) seeds.fail("count", "must be at least 1");
      if (r.seed_base > std::numeric_limits<uint64_t>::max() - static_cast<uint64_t>(r.seeds - 1))
        seeds.fail("base", "base + count - 1 must fit 64 bits");
    }
    top.array("scenarios");
  }
  if (with_provenance) {
    const Fields pv(top.get("provenance"), path, "provenance");
    r.provenance.git_commit = pv.string("git_commit");
    r.provenance.git_tree = pv.string("git_tree");
    const std::string drive = pv.string("drive");
    if (drive != "firmware" && drive != "controller")
      pv.fail("drive", "must be firmware or controller, not '" + drive + "'");
    r.provenance.firmware = drive == "firmware";
    if (r.provenance.firmware) r.provenance.firmware_sha256 = pv.string("firmware_sha256");
  }
  const nlohmann::json& results = top.array("results");
  for (size_t i = 0; i < results.size(); ++i) {
    const Fields f(results[i], path, "results[" + std::to_string(i) + "]");
    SuiteRow row;
    row.index = f.number<int64_t>("index");
    if (row.index < 0 || row.index >= r.selection_size) f.fail("index", "out of the selection's range");
    row.name = f.string("name");
    row.file = f.string("file");
    row.outcome = outcome_of(f, "result");
    row.exit_code = f.number<int>("exit_code");
    row.signal = f.number<int>("signal");
    row.sim_time_s = f.number<double>("sim_time_s");
    row.wall_time_s = f.number<double>("wall_time_s");
    const nlohmann::json& failures = f.array("failures");
    for (size_t k = 0; k < failures.size(); ++k) {
      const Fields e(failures[k], path, "results[" + std::to_string(i) + "].failures[" + std::to_string(k) + "]");
      row.failures.push_back({e.string("name"), e.string("reason")});
    }
    row.error = f.string("error");
    row.log_tail = f.string("log_tail");
    if (with_seeds) {
      if (!f.has("seed")) f.fail("seed", "missing");
      if (!f.get_or_null("seed").is_null()) row.seed = f.unsigned64("seed");
      if (r.seeds > 0 &&
          (!row.seed || *row.seed < r.seed_base || *row.seed - r.seed_base >= static_cast<uint64_t>(r.seeds)))
        f.fail("seed", "must be one of the sweep's seeds");
      const nlohmann::json& metrics = f.array("metrics");
      for (size_t k = 0; k < metrics.size(); ++k) {
        const Fields m(metrics[k], path, "results[" + std::to_string(i) + "].metrics[" + std::to_string(k) + "]");
        MetricValue v{m.string("name"), m.string("metric"), m.string("unit"), m.number_or_null("value"), false};
        if (with_provenance) {
          if (!m.get("passed").is_boolean()) m.fail("passed", "must be true or false");
          v.passed = m.get("passed").get<bool>();
        } else {  // older files: an expectation passed unless it is among the failures
          v.passed = row.outcome == Outcome::kPass || std::none_of(row.failures.begin(), row.failures.end(),
                                                                   [&](const auto& x) { return x.name == v.name; });
        }
        row.metrics.push_back(std::move(v));
      }
    }
    if (with_provenance) {
      row.model = f.string("model");
      row.model_sha256 = f.string("model_sha256");
      row.drive = f.string("drive");
      row.events = f.number<int64_t>("events");
      row.first_event = f.string("first_event");
      if (const nlohmann::json* h = f.nullable("params_sha256")) {
        if (!h->is_string()) f.fail("params_sha256", "must be a string or null");
        row.params_sha256 = h->get<std::string>();
        const nlohmann::json* o = f.nullable("params_overrides");
        if (!o || !o->is_object()) f.fail("params_overrides", "must be an object when params_sha256 is given");
        row.params_overrides = o->dump();
      }
    }
    r.rows.push_back(std::move(row));
  }
  return r;
}

}  // namespace hyperdog::sim
