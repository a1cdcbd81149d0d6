// `heading_change`: the unwrapped yaw change from the window's first step to its last [deg].

#include "sim/expect/kind.hpp"

namespace hyperdog::sim {
namespace {

class Monitor final : public ExpectationMonitor {
 public:
  Monitor(const Expectation& e, const RunSetup& run)
      : ExpectationMonitor(e, run), bounds_(e_.params_as<BoundsParams>().bounds) {}

  void observe(const Observation& o) override {
    if (!in_window(o)) return;
    if (o.step == from_step_) yaw0_ = o.yaw_unwrapped_rad;
    yaw1_ = o.yaw_unwrapped_rad;
  }
  bool settled(int64_t last_step) const override { return last_step >= to_step_; }
  ExpectationResult result() const override {
    ExpectationResult res = base_result("deg");
    res.metric = "heading change";
    res.value = (yaw1_ - yaw0_) * kRadToDeg;
    res.passed = bounds_.within(res.value);
    res.reason =
        "heading changed " + with_unit(res.value, "deg") + window_text() + ", " + verdict(bounds_, res.value, "deg");
    return res;
  }

 private:
  const Bounds& bounds_;            // [deg]
  double yaw0_ = 0.0, yaw1_ = 0.0;  // unwrapped yaw, first and last [rad]
};

std::shared_ptr<const ExpectationParams> parse(KindReader& r) {
  auto p = std::make_shared<BoundsParams>();
  p->bounds = r.bounds("min_deg", "max_deg");
  return p;
}

std::unique_ptr<ExpectationMonitor> start(const Expectation& e, const RunSetup& run, ObservationNeeds& needs) {
  needs.yaw = true;
  return std::make_unique<Monitor>(e, run);
}

constexpr const char* kKeys[] = {"min_deg", "max_deg"};

}  // namespace

extern const ExpectationKind kHeadingChangeKind;
constinit const ExpectationKind kHeadingChangeKind = {"heading_change", kKeys, parse, start};

}  // namespace hyperdog::sim
