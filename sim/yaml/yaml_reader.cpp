// Strict YAML map reading with line numbers.

#include "sim/yaml/yaml_reader.hpp"

#include <algorithm>
#include <charconv>

namespace hyperdog::sim {

std::string where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  std::string out = file;
  if (mark.line >= 0) out.append(":").append(std::to_string(mark.line + 1));
  return out.append(": ");
}

std::string number_text(double v) {
  // Fixed notation from 1e-4 to 1e15 ("0.0009", "10000000"), else scientific ("1e+308").
  const double a = std::abs(v);
  const bool fixed = a == 0.0 || (a >= 1e-4 && a < 1e15);
  char buf[64];
  const auto r =
      std::to_chars(buf, buf + sizeof buf, v, fixed ? std::chars_format::fixed : std::chars_format::scientific);
  return std::string(buf, r.ptr);
}

std::string Range::text() const {
  std::string out = std::string(lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) + (hi_open ? ")" : "]");
  if (*unit) out.append(" ").append(unit);
  return out;
}

namespace {

std::string joined(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

// One map's keys, in document order: the second of two equal scalar keys is an error.
void check_map_keys(const YAML::Node& map, const std::string& file, const std::string& prefix) {
  std::vector<std::pair<std::string, int>> seen;  // key, 1-based line
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) continue;
    const std::string key = kv.first.Scalar();
    const auto first = std::find_if(seen.begin(), seen.end(), [&](const auto& k) { return k.first == key; });
    if (first != seen.end())
      throw ScenarioError(where(file, kv.first) + "key '" + joined(prefix, key) + "': given twice (first at line " +
                          std::to_string(first->second) + ")");
    seen.emplace_back(key, kv.first.Mark().line + 1);
  }
}

}  // namespace

void check_unique_keys(const YAML::Node& node, const std::string& file, const std::string& prefix) {
  if (node.IsMap()) {
    check_map_keys(node, file, prefix);
    for (const auto& kv : node)
      check_unique_keys(kv.second, file, joined(prefix, kv.first.IsScalar() ? kv.first.Scalar() : "?"));
  } else if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) check_unique_keys(node[i], file, prefix + "[" + std::to_string(i) + "]");
  }
}

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string prefix)
    : node_(node), file_(std::move(file)), prefix_(std::move(prefix)) {
  if (!node_.IsMap())
    throw ScenarioError(where(file_, node_) + (prefix_.empty() ? "the file" : "key '" + prefix_ + "'") +
                        " must be a map");
  check_map_keys(node_, file_, prefix_);
}

void YamlMap::fail(const YAML::Node& at, const std::string& key, const std::string& what) const {
  throw ScenarioError(where(file_, at) + "key '" + full(key) + "': " + what);
}

void YamlMap::fail(const std::string& key, const std::string& what) const {
  fail(has(key) ? node_[key] : node_, key, what);
}

bool YamlMap::has(const std::string& key) const {
  return static_cast<bool>(node_[key]);
}

YAML::Node YamlMap::take(const std::string& key) {
  if (!has(key)) throw ScenarioError(where(file_, node_) + "missing key '" + full(key) + "'");
  read_.push_back(key);
  return node_[key];
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

double YamlMap::as_number(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(n, key, "must be a number");
  double v = 0.0;
  if (!YAML::convert<double>::decode(n, v)) fail(n, key, "must be a number, got '" + n.Scalar() + "'");
  if (!std::isfinite(v)) fail(n, key, "must be finite, got '" + n.Scalar() + "'");
  return v;
}

void YamlMap::check(const std::string& key, double v, const Range& range) const {
  if (!range.contains(v)) fail(key, number_text(v) + " is outside " + range.text());
}

double YamlMap::number(const std::string& key, double fallback, const Range& range) {
  const double v = number(key, fallback);
  check(key, v, range);
  return v;
}

double YamlMap::required_number(const std::string& key, const Range& range) {
  const double v = required_number(key);
  check(key, v, range);
  return v;
}

std::vector<double> YamlMap::numbers(const std::string& key, size_t count, const Range& range) {
  const std::vector<double> out = numbers(key, count);
  for (double v : out) check(key, v, range);
  return out;
}

std::string YamlMap::string(const std::string& key, const std::string& fallback) {
  if (!has(key)) return fallback;
  const YAML::Node n = take(key);
  if (!n.IsScalar()) fail(n, key, "must be a string");
  return n.Scalar();
}

double YamlMap::number(const std::string& key, double fallback) {
  return has(key) ? as_number(take(key), key) : fallback;
}

double YamlMap::required_number(const std::string& key) {
  return as_number(take(key), key);
}

uint64_t YamlMap::unsigned_integer(const std::string& key, uint64_t fallback) {
  if (!has(key)) return fallback;
  const YAML::Node n = take(key);
  uint64_t v = 0;
  if (!n.IsScalar() || n.Scalar().empty() || n.Scalar()[0] == '-' || !YAML::convert<uint64_t>::decode(n, v))
    fail(n, key, "must be a non-negative integer");
  return v;
}

bool YamlMap::boolean(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const YAML::Node n = take(key);
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(n, key, "must be true or false");
  return v;
}

std::vector<double> YamlMap::numbers(const std::string& key, size_t count) {
  const YAML::Node n = take(key);
  if (!n.IsSequence() || n.size() != count) fail(n, key, "must be a list of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (const auto& e : n) out.push_back(as_number(e, key));
  return out;
}

YamlMap YamlMap::map(const std::string& key) {
  return YamlMap(take(key), file_, full(key));
}

void YamlMap::allow(std::initializer_list<const char*> known) const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (std::find_if(known.begin(), known.end(), [&](const char* k) { return key == k; }) == known.end())
      throw ScenarioError(where(file_, kv.first) + "unknown key '" + full(key) + "'");
  }
}

std::string YamlMap::only_key(std::initializer_list<const char*> kinds, const std::string& what) const {
  allow(kinds);
  const std::vector<std::string> k = keys();
  if (k.size() != 1) throw ScenarioError(where(file_, node_) + "key '" + prefix_ + "': " + what);
  return k.front();
}

void YamlMap::finish() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(read_.begin(), read_.end(), key) == read_.end())
      throw ScenarioError(where(file_, kv.first) + "unknown key '" + full(key) + "'");
  }
}

}  // namespace hyperdog::sim
