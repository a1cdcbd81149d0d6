// `max_tilt`: the largest angle between body z and world z over the window [deg].

#include "sim/expect/kinds/peak.hpp"

namespace hyperdog::sim {
namespace {

class Monitor final : public PeakMonitor {
 public:
  using PeakMonitor::PeakMonitor;
  void observe(const Observation& o) override {
    if (in_window(o)) hi_.offer(o.tilt_deg, o.t_s, 0);
  }
  ExpectationResult result() const override { return peak_result("max tilt", "deg", {}); }
};

constexpr const char* kKeys[] = {"max_deg"};

}  // namespace

extern const ExpectationKind kMaxTiltKind;
constinit const ExpectationKind kMaxTiltKind = {
    "max_tilt", kKeys, [](KindReader& r) { return parse_max(r, "max_deg", 180.0); },
    [](const Expectation& e, const RunSetup& run, ObservationNeeds&) -> std::unique_ptr<ExpectationMonitor> {
      return std::make_unique<Monitor>(e, run);
    }};

}  // namespace hyperdog::sim
