// `heading_drift`: the largest |yaw - yaw at the window's first step| over the window,
// unwrapped [deg].

#include <cmath>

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
    const double d_deg = std::fabs(o.yaw_unwrapped_rad - yaw0_) * kRadToDeg;
    if (d_deg > max_deg_) {
      max_deg_ = d_deg;
      at_s_ = o.t_s;
    }
  }
  // A drift above the bound stays above it.
  bool settled(int64_t last_step) const override {
    return last_step >= to_step_ || (bounds_.has_max && max_deg_ > bounds_.max);
  }
  ExpectationResult result() const override {
    ExpectationResult res = base_result("deg");
    res.metric = "heading drift";
    res.value = max_deg_;
    res.at_s = at_s_;
    res.passed = bounds_.within(res.value);
    res.reason = "heading drifted up to " + with_unit(res.value, "deg") + " (at t = " + fmt_t(at_s_) + " s)" +
                 window_text() + ", " + verdict(bounds_, res.value, "deg");
    return res;
  }

 private:
  const Bounds& bounds_;               // [deg]
  double yaw0_ = 0.0;                  // unwrapped yaw at the window's first step [rad]
  double max_deg_ = 0.0, at_s_ = 0.0;  // largest drift so far and when [deg], [s]
};

std::shared_ptr<const ExpectationParams> parse(KindReader& r) {
  auto p = std::make_shared<BoundsParams>();
  p->bounds = r.bounds("min_deg", "max_deg");
  if (p->bounds.has_max && p->bounds.max < 0.0) r.params.fail("max_deg", "the drift is >= 0: max_deg must be >= 0");
  return p;
}

std::unique_ptr<ExpectationMonitor> start(const Expectation& e, const RunSetup& run, ObservationNeeds& needs) {
  needs.yaw = true;
  return std::make_unique<Monitor>(e, run);
}

constexpr const char* kKeys[] = {"min_deg", "max_deg"};

}  // namespace

extern const ExpectationKind kHeadingDriftKind;
constinit const ExpectationKind kHeadingDriftKind = {"heading_drift", kKeys, parse, start};

}  // namespace hyperdog::sim
