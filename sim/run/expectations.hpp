#pragma once
// A scenario's expectations evaluated over its run: each gets a metric value and pass/fail
// with the reason. The tracker reads the simulation after every physics step into one
// Observation (sim/expect/observation.hpp), computing only what some expectation reads, and
// hands it to each expectation's monitor (its kind's, sim/expect/kinds/); the per-step work
// allocates nothing and builds no strings. scenarios/README.md ("expect") documents every
// kind, metric and event.

#include <memory>
#include <string>
#include <vector>

#include "sim/expect/expectation.hpp"
#include "sim/run/stance_slip.hpp"
#include "sim/scenario/scenario.hpp"

namespace hyperdog::sim {

class ScenarioSim;

/// One expectation's verdict as it stands after the last observed step (for a live display).
struct LiveExpectation {
  ExpectationResult result;  // as results() gives it now: value, unit, passed so far
  bool started = false;      // the last observed step is inside or past the expectation's window
  bool failed = false;       // failed for good (what failed_so_far() counts)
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
  /// Every expectation's verdict so far, in the scenario file's order; builds result
  /// strings, so call it at frame rate, not every step.
  std::vector<LiveExpectation> live() const;
  /// The results at the end of the run, in the scenario file's order.
  std::vector<ExpectationResult> results() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hyperdog::sim
