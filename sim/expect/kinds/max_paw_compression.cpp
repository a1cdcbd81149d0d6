// `max_paw_compression`: the largest paw spring compression of any leg [m] (actuator models).

#include "sim/expect/kinds/peak.hpp"

namespace hyperdog::sim {
namespace {

class Monitor final : public PeakMonitor {
 public:
  using PeakMonitor::PeakMonitor;
  void observe(const Observation& o) override {
    if (o.initial || !in_window(o)) return;
    for (size_t l = 0; l < o.paw_compression_m.size(); ++l)
      hi_.offer(o.paw_compression_m[l], o.t_s, static_cast<int>(l));
  }
  ExpectationResult result() const override { return peak_result("max paw compression", "m", run_.paws); }
};

constexpr const char* kKeys[] = {"max_m"};

}  // namespace

extern const ExpectationKind kMaxPawCompressionKind;
constinit const ExpectationKind kMaxPawCompressionKind = {
    "max_paw_compression", kKeys,
    [](KindReader& r) {
      if (!r.scenario.actuator_models) r.fail("needs the paw spring models (model.actuator_models is false)");
      return parse_max(r, "max_m");
    },
    [](const Expectation& e, const RunSetup& run, ObservationNeeds&) -> std::unique_ptr<ExpectationMonitor> {
      if (!run.twin) run.unmeasurable(e, kNeedsTwin);
      return std::make_unique<Monitor>(e, run);
    }};

}  // namespace hyperdog::sim
