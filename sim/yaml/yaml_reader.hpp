#pragma once
// Strict reading of YAML maps: each key is read at most once with its type checked, and any
// key left unread is an error naming its line. Messages read "FILE:LINE: key 'a.b': ...".

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "sim/yaml/scenario_error.hpp"

namespace hyperdog::sim {

class YamlMap {
 public:
  YamlMap(const YAML::Node& node, std::string file, std::string prefix);

  bool has(const std::string& key) const;
  /// The node under `key` (must exist); marks it read.
  YAML::Node take(const std::string& key);
  std::string string(const std::string& key, const std::string& fallback = "");
  double number(const std::string& key, double fallback);
  double required_number(const std::string& key);
  uint64_t unsigned_integer(const std::string& key, uint64_t fallback);
  /// true or false.
  bool boolean(const std::string& key, bool fallback);
  /// A sequence of exactly n numbers.
  std::vector<double> numbers(const std::string& key, size_t n);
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

 private:
  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::vector<std::string> read_;
};

/// "FILE:LINE: " for a node (line is 1-based).
std::string where(const std::string& file, const YAML::Node& node);

}  // namespace hyperdog::sim
