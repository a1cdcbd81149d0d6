#pragma once
// Controller parameter files (YAML): nested maps whose dotted paths are the names of the
// controller's tunables (controller/include/hyperdog/controller/param_table.hpp), any
// subset of them, e.g. `gait: {trot_cycle_us: 900000}`. Strict like scenario files: an
// unknown key (with the closest name), a wrong type or a value outside the entry's range is
// a ScenarioError "FILE:LINE: key 'gait.trot_cycle_us': ...". Also the dump (every key with
// its value, unit, range and description) and the parameter set's canonical text and hash.

#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

#include "hyperdog/controller/param_table.hpp"
#include "sim/yaml/scenario_error.hpp"

namespace hyperdog::sim {

/// One value set by a parameter file or a scenario, and where.
struct ParamSetting {
  int index = 0;       // into controller::kParamTable
  double value = 0.0;  // exact for every type (bool 0 or 1)
  std::string file;    // the file that set it
  int line = 0;        // 1-based
};

/// Settings in the order given: a later setting of a key replaces an earlier one.
struct ParamSettings {
  std::vector<ParamSetting> values;
  std::vector<std::string> files;  // the parameter files read (inline maps: none)

  /// Appends `later`'s settings and files (they win over these).
  void append(const ParamSettings& later);
};

/// Reads a parameter file. Throws ScenarioError (missing file, malformed YAML, bad key or value).
ParamSettings load_params_file(const std::string& path);
/// The same from text; `path` names it in messages.
ParamSettings parse_params_text(const std::string& yaml, const std::string& path);
/// A map of parameters: a file's root, or a scenario's inline map; `prefix` is the map's own
/// key in messages ("" for a file's root, "controller.params" inline).
ParamSettings parse_params_map(const YAML::Node& map, const std::string& file, const std::string& prefix);

/// Applies `settings` in order to `p`, then checks the rules between fields
/// (controller::check_param_relations): a broken rule is a ScenarioError naming both keys, at
/// the line of the last setting of either. `context` names the set when no setting is involved.
void apply_params(const ParamSettings& settings, controller::ControllerParams& p, const std::string& context);
/// Only the rules between fields, as apply_params reports them.
void check_param_relations(const controller::ControllerParams& p, const ParamSettings& settings,
                           const std::string& context);

/// A value as a parameter file writes it: true/false, an integer, or the shortest float text
/// that reads back as the same float.
std::string param_value_text(const controller::ParamDesc& d, const controller::ControllerParams& p);

/// A complete parameter file: every key with its value, and above it a comment with the
/// description, unit and range. `heading` lines become comments at the top.
std::string params_yaml(const controller::ControllerParams& p, const std::vector<std::string>& heading);

/// The canonical text of a parameter set: "name: value\n" for every table entry, in table
/// order (the dump without comments and nesting). Its SHA-256 identifies the set.
std::string params_canonical_text(const controller::ControllerParams& p);
/// SHA-256 of params_canonical_text, 64 lowercase hex digits.
std::string params_sha256(const controller::ControllerParams& p);

/// (name, value text) of every entry where `p` differs from `base`, in table order.
std::vector<std::pair<std::string, std::string>> param_differences(const controller::ControllerParams& base,
                                                                   const controller::ControllerParams& p);

}  // namespace hyperdog::sim
