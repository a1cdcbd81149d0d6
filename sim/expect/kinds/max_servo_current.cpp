// `max_servo_current`: the largest |supply current| of any one servo [A] (actuator models).

#include "sim/expect/kinds/peak.hpp"

namespace hyperdog::sim {
namespace {

class Monitor final : public PeakMonitor {
 public:
  using PeakMonitor::PeakMonitor;
  void observe(const Observation& o) override {
    if (o.initial || !in_window(o)) return;
    for (size_t ch = 0; ch < o.servo_current_A.size(); ++ch)
      hi_.offer(std::abs(o.servo_current_A[ch]), o.t_s, static_cast<int>(ch));
  }
  ExpectationResult result() const override { return peak_result("max servo current", "A", run_.channels); }
};

constexpr const char* kKeys[] = {"max_A"};

}  // namespace

extern const ExpectationKind kMaxServoCurrentKind;
constinit const ExpectationKind kMaxServoCurrentKind = {
    "max_servo_current", kKeys,
    [](KindReader& r) {
      if (!r.scenario.actuator_models) r.fail("needs the servo models (model.actuator_models is false)");
      return parse_max(r, "max_A");
    },
    [](const Expectation& e, const RunSetup& run, ObservationNeeds&) -> std::unique_ptr<ExpectationMonitor> {
      if (!run.twin) run.unmeasurable(e, kNeedsTwin);
      return std::make_unique<Monitor>(e, run);
    }};

}  // namespace hyperdog::sim
