// `max_tracking_error`: the largest |servo target - servo angle| of any servo with a pulse
// (PD models: |hold target - joint| of any held joint) [deg].

#include "sim/expect/kinds/peak.hpp"

namespace hyperdog::sim {
namespace {

class Monitor final : public PeakMonitor {
 public:
  using PeakMonitor::PeakMonitor;
  void observe(const Observation& o) override {
    // The servo models have no state before the first step; the PD's targets do.
    if ((o.initial && run_.twin) || !in_window(o)) return;
    for (size_t ch = 0; ch < o.tracking_error_deg.size(); ++ch)
      if (!std::isnan(o.tracking_error_deg[ch])) hi_.offer(o.tracking_error_deg[ch], o.t_s, static_cast<int>(ch));
  }
  ExpectationResult result() const override { return peak_result("max tracking error", "deg", run_.channels); }
};

constexpr const char* kKeys[] = {"max_deg"};

}  // namespace

extern const ExpectationKind kMaxTrackingErrorKind;
constinit const ExpectationKind kMaxTrackingErrorKind = {
    "max_tracking_error", kKeys, [](KindReader& r) { return parse_max(r, "max_deg", 360.0); },
    [](const Expectation& e, const RunSetup& run, ObservationNeeds& needs) -> std::unique_ptr<ExpectationMonitor> {
      needs.tracking_error = true;
      return std::make_unique<Monitor>(e, run);
    }};

}  // namespace hyperdog::sim
