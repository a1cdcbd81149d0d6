#pragma once
// A scenario's expectations evaluated over its run: each gets a metric value and pass/fail
// with the reason. The tracker reads the simulation after every physics step.

#include <memory>
#include <string>
#include <vector>

#include "sim/run/stance_slip.hpp"
#include "sim/scenario/scenario.hpp"

namespace hyperdog::sim {

class ScenarioSim;

struct ExpectationResult {
  std::string name;        // the expectation's name (unique in the scenario)
  std::string kind;        // its kind, as in the scenario file
  std::string metric;      // what was measured, e.g. "max tilt [deg]"
  double value = 0.0;      // the measured value
  std::string unit;
  bool passed = false;
  std::string reason;      // one line: value against bound, e.g. "max tilt 12.3 deg > 10 deg"
  int line = 0;            // the expectation's line in the scenario file
};

class ExpectationTracker {
 public:
  /// Before the first step (the initial state is the reference for distances and headings).
  ExpectationTracker(const Scenario& scenario, const ScenarioSim& sim);
  ~ExpectationTracker();
  /// After every physics step; `slip` has been updated for this step.
  void update(const ScenarioSim& sim, const StanceSlip& slip);
  /// The results at the end of the run, in the scenario file's order.
  std::vector<ExpectationResult> results() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hyperdog::sim
