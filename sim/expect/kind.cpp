// What the kinds share: reading a kind's parameters, the monitor's common result fields,
// number formatting.

#include "sim/expect/kind.hpp"

#include <cstdio>

namespace hyperdog::sim {

KindReader::KindReader(YamlMap& item, YamlMap& params_map, const YAML::Node& node, std::string kind,
                       const ParseContext& context, double from, double to)
    : params(params_map), scenario(context), from_s(from), to_s(to), item_(item), node_(node), kind_(std::move(kind)) {}

void KindReader::missing(const std::string& what) const {
  throw ScenarioError(where(params.file(), node_) + "key '" + item_.full(kind_) + "': " + what);
}

void KindReader::fail(const std::string& what) const {
  item_.fail(kind_, what);
}

double KindReader::required(const char* key, const std::string& why) {
  if (!params.has(key))
    throw ScenarioError(where(params.file(), node_) + "key '" + params.full(key) + "': missing (" + why + ")");
  return params.required_number(key);
}

Bounds KindReader::bounds(const char* min_key, const char* max_key) {
  Bounds b;
  b.has_min = params.has(min_key);
  b.has_max = params.has(max_key);
  if (b.has_min) b.min = params.required_number(min_key);
  if (b.has_max) b.max = params.required_number(max_key);
  if (!b.has_min && !b.has_max) missing(std::string("needs ") + min_key + " or " + max_key + " (or both)");
  if (b.has_min && b.has_max && b.min > b.max)
    params.fail(max_key, "must be >= " + std::string(min_key) + " (" + num(b.min) + "), got " + num(b.max));
  return b;
}

double KindReader::max(const char* key, double limit) {
  const double v = required(key, kind_ + " needs a bound");
  if (v < 0.0 || v > limit) params.fail(key, "must be in [0, " + num(limit) + "], got " + num(v));
  return v;
}

std::string_view Expectation::kind_name() const {
  return kind ? kind->name : std::string_view();
}

void RunSetup::unmeasurable(const Expectation& e, const std::string& why) const {
  throw ScenarioError(scenario_path + ":" + std::to_string(e.line) + ": expectation '" + e.name + "' (" +
                      std::string(e.kind->name) + ") " + why);
}

ExpectationMonitor::ExpectationMonitor(const Expectation& e, const RunSetup& run)
    : e_(e), run_(run), from_step_(std::llround(e.from_s / run.dt_s)), to_step_(std::llround(e.to_s / run.dt_s)) {}

ExpectationResult ExpectationMonitor::base_result(const char* unit) const {
  ExpectationResult res;
  res.unit = unit;
  res.name = e_.name;
  res.kind = std::string(e_.kind->name);
  res.line = e_.line;
  res.at_s = e_.to_s;
  return res;
}

std::string ExpectationMonitor::window_text() const {
  const bool whole = e_.from_s == 0.0 && e_.to_s == run_.duration_s;
  return whole ? "" : " over [" + fmt_t(e_.from_s) + ", " + fmt_t(e_.to_s) + "] s";
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string fmt_t(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", t);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

std::string with_unit(double v, const std::string& unit) {
  return unit.empty() ? fmt(v) : fmt(v) + " " + unit;
}

std::string verdict(const Bounds& b, double v, const std::string& unit) {
  const std::string u = unit.empty() ? "" : " " + unit;
  if (std::isnan(v)) return "not measured";
  if (b.has_min && v < b.min) return "< min " + fmt(b.min) + u;
  if (b.has_max && v > b.max) return "> max " + fmt(b.max) + u;
  if (b.has_min && b.has_max) return "within [" + fmt(b.min) + ", " + fmt(b.max) + "]" + u;
  return b.has_min ? ">= " + fmt(b.min) + u : "<= " + fmt(b.max) + u;
}

}  // namespace hyperdog::sim
