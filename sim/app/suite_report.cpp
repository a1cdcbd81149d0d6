// Suite rows: the table, suite.json out and back in.

#include "sim/app/suite_report.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>

#include "sim/run/json.hpp"

namespace hyperdog::sim {
namespace {

constexpr char kFormat[] = "hyperdog-suite-1";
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
  Fields(const YAML::Node& node, const std::string& path, std::string where)
      : node_(node), path_(path), where_(std::move(where)) {
    if (!node_.IsMap()) fail("", "must be an object");
  }
  YAML::Node get(const char* key) const {
    const YAML::Node n = node_[key];
    if (!n.IsDefined() || n.IsNull()) fail(key, "missing");
    return n;
  }
  std::string string(const char* key) const {
    const YAML::Node n = get(key);
    if (!n.IsScalar()) fail(key, "must be a string");
    return n.Scalar();
  }
  template <class T>
  T number(const char* key) const {
    const YAML::Node n = get(key);
    try {
      if (n.IsScalar()) return n.as<T>();
    } catch (const YAML::Exception&) {
    }
    fail(key, "must be a number");
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw SuiteError(path_ + ": " + where_ + (key.empty() ? "" : (where_.empty() ? "" : ".") + key) + ": " + what +
                     " (not a suite.json written by `hyperdog suite`?)");
  }

 private:
  YAML::Node node_;
  const std::string& path_;
  std::string where_;
};

Outcome outcome_of(const Fields& f, const char* key) {
  const std::string s = f.string(key);
  if (s == "pass") return Outcome::kPass;
  if (s == "fail") return Outcome::kFail;
  if (s == "error") return Outcome::kError;
  f.fail(key, "must be pass, fail or error, not '" + s + "'");
}

}  // namespace

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::kPass: return "pass";
    case Outcome::kFail: return "fail";
    case Outcome::kError: return "error";
  }
  return "error";
}

SuiteTotals totals(const SuiteReport& r) {
  SuiteTotals t;
  for (const SuiteRow& row : r.rows) {
    t.passed += row.outcome == Outcome::kPass;
    t.failed += row.outcome == Outcome::kFail;
    t.errors += row.outcome == Outcome::kError;
    t.sim_time_s += row.sim_time_s;
  }
  return t;
}

int exit_code_of(const SuiteReport& r) {
  const SuiteTotals t = totals(r);
  return t.errors > 0 ? 2 : (t.failed > 0 ? 1 : 0);
}

std::string first_reason(const SuiteRow& row) {
  if (row.outcome == Outcome::kError) return row.error;
  if (row.outcome == Outcome::kFail && !row.failures.empty()) {
    const FailedExpectation& f = row.failures.front();
    return f.name + ": " + f.reason;
  }
  return "";
}

void print_table(const SuiteReport& r, FILE* out) {
  // Rows: the name column as wide as the longest name.
  size_t w = std::string("scenario").size();
  for (const SuiteRow& row : r.rows) w = std::max(w, row.name.size());
  const int wi = static_cast<int>(w);
  std::fprintf(out, "%-*s  %-6s %9s %9s %12s  %s\n", wi, "scenario", "result", "sim [s]", "wall [s]", "x real time",
               "reason");
  for (const SuiteRow& row : r.rows) {
    const char* result = row.outcome == Outcome::kPass ? "PASS" : (row.outcome == Outcome::kFail ? "FAIL" : "ERROR");
    char rtf[32] = "-";
    if (row.sim_time_s > 0.0 && row.wall_time_s > 0.0) std::snprintf(rtf, sizeof rtf, "%.1f", row.sim_time_s / row.wall_time_s);
    std::fprintf(out, "%-*s  %-6s %9.2f %9.2f %12s  %s\n", wi, row.name.c_str(), result, row.sim_time_s,
                 row.wall_time_s, rtf, one_line(first_reason(row), kMaxReasonChars).c_str());
  }
  // The aggregate: simulated seconds per second of the suite's wall time.
  const SuiteTotals t = totals(r);
  const double rtf = r.wall_time_s > 0.0 ? t.sim_time_s / r.wall_time_s : 0.0;
  std::fprintf(out, "%d passed, %d failed, %d error%s of %zu; %.2f s simulated in %.2f s wall", t.passed, t.failed,
               t.errors, t.errors == 1 ? "" : "s", r.rows.size(), t.sim_time_s, r.wall_time_s);
  if (r.shards_merged > 0)
    std::fprintf(out, " summed over %d shards (longest %.2f s)", r.shards_merged, r.longest_shard_wall_s);
  std::fprintf(out, ": %.1fx real time", rtf);
  if (r.shards_merged == 0) {
    std::fprintf(out, " (%d job%s", r.jobs, r.jobs == 1 ? "" : "s");
    if (r.shard_count > 1) std::fprintf(out, ", shard %d/%d of %lld", r.shard_index, r.shard_count,
                                        static_cast<long long>(r.selection_size));
    std::fprintf(out, ")");
  }
  std::fprintf(out, "\n");
}

