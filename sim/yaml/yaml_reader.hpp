#pragma once
// Strict reading of YAML maps: each key is read at most once with its type checked, and any
// key left unread is an error naming its line; a key given twice in one map is an error naming
// both lines. Numbers are finite and, where a Range is given, within it. Messages read
// "FILE:LINE: key 'a.b': ...", e.g. "s.yaml:12: key 'push.force_N': 1e+308 is outside
// [-5000, 5000] N".

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "sim/yaml/scenario_error.hpp"

namespace hyperdog::sim {

/// A closed or half-open interval of valid values, with its unit for messages.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  const char* unit = "";  // "N", "m", "" (no unit)
  bool lo_open = false;   // (lo, ...: lo itself is outside
  bool hi_open = false;   // ..., hi): hi itself is outside

  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
  /// "[-5000, 5000] N", "(0, 0.01] s".
  std::string text() const;
};

/// A number in a message, the shortest text that reads back as the same double: fixed from
/// 1e-4 to 1e15 ("0.0009", "86400.5"), else scientific ("1e-06", "1e+308").
std::string number_text(double v);

class YamlMap {
 public:
  YamlMap(const YAML::Node& node, std::string file, std::string prefix);

  bool has(const std::string& key) const;
  /// The node under `key` (must exist); marks it read.
  YAML::Node take(const std::string& key);
  std::string string(const std::string& key, const std::string& fallback = "");
  double number(const std::string& key, double fallback);
  double required_number(const std::string& key);
  /// The same, within `range` (else "V is outside RANGE").
  double number(const std::string& key, double fallback, const Range& range);
  double required_number(const std::string& key, const Range& range);
  uint64_t unsigned_integer(const std::string& key, uint64_t fallback);
  /// true or false.
  bool boolean(const std::string& key, bool fallback);
  /// A sequence of exactly n numbers.
  std::vector<double> numbers(const std::string& key, size_t n);
  /// The same, each within `range`.
  std::vector<double> numbers(const std::string& key, size_t n, const Range& range);
  /// A nested map.
  YamlMap map(const std::string& key);
  /// Errors on the first key not in `known` (call first, so a typo is named before the
  /// key it was meant to be is reported missing).
  void allow(std::initializer_list<const char*> known) const;
  /// A one-key map naming a kind (`- slope: {...}`): the key, which must be one of `kinds`;
  /// more or fewer keys is the error "key 'PREFIX': <what>".
  std::string only_key(std::initializer_list<const char*> kinds, const std::string& what) const;
  /// Errors on every key that was not read.
  void finish() const;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& what) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  const std::string& file() const { return file_; }
  std::string full(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  /// Keys in document order.
  std::vector<std::string> keys() const;
  double as_number(const YAML::Node& n, const std::string& key) const;
  /// Errors with "V is outside RANGE" at `key` unless `range` contains `v`.
  void check(const std::string& key, double v, const Range& range) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::vector<std::string> read_;
};

/// "FILE:LINE: " for a node (line is 1-based).
std::string where(const std::string& file, const YAML::Node& node);

/// Errors on the first map, at any depth under `node` (itself included, flow maps too), that
/// gives a key twice: "FILE:LINE: key 'a.b': given twice (first at line N)".
void check_unique_keys(const YAML::Node& node, const std::string& file, const std::string& prefix = "");

}  // namespace hyperdog::sim
