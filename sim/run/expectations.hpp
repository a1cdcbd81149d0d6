#pragma once
// A scenario's expectations evaluated over its run: each gets a metric value and pass/fail
// with the reason. The tracker reads the simulation after every physics step; the per-step
// work is a pass over preallocated state (no allocation, no strings), the shared quantities
// (base pose, tilt, yaw, height) computed once per step and only when some expectation reads
// them. scenarios/README.md ("expect") documents every kind, metric and event.

#include <memory>
#include <string>
#include <vector>

#include "sim/run/stance_slip.hpp"
#include "sim/scenario/scenario.hpp"

namespace hyperdog::sim {

class ScenarioSim;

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

class ExpectationTracker {
 public:
  /// Before the first step (the initial state is the reference for distances and headings,
  /// and counts as the window's first sample). Throws ScenarioError (file and line) for an
  /// expectation the simulation cannot measure: servo current or paw compression without
  /// the twin's actuator models, a controller signal without the controller drive.
  ExpectationTracker(const Scenario& scenario, const ScenarioSim& sim);
  ~ExpectationTracker();
  /// After every physics step; `slip` has been updated for this step. Allocates nothing.
  void update(const ScenarioSim& sim, const StanceSlip& slip);
  /// Whether an expectation has already failed for good (a maximum exceeded, a fall, an event
  /// past its deadline), e.g. for a live pass/fail display; builds result strings, so call it
  /// at frame rate, not every step.
  bool failed_so_far() const;
  /// The results at the end of the run, in the scenario file's order.
  std::vector<ExpectationResult> results() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hyperdog::sim
