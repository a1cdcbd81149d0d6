#pragma once
// What a scenario expects of its run (scenarios/README.md, "expect"): each expectation is a
// metric of one kind, computed over the run (or a window of it), and a bound it must meet.
// The part every kind shares is here; each kind's parameters are its own type, and the kind
// itself (parse, observe, settled, result) is one row of the table in kinds.hpp.
// Bounds are kept in the unit their key names (max_deg in degrees, max_m in metres, ...).

#include <memory>
#include <string>
#include <string_view>

namespace hyperdog::sim {

struct ExpectationKind;  // kind.hpp

/// A kind's parameters as read from the scenario file; each kind derives its own.
struct ExpectationParams {
  virtual ~ExpectationParams() = default;
};

/// A min/max pair (either or both).
struct Bounds {
  bool has_min = false;
  double min = 0.0;
  bool has_max = false;
  double max = 0.0;
  bool within(double v) const { return (!has_min || v >= min) && (!has_max || v <= max); }
};

/// Parameters of the kinds that take a min/max pair and nothing else.
struct BoundsParams final : ExpectationParams {
  Bounds bounds;
};

/// Parameters of the kinds whose metric is a maximum against an upper bound.
struct MaxParams final : ExpectationParams {
  explicit MaxParams(double max_bound = 0.0) : max(max_bound) {}
  double max = 0.0;  // in the unit of the kind's key
};

struct Expectation {
  const ExpectationKind* kind = nullptr;            // a row of expectation_kinds() (kind.hpp)
  std::string name;                                 // unique in the scenario; defaults to kind (kind_N when repeated)
  double from_s = 0.0;                              // window the metric covers [s]
  double to_s = 0.0;                                // resolved: the run's end when not given
  int line = 0;                                     // 1-based line in the scenario file
  std::shared_ptr<const ExpectationParams> params;  // the kind's own parameter type

  /// The kind's name, as in the scenario file ("" without a kind).
  std::string_view kind_name() const;
  /// The parameters as the kind's type P; throws std::bad_cast for another type.
  template <class P>
  const P& params_as() const {
    return dynamic_cast<const P&>(*params);
  }
};

/// One expectation's verdict over a run.
struct ExpectationResult {
  std::string name;    // the expectation's name (unique in the scenario)
  std::string kind;    // its kind, as in the scenario file
  std::string metric;  // what was measured, e.g. "max tilt"
  double value = 0.0;  // the measured value, in `unit`; NaN (JSON null) for an event that never happened
  std::string unit;
  bool passed = false;
  std::string reason;  // one line: value against bound, e.g. "max tilt 12.3 deg > 10 deg (at t = 4.21 s)"
  int line = 0;        // the expectation's line in the scenario file
  double at_s = 0.0;   // when the value was reached (extremes, events) or the window's end [s]
};

}  // namespace hyperdog::sim
