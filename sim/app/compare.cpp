// `hyperdog compare`: two suites read back, metric by metric, and the table, JSON and
// Markdown outputs.

#include "sim/app/compare.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "sim/run/json_format.hpp"
#include "sim/yaml/yaml_reader.hpp"

namespace hyperdog::sim {
namespace fs = std::filesystem;

namespace {

const double kNaN = std::nan("");
constexpr unsigned kMaxReadThreads = 8;  // threads reading the runs' files

// The run metrics taken from summary.json and telemetry.csv: key, what, unit, direction.
struct RunMetricDef {
  const char* key;
  const char* metric;
  const char* unit;
  Direction direction;
};
constexpr RunMetricDef kRunMetrics[] = {
    {"run.mean_forward_speed_mps", "mean forward speed", "m/s", Direction::kNone},
    {"run.final_x_m", "final base x", "m", Direction::kNone},
    {"run.final_y_m", "final base y", "m", Direction::kNone},
    {"run.final_height_m", "final base height", "m", Direction::kNone},
    {"run.final_yaw_deg", "final yaw", "deg", Direction::kNone},
    {"run.max_abs_roll_deg", "max |roll|", "deg", Direction::kLower},
    {"run.max_abs_pitch_deg", "max |pitch|", "deg", Direction::kLower},
    {"run.mean_height_m", "mean base height", "m", Direction::kNone},
    {"run.rms_roll_deg", "RMS roll", "deg", Direction::kLower},
    {"run.rms_pitch_deg", "RMS pitch", "deg", Direction::kLower},
    {"run.mean_stance_slip_m", "mean stance slip", "m", Direction::kLower},
    {"run.max_stance_slip_m", "max stance slip", "m", Direction::kLower},
    {"run.energy_J", "battery energy", "J", Direction::kLower},
    {"run.mean_power_W", "mean battery power", "W", Direction::kLower},
    {"run.min_swing_clearance_m", "min swing clearance", "m", Direction::kNone},
};
constexpr size_t kRunMetricCount = sizeof kRunMetrics / sizeof kRunMetrics[0];

// A JSON number at a path of keys/indices, NaN if absent or not a number.
double number_at(const nlohmann::json& j, std::initializer_list<const char*> keys, int index = -1) {
  const nlohmann::json* n = &j;
  for (const char* k : keys) {
    if (!n->is_object()) return kNaN;
    const auto it = n->find(k);
    if (it == n->end()) return kNaN;
    n = &*it;
  }
  if (index >= 0) {
    if (!n->is_array() || static_cast<size_t>(index) >= n->size()) return kNaN;
    n = &(*n)[static_cast<size_t>(index)];
  }
  return n->is_number() ? n->get<double>() : kNaN;
}

// An expectation's direction from its kind and, for the kinds with a min/max pair, the bounds
// its scenario file gives (the item at `line` of the file's `expect` list).
struct BoundsInfo {
  bool has_min = false, has_max = false;
  double min = 0.0, max = 0.0;
};
// Scenario files parsed so far, by path.
using ParsedFiles = std::map<std::string, YAML::Node>;

std::optional<BoundsInfo> bounds_in_file(ParsedFiles& parsed, const std::string& file, int line) {
  try {
    auto it = parsed.find(file);
    if (it == parsed.end()) it = parsed.emplace(file, YAML::LoadFile(file)).first;
    const YAML::Node& root = it->second;
    const YAML::Node expect = root["expect"];
    if (!expect || !expect.IsSequence()) return std::nullopt;
    for (const YAML::Node& item : expect) {
      if (item.Mark().line + 1 != line || !item.IsMap()) continue;
      for (const auto& kv : item) {
        BoundsInfo b;
        if (!kv.second.IsMap()) return b;
        for (const auto& p : kv.second) {
          const std::string k = p.first.as<std::string>();
          if (k == "min" || k.rfind("min_", 0) == 0) {
            b.has_min = true;
            b.min = p.second.as<double>();
          } else if (k == "max" || k.rfind("max_", 0) == 0) {
            b.has_max = true;
            b.max = p.second.as<double>();
          }
        }
        return b;
      }
    }
  } catch (const YAML::Exception&) {
  }
  return std::nullopt;
}

void expectation_direction(ParsedFiles& parsed, const std::string& kind, const std::string& file, int line,
                           Direction& dir, double& target) {
  // Kinds whose metric is a peak or a latency against an upper bound.
  if (kind == "no_fall" || kind.rfind("max_", 0) == 0 || kind == "event") {
    dir = Direction::kLower;
    return;
  }
  dir = Direction::kNone;
  const std::optional<BoundsInfo> b = bounds_in_file(parsed, file, line);
  if (!b) return;
  if (b->has_min && b->has_max) {
    dir = Direction::kTarget;
    target = 0.5 * (b->min + b->max);
  } else if (b->has_min) {
    dir = Direction::kHigher;
  } else if (b->has_max) {
    dir = Direction::kLower;
  }
}

nlohmann::json read_json_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

// suite.json's provenance block, flattened to "key.sub" = text, if there is one.
void flatten(const nlohmann::json& j, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      flatten(*it, prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else if (j.is_string()) {
    out.emplace_back(prefix, j.get<std::string>());
  } else if (!j.is_null()) {
    out.emplace_back(prefix, j.dump());
  }
}

MetricSeries& series(ScenarioRuns& s, const std::string& key, const std::string& metric, const std::string& unit,
                     const std::string& kind) {
  for (MetricSeries& m : s.metrics)
    if (m.key == key) return m;
  MetricSeries m;
  m.key = key;
  m.metric = metric;
  m.unit = unit;
  m.kind = kind;
  s.metrics.push_back(std::move(m));
  return s.metrics.back();
}

void add_sample(MetricSeries& m, uint64_t seed, double v) {
  if (!std::isfinite(v)) return;
  m.samples.seeds.push_back(seed);
  m.samples.values.push_back(v);
}

bool completed(Outcome o) {
  return o == Outcome::kPass || o == Outcome::kFail;
}

std::string fmt(double v, int digits = 4) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string signed_fmt(double v, int digits = 3) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.*g", digits, v);
  return buf;
}

std::string pass_text(const ScenarioRuns* s) {
  if (!s) return "-";
  return std::to_string(s->passed()) + "/" + std::to_string(s->rows.size());
}

double pass_rate(const ScenarioRuns& s) {
  return s.rows.empty() ? 0.0 : static_cast<double>(s.passed()) / static_cast<double>(s.rows.size());
}

Direction parse_direction(const YamlMap& m, const std::string& key, const std::string& text) {
  if (text == "lower") return Direction::kLower;
  if (text == "higher") return Direction::kHigher;
  if (text == "target") return Direction::kTarget;
  if (text == "none") return Direction::kNone;
  m.fail(key, "'" + text + "' is not a direction (lower, higher, target, none)");
}

Tolerances::Override read_override(YamlMap m) {
  m.allow({"abs", "rel", "direction", "target"});
  Tolerances::Override o;
  const Range non_negative{0.0, 1e300, ""};
  if (m.has("abs")) o.abs = m.required_number("abs", non_negative);
  if (m.has("rel")) o.rel = m.required_number("rel", non_negative);
  if (m.has("target")) o.target = m.required_number("target");
  if (m.has("direction")) o.direction = parse_direction(m, "direction", m.string("direction"));
  if (o.direction == Direction::kTarget && !o.target) m.fail("direction", "target needs a `target` value");
  m.finish();
  return o;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Tolerances.

Tolerances default_tolerances() {
  Tolerances t;
  t.by_unit = {{"deg", {0.5, 0.05}}, {"m", {0.005, 0.05}}, {"m/s", {0.01, 0.05}}, {"s", {0.05, 0.05}},
               {"A", {0.1, 0.05}},   {"W", {0.5, 0.05}},   {"J", {2.0, 0.05}},    {"", {0.0, 0.05}}};
  return t;
}

MetricRule Tolerances::rule(const std::string& scenario, const std::string& key, const std::string& unit, Direction dir,
                            double target) const {
  MetricRule r;
  r.direction = dir;
  r.target = target;
  const auto u = by_unit.find(unit);
  r.tolerance = u != by_unit.end() ? u->second : by_unit.count("") ? by_unit.at("") : Tolerance{0.0, 0.05};
  const auto apply = [&r](const Override& o) {
    if (o.abs) r.tolerance.abs = *o.abs;
    if (o.rel) r.tolerance.rel = *o.rel;
    if (o.direction) r.direction = *o.direction;
    if (o.target) r.target = *o.target;
  };
  if (const auto m = by_metric.find(key); m != by_metric.end()) apply(m->second);
  if (const auto s = by_scenario.find(scenario); s != by_scenario.end())
    if (const auto m = s->second.find(key); m != s->second.end()) apply(m->second);
  return r;
}

Tolerances read_tolerances(const std::string& path) {
  Tolerances t = default_tolerances();
  try {
    YAML::Node root;
    try {
      root = YAML::LoadFile(path);
    } catch (const YAML::BadFile&) {
      throw CompareError(path + ": cannot read the tolerance file");
    } catch (const YAML::Exception& e) {
      throw CompareError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
    }
    if (root.IsNull()) return t;
    if (!root.IsMap()) throw CompareError(path + ":1: the tolerance file must be a map (units, metrics, scenarios)");
    check_unique_keys(root, path);
    YamlMap top(root, path, "");
    top.allow({"units", "metrics", "scenarios"});
    if (top.has("units")) {
      YamlMap units = top.map("units");
      for (const std::string& u : units.keys()) {
        const Tolerances::Override o = read_override(units.map(u));
        if (o.direction || o.target) units.fail(u, "a unit takes only abs and rel");
        Tolerance& tol = t.by_unit[u];
        if (o.abs) tol.abs = *o.abs;
        if (o.rel) tol.rel = *o.rel;
      }
      units.finish();
    }
    if (top.has("metrics")) {
      YamlMap metrics = top.map("metrics");
      for (const std::string& k : metrics.keys()) t.by_metric[k] = read_override(metrics.map(k));
      metrics.finish();
    }
    if (top.has("scenarios")) {
      YamlMap scenarios = top.map("scenarios");
      for (const std::string& s : scenarios.keys()) {
        YamlMap per = scenarios.map(s);
        for (const std::string& k : per.keys()) t.by_scenario[s][k] = read_override(per.map(k));
        per.finish();
      }
      scenarios.finish();
    }
    top.finish();
  } catch (const ScenarioError& e) {
    throw CompareError(e.what());
  }
  return t;
}

// ---------------------------------------------------------------------------------------------
// Loading.

int ScenarioRuns::passed() const {
  int n = 0;
  for (const SuiteRow& r : rows) n += r.outcome == Outcome::kPass;
  return n;
}

const ScenarioRuns* LoadedSuite::find(const std::string& name) const {
  for (const ScenarioRuns& s : scenarios)
    if (s.name == name) return &s;
  return nullptr;
}

SuiteReport read_suite_dir(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw CompareError(dir + ": no such folder (a suite's --out folder)");
  const fs::path suite_json = fs::path(dir) / "suite.json";
  if (!fs::exists(suite_json, ec))
    throw CompareError(suite_json.string() + ": not found (is " + dir + " a suite's --out folder?)");
  try {
    return read_suite_json(suite_json.string());
  } catch (const SuiteError& e) {
    throw CompareError(e.what());
  }
}

LoadedSuite load_suite(const std::string& dir, const std::map<std::string, uint64_t>& plot_seed) {
  return load_suite(dir, read_suite_dir(dir), plot_seed);
}

LoadedSuite load_suite(const std::string& dir, SuiteReport report, const std::map<std::string, uint64_t>& plot_seed) {
  LoadedSuite L;
  L.dir = dir;
  L.report = std::move(report);
  const fs::path suite_json = fs::path(dir) / "suite.json";
  // The provenance block, read tolerantly: any object, shown as it is.
  const nlohmann::json raw = read_json_file(suite_json);
  if (raw.is_object() && raw.contains("provenance")) flatten(raw["provenance"], "", L.provenance);

  // Rows grouped by scenario, seed order.
  std::map<std::string, ScenarioRuns> by_name;
  ParsedFiles parsed;
  for (const SuiteRow& row : L.report.rows) {
    ScenarioRuns& s = by_name[row.name];
    s.name = row.name;
    s.rows.push_back(row);
  }
  // Every run's summary.json and telemetry.csv, read by a few threads (joined before the end).
  struct RunFiles {
    fs::path dir;
    nlohmann::json summary;
    std::shared_ptr<RunTrace> trace;
    std::string trace_error;
  };
  std::vector<RunFiles*> tasks;
  std::map<std::string, std::vector<RunFiles>> files;
  for (auto& [name, s] : by_name) {
    std::stable_sort(s.rows.begin(), s.rows.end(),
                     [](const SuiteRow& a, const SuiteRow& b) { return a.seed.value_or(0) < b.seed.value_or(0); });
    std::vector<RunFiles>& f = files[name];
    f.resize(s.rows.size());
    for (size_t i = 0; i < s.rows.size(); ++i) {
      const uint64_t seed = s.rows[i].seed.value_or(0);
      f[i].dir = L.report.seeds > 0 ? fs::path(dir) / name / ("seed-" + std::to_string(seed)) : fs::path(dir) / name;
      tasks.push_back(&f[i]);
    }
  }
  {
    std::atomic<size_t> next{0};
    const auto work = [&] {
      for (size_t i = next++; i < tasks.size(); i = next++) {
        RunFiles& f = *tasks[i];
        f.summary = read_json_file(f.dir / "summary.json");
        try {
          f.trace = std::make_shared<RunTrace>(read_run_trace((f.dir / "telemetry.csv").string()));
        } catch (const TraceError& e) {
          f.trace_error = e.what();
        }
      }
    };
    const unsigned n = std::clamp(std::thread::hardware_concurrency(), 1u, kMaxReadThreads);
    std::vector<std::thread> threads;
    for (unsigned k = 1; k < n && k < tasks.size(); ++k) threads.emplace_back(work);
    work();
    for (std::thread& t : threads) t.join();
  }
  for (auto& [name, s] : by_name) {
    const std::vector<RunFiles>& run_files = files[name];
    const auto want = plot_seed.find(name);
    double slip_sum = 0.0;
    int slip_runs = 0;
    for (size_t r = 0; r < s.rows.size(); ++r) {
      const SuiteRow& row = s.rows[r];
      const uint64_t seed = row.seed.value_or(0);
      // The expectations' values, kinds and directions.
      const nlohmann::json& summary = run_files[r].summary;
      std::map<std::string, std::pair<std::string, int>> kind_line;
      std::string scenario_file = row.file;
      if (summary.is_object()) {
        if (summary.contains("scenario_file") && summary["scenario_file"].is_string())
          scenario_file = summary["scenario_file"].get<std::string>();
        if (summary.contains("expectations") && summary["expectations"].is_array())
          for (const nlohmann::json& e : summary["expectations"])
            if (e.is_object() && e.contains("name") && e["name"].is_string())
              kind_line[e["name"].get<std::string>()] = {e.value("kind", std::string()), e.value("line", 0)};
      }
      for (const MetricValue& mv : row.metrics) {
        const bool fresh =
            std::none_of(s.metrics.begin(), s.metrics.end(), [&](const MetricSeries& m) { return m.key == mv.name; });
        MetricSeries& m = series(s, mv.name, mv.metric, mv.unit, "");
        if (fresh) {
          const auto kl = kind_line.find(mv.name);
          if (kl != kind_line.end()) {
            m.kind = kl->second.first;
            expectation_direction(parsed, m.kind, scenario_file, kl->second.second, m.direction, m.target);
          }
        }
        if (completed(row.outcome)) add_sample(m, seed, mv.value);
      }
      if (!completed(row.outcome) || !summary.is_object()) continue;
      // The run metrics, in kRunMetrics' order.
      double v[kRunMetricCount];
      std::fill(v, v + kRunMetricCount, kNaN);
      v[1] = number_at(summary, {"final_base_pose", "position_m"}, 0);
      v[2] = number_at(summary, {"final_base_pose", "position_m"}, 1);
      v[3] = number_at(summary, {"final_base_pose", "position_m"}, 2);
      v[4] = number_at(summary, {"final_base_pose", "rpy_rad"}, 2) * 180.0 / 3.14159265358979323846;
      v[10] = number_at(summary, {"motion", "mean_stance_slip_m"});
      v[11] = number_at(summary, {"motion", "max_stance_slip_m"});
      v[12] = number_at(summary, {"energy", "energy_J"});
      v[13] = number_at(summary, {"energy", "mean_power_W"});
      v[14] = number_at(summary, {"motion", "min_swing_clearance_m"});
      if (std::isfinite(v[10])) {
        slip_sum += v[10];
        ++slip_runs;
      }
      const bool plotted = want != plot_seed.end() ? want->second == seed : !s.plot_seed.has_value();
      if (const std::shared_ptr<RunTrace>& trace = run_files[r].trace) {
        const TraceMetrics tm = trace_metrics(*trace);
        v[0] = tm.mean_forward_speed_mps;
        v[5] = tm.max_abs_roll_deg;
        v[6] = tm.max_abs_pitch_deg;
        v[7] = tm.mean_height_m;
        v[8] = tm.rms_roll_deg;
        v[9] = tm.rms_pitch_deg;
        if (plotted) {
          s.plot_seed = seed;
          s.trace = trace;
        }
      } else if (plotted) {
        s.trace_note = run_files[r].trace_error;
      }
      for (size_t k = 0; k < kRunMetricCount; ++k) {
        if (k == 14 && !std::isfinite(v[k])) continue;  // no swing (no controller, or standing): no clearance
        MetricSeries& m = series(s, kRunMetrics[k].key, kRunMetrics[k].metric, kRunMetrics[k].unit, "run");
        m.direction = kRunMetrics[k].direction;
        add_sample(m, seed, v[k]);
      }
    }
    if (slip_runs > 0) s.mean_stance_slip_m = slip_sum / slip_runs;
    // Expectations first (file order), then the run metrics in the table's order.
    std::stable_partition(s.metrics.begin(), s.metrics.end(), [](const MetricSeries& m) { return m.kind != "run"; });
    L.scenarios.push_back(std::move(s));
  }
  return L;
}

// ---------------------------------------------------------------------------------------------
// Comparing.

const char* to_string(ScenarioStatus s) {
  switch (s) {
    case ScenarioStatus::kNewlyFailing:
      return "newly_failing";
    case ScenarioStatus::kWorse:
      return "worse";
    case ScenarioStatus::kBetter:
      return "better";
    case ScenarioStatus::kChanged:
      return "changed";
    case ScenarioStatus::kSame:
      return "same";
    case ScenarioStatus::kOnlyBaseline:
      return "only_baseline";
    case ScenarioStatus::kOnlyCandidate:
      break;
  }
  return "only_candidate";
}

int Comparison::count(ScenarioStatus s) const {
  int n = 0;
  for (const ScenarioComparison& c : scenarios) n += c.status == s;
  return n;
}

int Comparison::exit_code() const {
  return cand && (count(ScenarioStatus::kNewlyFailing) > 0 || count(ScenarioStatus::kWorse) > 0) ? 1 : 0;
}

Comparison compare_suites(const LoadedSuite& base, const LoadedSuite* cand, const Tolerances& tol, int resamples) {
  Comparison c;
  c.base = &base;
  c.cand = cand;
  c.resamples = resamples;
  std::set<std::string> names;
  for (const ScenarioRuns& s : base.scenarios) names.insert(s.name);
  if (cand)
    for (const ScenarioRuns& s : cand->scenarios) names.insert(s.name);
  const MetricSamples none;
  for (const std::string& name : names) {
    ScenarioComparison sc;
    sc.name = name;
    sc.base = base.find(name);
    sc.cand = cand ? cand->find(name) : nullptr;
    // The metrics: the baseline's order, then any only the candidate has.
    std::vector<const MetricSeries*> bm, cm;
    std::vector<std::string> keys;
    const auto add_keys = [&keys](const ScenarioRuns* s) {
      if (!s) return;
      for (const MetricSeries& m : s->metrics)
        if (std::find(keys.begin(), keys.end(), m.key) == keys.end()) keys.push_back(m.key);
    };
    add_keys(sc.base);
    add_keys(sc.cand);
    const auto find = [](const ScenarioRuns* s, const std::string& key) -> const MetricSeries* {
      if (!s) return nullptr;
      for (const MetricSeries& m : s->metrics)
        if (m.key == key) return &m;
      return nullptr;
    };
    for (const std::string& key : keys) {
      const MetricSeries* b = find(sc.base, key);
      const MetricSeries* k = find(sc.cand, key);
      const MetricSeries& any = b ? *b : *k;
      MetricComparison mc;
      mc.key = key;
      mc.metric = any.metric;
      mc.unit = any.unit;
      mc.kind = any.kind;
      mc.rule = tol.rule(name, key, any.unit, any.direction, any.target);
      const MetricSamples& bs = b ? b->samples : none;
      const MetricSamples& ks = k ? k->samples : none;
      const uint64_t seed = text_seed(name + "/" + key);
      mc.raw = bootstrap_mean_difference(bs, ks, resamples, seed);
      mc.bad = bootstrap_mean_difference(badness(bs, mc.rule.direction, mc.rule.target),
                                         badness(ks, mc.rule.direction, mc.rule.target), resamples, seed);
      if (!k) {
        // A single suite: its mean, no difference.
        double s = 0.0;
        for (double v : bs.values) s += v;
        mc.raw.n_base = static_cast<int>(bs.values.size());
        mc.raw.base_mean = bs.values.empty() ? kNaN : s / static_cast<double>(bs.values.size());
      }
      mc.tolerance = mc.rule.tolerance.of(mc.raw.base_mean);
      mc.verdict = verdict_of(mc.bad, mc.tolerance, mc.rule.direction);
      sc.metrics.push_back(std::move(mc));
    }
    // Outcomes: a seed that passed and no longer does, a pass rate that dropped.
    bool newly_failing = false;
    if (sc.base && sc.cand) {
      for (const SuiteRow& br : sc.base->rows)
        for (const SuiteRow& kr : sc.cand->rows)
          if (br.seed == kr.seed && br.outcome == Outcome::kPass && kr.outcome != Outcome::kPass) {
            sc.outcome_changes.push_back((kr.seed ? "seed " + std::to_string(*kr.seed) + ": " : std::string()) +
                                         "pass -> " + to_string(kr.outcome));
            newly_failing = true;
          }
      const double pb = pass_rate(*sc.base), pc = pass_rate(*sc.cand);
      if (pc < pb) {
        sc.outcome_changes.push_back("pass rate " + fmt(pb, 3) + " -> " + fmt(pc, 3));
        newly_failing = true;
      } else if (pc > pb) {
        sc.outcome_changes.push_back("pass rate " + fmt(pb, 3) + " -> " + fmt(pc, 3) + " (more pass)");
      }
    }
    const auto any = [&sc](Verdict v) {
      return std::any_of(sc.metrics.begin(), sc.metrics.end(),
                         [v](const MetricComparison& m) { return m.verdict == v; });
    };
    if (!sc.cand && cand) {
      sc.status = ScenarioStatus::kOnlyBaseline;
    } else if (!sc.base) {
      sc.status = ScenarioStatus::kOnlyCandidate;
    } else if (newly_failing) {
      sc.status = ScenarioStatus::kNewlyFailing;
    } else if (any(Verdict::kWorse)) {
      sc.status = ScenarioStatus::kWorse;
    } else if (any(Verdict::kBetter) || (sc.cand && pass_rate(*sc.cand) > pass_rate(*sc.base))) {
      sc.status = ScenarioStatus::kBetter;
    } else if (any(Verdict::kChanged)) {
      sc.status = ScenarioStatus::kChanged;
    }
    c.scenarios.push_back(std::move(sc));
  }
  std::stable_sort(c.scenarios.begin(), c.scenarios.end(),
                   [](const ScenarioComparison& a, const ScenarioComparison& b) {
                     return static_cast<int>(a.status) < static_cast<int>(b.status);
                   });
  return c;
}

// ---------------------------------------------------------------------------------------------
// Outputs.

namespace {

std::string ci_text(const DiffCi& d) {
  if (d.n_base == 0 || d.n_cand == 0) return "-";
  return "[" + signed_fmt(d.lo) + ", " + signed_fmt(d.hi) + "]";
}

std::string pairing_text(const DiffCi& d) {
  if (d.n_base == 0 || d.n_cand == 0) return "-";
  return d.paired ? "paired n=" + std::to_string(d.n_pairs)
                  : "unpaired " + std::to_string(d.n_base) + "/" + std::to_string(d.n_cand);
}

std::string with_unit(const std::string& v, const std::string& unit) {
  return unit.empty() ? v : v + " " + unit;
}

}  // namespace

void print_comparison(const Comparison& c, FILE* out) {
  std::fprintf(out, "%-26s %-14s %-9s %-9s %s\n", "scenario", "status", "base pass", "cand pass", "changes");
  for (const ScenarioComparison& s : c.scenarios) {
    int n_changed = 0;
    for (const MetricComparison& m : s.metrics)
      n_changed += m.verdict != Verdict::kSame && m.verdict != Verdict::kMissing;
    std::string changes;
    for (const std::string& o : s.outcome_changes) changes += (changes.empty() ? "" : "; ") + o;
    if (n_changed > 0)
      changes += (changes.empty() ? "" : "; ") + std::to_string(n_changed) + " metric(s) beyond tolerance";
    const bool unpaired = std::any_of(s.metrics.begin(), s.metrics.end(), [](const MetricComparison& m) {
      return m.raw.n_base > 0 && m.raw.n_cand > 0 && !m.raw.paired;
    });
    if (unpaired) changes += (changes.empty() ? "" : "; ") + std::string("unpaired: no seed in both suites");
    std::fprintf(out, "%-26s %-14s %-9s %-9s %s\n", s.name.c_str(), to_string(s.status), pass_text(s.base).c_str(),
                 pass_text(s.cand).c_str(), changes.c_str());
    for (const MetricComparison& m : s.metrics) {
      if (m.verdict == Verdict::kSame || m.verdict == Verdict::kMissing) continue;
      std::fprintf(out, "    %-8s %-28s %12s -> %-12s diff %s CI %s tol %s (%s, %s)\n", to_string(m.verdict),
                   m.key.c_str(), fmt(m.raw.base_mean).c_str(), fmt(m.raw.cand_mean).c_str(),
                   with_unit(signed_fmt(m.raw.diff), m.unit).c_str(), ci_text(m.raw).c_str(),
                   fmt(m.tolerance, 3).c_str(), to_string(m.rule.direction), pairing_text(m.raw).c_str());
    }
  }
  std::fprintf(out, "%d scenarios: %d newly failing, %d worse, %d better, %d changed, %d same",
               static_cast<int>(c.scenarios.size()), c.count(ScenarioStatus::kNewlyFailing),
               c.count(ScenarioStatus::kWorse), c.count(ScenarioStatus::kBetter), c.count(ScenarioStatus::kChanged),
               c.count(ScenarioStatus::kSame));
  const int only = c.count(ScenarioStatus::kOnlyBaseline) + c.count(ScenarioStatus::kOnlyCandidate);
  if (only > 0) std::fprintf(out, ", %d in one suite only", only);
  std::fprintf(out, " (bootstrap %d resamples, 95 %% interval)\n", c.resamples);
}

std::string comparison_json(const Comparison& c, const std::string& report_counts_json) {
  OrderedJson j = OrderedJson::object();
  j["format"] = "hyperdog-compare-1";
  const auto side = [](const LoadedSuite* s) {
    OrderedJson o = OrderedJson::object();
    if (!s) return OrderedJson(nullptr);
    o["dir"] = s->dir;
    o["seeds"] = s->report.seeds;
    o["seed_base"] = s->report.seed_base;
    o["runs"] = static_cast<int64_t>(s->report.rows.size());
    OrderedJson p = OrderedJson::object();
    for (const auto& [k, v] : s->provenance) p[k] = v;
    o["provenance"] = std::move(p);
    return o;
  };
  j["baseline"] = side(c.base);
  j["candidate"] = side(c.cand);
  j["bootstrap"] = {{"resamples", c.resamples}, {"confidence", 0.95}};
  j["counts"] = {{"scenarios", static_cast<int64_t>(c.scenarios.size())},
                 {"newly_failing", c.count(ScenarioStatus::kNewlyFailing)},
                 {"worse", c.count(ScenarioStatus::kWorse)},
                 {"better", c.count(ScenarioStatus::kBetter)},
                 {"changed", c.count(ScenarioStatus::kChanged)},
                 {"same", c.count(ScenarioStatus::kSame)},
                 {"only_baseline", c.count(ScenarioStatus::kOnlyBaseline)},
                 {"only_candidate", c.count(ScenarioStatus::kOnlyCandidate)}};
  j["exit_code"] = c.exit_code();
  OrderedJson scenarios = OrderedJson::array();
  for (const ScenarioComparison& s : c.scenarios) {
    OrderedJson o = OrderedJson::object();
    o["name"] = s.name;
    o["status"] = to_string(s.status);
    const auto runs = [](const ScenarioRuns* r) -> OrderedJson {
      if (!r) return nullptr;
      return {{"runs", static_cast<int64_t>(r->rows.size())},
              {"passed", r->passed()},
              {"pass_rate", json_number(pass_rate(*r))}};
    };
    o["baseline"] = runs(s.base);
    o["candidate"] = runs(s.cand);
    o["outcome_changes"] = s.outcome_changes;
    OrderedJson metrics = OrderedJson::array();
    for (const MetricComparison& m : s.metrics) {
      OrderedJson x = OrderedJson::object();
      x["key"] = m.key;
      x["metric"] = m.metric;
      x["unit"] = m.unit;
      x["kind"] = m.kind;
      x["direction"] = to_string(m.rule.direction);
      if (m.rule.direction == Direction::kTarget) x["target"] = json_number(m.rule.target);
      x["tolerance"] = json_number(m.tolerance);
      x["paired"] = m.raw.paired;
      x["n_baseline"] = m.raw.n_base;
      x["n_candidate"] = m.raw.n_cand;
      x["n_pairs"] = m.raw.n_pairs;
      x["baseline_mean"] = json_number(m.raw.base_mean);
      x["candidate_mean"] = c.cand ? json_number(m.raw.cand_mean) : OrderedJson(nullptr);
      const bool both = m.raw.n_base > 0 && m.raw.n_cand > 0;
      x["diff"] = both ? json_number(m.raw.diff) : OrderedJson(nullptr);
      x["ci"] = both ? OrderedJson::array({json_number(m.raw.lo), json_number(m.raw.hi)}) : OrderedJson(nullptr);
      x["verdict"] = to_string(m.verdict);
      metrics.push_back(std::move(x));
    }
    o["metrics"] = std::move(metrics);
    scenarios.push_back(std::move(o));
  }
  j["scenarios"] = std::move(scenarios);
  j["report"] = OrderedJson::parse(report_counts_json);
  return json_text(j);
}

std::string comparison_markdown(const Comparison& c) {
  std::ostringstream md;
  const int bad = c.count(ScenarioStatus::kNewlyFailing) + c.count(ScenarioStatus::kWorse);
  md << "## HyperDog compare: " << (bad > 0 ? "regressions" : "no regressions") << "\n\n";
  md << "**" << c.scenarios.size() << "** scenarios: **" << c.count(ScenarioStatus::kNewlyFailing)
     << "** newly failing, **" << c.count(ScenarioStatus::kWorse) << "** worse, **" << c.count(ScenarioStatus::kBetter)
     << "** better, " << c.count(ScenarioStatus::kChanged) << " changed, " << c.count(ScenarioStatus::kSame)
     << " same within noise (bootstrap " << c.resamples << " resamples, 95 % interval).\n\n";
  const auto provenance = [&md](const char* label, const LoadedSuite* s) {
    if (!s) return;
    md << "- " << label << ": `" << s->dir << "`";
    for (const auto& [k, v] : s->provenance)
      if (k == "commit" || k == "dirty") md << ", " << k << " `" << v << "`";
    md << "\n";
  };
  provenance("baseline", c.base);
  provenance("candidate", c.cand);
  md << "\n";
  if (bad == 0) {
    md << "No scenario newly fails, no metric is worse beyond its tolerance.\n";
    return md.str();
  }
  md << "### Regressions\n\n| scenario | status | metric | baseline | candidate | diff (95 % CI) | tolerance |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const ScenarioComparison& s : c.scenarios) {
    if (s.status != ScenarioStatus::kNewlyFailing && s.status != ScenarioStatus::kWorse) continue;
    std::string changes;
    for (const std::string& o : s.outcome_changes) changes += (changes.empty() ? "" : "; ") + o;
    if (!changes.empty())
      md << "| " << s.name << " | " << to_string(s.status) << " | outcome | " << pass_text(s.base) << " | "
         << pass_text(s.cand) << " | " << changes << " | |\n";
    for (const MetricComparison& m : s.metrics) {
      if (m.verdict != Verdict::kWorse) continue;
      md << "| " << s.name << " | " << to_string(s.status) << " | " << m.key << " | " << fmt(m.raw.base_mean) << " | "
         << fmt(m.raw.cand_mean) << " | " << with_unit(signed_fmt(m.raw.diff), m.unit) << " " << ci_text(m.raw) << " | "
         << fmt(m.tolerance, 3) << " |\n";
    }
  }
  return md.str();
}

}  // namespace hyperdog::sim