void write_suite_json(const SuiteReport& r, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw SuiteError(path + ": cannot write");
  const SuiteTotals t = totals(r);
  JsonWriter j(out);
  j.begin_object();
  j.key("format").value(kFormat);
  j.key("shard").begin_object().key("index").value(r.shard_index).key("count").value(r.shard_count).end_object();
  j.key("selection_size").value(r.selection_size).key("jobs").value(r.jobs);
  j.key("shards_merged").value(r.shards_merged).key("longest_shard_wall_s").value(r.longest_shard_wall_s);
  j.key("results").begin_array();
  for (const SuiteRow& row : r.rows) {
    j.begin_object();
    j.key("index").value(row.index).key("name").value(row.name).key("file").value(row.file);
    j.key("result").value(to_string(row.outcome)).key("exit_code").value(row.exit_code).key("signal").value(row.signal);
    j.key("sim_time_s").value(row.sim_time_s).key("wall_time_s").value(row.wall_time_s);
    j.key("failures").begin_array();
    for (const FailedExpectation& f : row.failures)
      j.begin_object().key("name").value(f.name).key("reason").value(f.reason).end_object();
    j.end_array();
    j.key("error").value(row.error).key("log_tail").value(row.log_tail);
    j.end_object();
  }
  j.end_array();
  j.key("aggregate").begin_object();
  j.key("passed").value(t.passed).key("failed").value(t.failed).key("errors").value(t.errors);
  j.key("sim_time_s").value(t.sim_time_s).key("wall_time_s").value(r.wall_time_s);
  j.key("realtime_factor").value(r.wall_time_s > 0.0 ? t.sim_time_s / r.wall_time_s : 0.0);
  j.end_object();
  j.end_object();
  if (!out.flush()) throw SuiteError(path + ": write failed");
}

SuiteReport read_suite_json(const std::string& path) {
  YAML::Node root;
  try {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SuiteError(path + ": not found (no suite.json: did that shard run?)");
    root = YAML::Load(in);  // JSON is YAML
  } catch (const YAML::Exception& e) {
    throw SuiteError(path + ": malformed JSON: " + e.what());
  }
  const Fields top(root, path, "");
  if (top.string("format") != kFormat) top.fail("format", std::string("must be ") + kFormat);
  SuiteReport r;
  const Fields shard(top.get("shard"), path, "shard");
  r.shard_index = shard.number<int>("index");
  r.shard_count = shard.number<int>("count");
  if (r.shard_count < 1 || r.shard_index < 1 || r.shard_index > r.shard_count) shard.fail("", "must be 1 <= index <= count");
  r.selection_size = top.number<int64_t>("selection_size");
  r.jobs = top.number<int>("jobs");
  r.shards_merged = top.number<int>("shards_merged");
  r.longest_shard_wall_s = top.number<double>("longest_shard_wall_s");
  r.wall_time_s = Fields(top.get("aggregate"), path, "aggregate").number<double>("wall_time_s");
  const YAML::Node results = top.get("results");
  if (!results.IsSequence()) top.fail("results", "must be an array");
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
    const YAML::Node failures = f.get("failures");
    if (!failures.IsSequence()) f.fail("failures", "must be an array");
    for (size_t k = 0; k < failures.size(); ++k) {
      const Fields e(failures[k], path, "results[" + std::to_string(i) + "].failures[" + std::to_string(k) + "]");
      row.failures.push_back({e.string("name"), e.string("reason")});
    }
    row.error = f.string("error");
    row.log_tail = f.string("log_tail");
    r.rows.push_back(std::move(row));
  }
  return r;
}

}  // namespace hyperdog::sim
