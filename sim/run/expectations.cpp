// Placeholder until expectations are implemented.

#include "sim/run/expectations.hpp"

namespace hyperdog::sim {

struct ExpectationTracker::Impl {};
ExpectationTracker::ExpectationTracker(const Scenario&, const ScenarioSim&) : impl_(std::make_unique<Impl>()) {}
ExpectationTracker::~ExpectationTracker() = default;
void ExpectationTracker::update(const ScenarioSim&, const StanceSlip&) {}
std::vector<ExpectationResult> ExpectationTracker::results() const { return {}; }

}  // namespace hyperdog::sim
