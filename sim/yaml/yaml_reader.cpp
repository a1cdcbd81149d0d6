// Strict YAML map reading with line numbers.

#include "sim/yaml/yaml_reader.hpp"

#include <algorithm>

namespace hyperdog::sim {

std::string where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  std::string out = file;
  if (mark.line >= 0) out.append(":").append(std::to_string(mark.line + 1));
  return out.append(": ");
}

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string prefix)
    : node_(node), file_(std::move(file)), prefix_(std::move(prefix)) {
  if (!node_.IsMap())
    throw ScenarioError(where(file_, node_) + (prefix_.empty() ? "the file" : "key '" + prefix_ + "'") +
                        " must be a map");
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
