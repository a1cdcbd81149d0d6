#pragma once
// An expectation kind is one ExpectationKind row: its name and keys, how it parses its
// parameters (KindReader, against the ParseContext of its scenario), and how it starts a
// monitor for a run (RunSetup) that observes each step, tells when its verdict is settled and
// gives the result. The kinds are in kinds/, the table of them in kinds.cpp.

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/expect/expectation.hpp"
#include "sim/expect/observation.hpp"
#include "sim/yaml/yaml_reader.hpp"

namespace hyperdog::sim {

/// What the kinds' parsers may check against: the rest of the scenario.
struct ParseContext {
  double duration_s = 0.0;
  bool controller_drive = false;         // the scenario has the controller drive (a gamepad section)
  bool actuator_models = true;           // model.actuator_models
  std::vector<double> link_loss_from_s;  // the gamepad's link-loss windows' starts, in file order [s]
  std::vector<double> push_t_s;          // the disturbances' push times, in file order [s]
};

/// A kind's view of its list item while it is parsed: the parameter map (read each key at
/// most once; keys outside the kind's row are already rejected), the window, the scenario.
/// Errors read "FILE:LINE: key 'expect[i].kind...': what".
class KindReader {
 public:
  KindReader(YamlMap& item, YamlMap& params, const YAML::Node& node, std::string kind, const ParseContext& scenario,
             double from_s, double to_s);

  YamlMap& params;
  const ParseContext& scenario;
  const double from_s, to_s;  // the window, read and checked [s]

  const std::string& kind() const { return kind_; }
  /// Error at the list item about the kind as a whole ("needs ...").
  [[noreturn]] void missing(const std::string& what) const;
  /// Error at the kind's key.
  [[noreturn]] void fail(const std::string& what) const;
  /// A number that must be given; missing: "key '...KEY': missing (why)".
  double required(const char* key, const std::string& why);
  /// A min/max pair under these keys: at least one, min <= max.
  Bounds bounds(const char* min_key, const char* max_key);
  /// A required upper bound in [0, limit].
  double max(const char* key, double limit = 1e300);

 private:
  YamlMap& item_;
  const YAML::Node& node_;
  std::string kind_;
};

/// What a run offers the kinds' monitors, fixed before the first step.
struct RunSetup {
  std::string scenario_path;  // for errors
  double dt_s = 0.001;        // physics step [s]
  double duration_s = 0.0;
  bool twin = false;               // the twin's actuator models run
  bool controller = false;         // the controller drive runs
  bool controller_phases = false;  // stance and swing are the controller's (StanceSlip), not contact's
  std::string model_name;
  std::vector<std::string> links;  // ModelSpec link names, by index
  std::vector<std::string> feet;   // contact links, in StanceSlip's order
  // Per tracking-error channel: "servo 4 (FL_upper_joint)", or (PD models) "joint FL_upper_joint".
  std::vector<std::string> channels;
  std::vector<std::string> paws;  // the twin's paw links, per leg

  /// "FILE:LINE: expectation 'NAME' (KIND) why" as a ScenarioError.
  [[noreturn]] void unmeasurable(const Expectation& e, const std::string& why) const;
};
inline constexpr const char* kNeedsTwin =
    "needs the twin's actuator models (the model has no <twin> element, or model.actuator_models is false)";

/// One expectation over one run: observe() after every step (allocates nothing, builds no
/// strings), result() at the end or whenever a live verdict is wanted.
class ExpectationMonitor {
 public:
  ExpectationMonitor(const Expectation& e, const RunSetup& run);
  virtual ~ExpectationMonitor() = default;

  /// The initial state (o.initial), then every step.
  virtual void observe(const Observation& o) = 0;
  /// Whether the verdict can no longer change once `last_step` has been observed (a maximum
  /// past its bound stays past it, an event's deadline has passed, ...).
  virtual bool settled(int64_t last_step) const = 0;
  virtual ExpectationResult result() const = 0;

 protected:
  bool in_window(const Observation& o) const { return o.step >= from_step_ && o.step <= to_step_; }
  /// Name, kind, line and unit; at_s the window's end.
  ExpectationResult base_result(const char* unit) const;
  /// "" for the whole run, else " over [from, to] s".
  std::string window_text() const;

  const Expectation e_;
  const RunSetup& run_;
  int64_t from_step_ = 0, to_step_ = 0;  // the window in steps
};

/// A kind: one row of the table (kinds.hpp).
struct ExpectationKind {
  std::string_view name;              // as in the scenario file
  std::span<const char* const> keys;  // its own keys (name, from_s, to_s are everyone's)
  /// The parameters; throws ScenarioError.
  std::shared_ptr<const ExpectationParams> (*parse)(KindReader& r);
  /// A monitor for a run; sets what it reads in `needs`; throws ScenarioError (through
  /// RunSetup::unmeasurable) when the run cannot measure it.
  std::unique_ptr<ExpectationMonitor> (*start)(const Expectation& e, const RunSetup& run, ObservationNeeds& needs);
};

// Shared by the kinds' monitors.

inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The largest value offered, with when and where (a channel, paw or joint index).
struct Peak {
  double value = -std::numeric_limits<double>::infinity();
  double t_s = kNaN;
  int which = -1;
  void offer(double v, double t, int w) {
    if (v > value) {
      value = v;
      t_s = t;
      which = w;
    }
  }
};

/// "%g": numbers in parse errors.
std::string num(double v);
/// "%.4g": values in results.
std::string fmt(double v);
/// A time with up to three decimals, trailing zeros dropped.
std::string fmt_t(double t);
/// fmt(v) and the unit, if any.
std::string with_unit(double v, const std::string& unit);
/// "within [a, b] m", "<= b m", "< min a m", ...
std::string verdict(const Bounds& b, double v, const std::string& unit);

/// "a, b, c".
template <size_t N>
std::string join(const std::array<const char*, N>& names) {
  std::string out;
  for (const char* n : names) out.append(out.empty() ? "" : ", ").append(n);
  return out;
}
/// Index of `name` in a name table, -1 if absent.
template <size_t N>
int lookup(const std::array<const char*, N>& names, const std::string& name) {
  for (size_t i = 0; i < N; ++i)
    if (name == names[i]) return static_cast<int>(i);
  return -1;
}

}  // namespace hyperdog::sim
