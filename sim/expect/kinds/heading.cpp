// The heading kinds, both on the unwrapped yaw relative to the window's first step [deg]:
// `heading_change`, the change from the window's first step to its last; `heading_drift`, the
// largest |yaw - yaw at the first step| over the window.

#include <cmath>

#include "sim/expect/kind.hpp"

namespace hyperdog::sim {
namespace {

// What both kinds share: the bounds and the yaw at the window's first step.
class HeadingMonitor : public ExpectationMonitor {
 public:
  HeadingMonitor(const Expectation& e, const RunSetup& run)
      : ExpectationMonitor(e, run), bounds_(e_.params_as<BoundsParams>().bounds) {}

  void observe(const Observation& o) final {
    if (!in_window(o)) return;
    if (o.step == from_step_) yaw0_ = o.yaw_unwrapped_rad;
    offer((o.yaw_unwrapped_rad - yaw0_) * kRadToDeg, o.t_s);
  }

 protected:
  /// The yaw relative to the window's first step at time t_s [deg].
  virtual void offer(double d_deg, double t_s) = 0;

  const Bounds& bounds_;  // [deg]

 private:
  double yaw0_ = 0.0;  // unwrapped yaw at the window's first step [rad]
};

class ChangeMonitor final : public HeadingMonitor {
 public:
  using HeadingMonitor::HeadingMonitor;

  bool settled(int64_t last_step) const override { return last_step >= to_step_; }
  ExpectationResult result() const override {
    ExpectationResult res = base_result("deg");
    res.metric = "heading change";
    res.value = last_deg_;
    res.passed = bounds_.within(res.value);
    res.reason =
        "heading changed " + with_unit(res.value, "deg") + window_text() + ", " + verdict(bounds_, res.value, "deg");
    return res;
  }

 private:
  void offer(double d_deg, double) override { last_deg_ = d_deg; }

  double last_deg_ = 0.0;  // at the last step seen [deg]
};

class DriftMonitor final : public HeadingMonitor {
 public:
  using HeadingMonitor::HeadingMonitor;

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
  void offer(double d_deg, double t_s) override {
    if (std::fabs(d_deg) <= max_deg_) return;
    max_deg_ = std::fabs(d_deg);
    at_s_ = t_s;
  }

  double max_deg_ = 0.0, at_s_ = 0.0;  // largest drift so far and when [deg], [s]
};

std::shared_ptr<const ExpectationParams> parse_change(KindReader& r) {
  auto p = std::make_shared<BoundsParams>();
  p->bounds = r.bounds("min_deg", "max_deg");
  return p;
}

std::shared_ptr<const ExpectationParams> parse_drift(KindReader& r) {
  auto p = std::make_shared<BoundsParams>();
  p->bounds = r.bounds("min_deg", "max_deg");
  if (p->bounds.has_max && p->bounds.max < 0.0) r.params.fail("max_deg", "the drift is >= 0: max_deg must be >= 0");
  return p;
}

template <class M>
std::unique_ptr<ExpectationMonitor> start(const Expectation& e, const RunSetup& run, ObservationNeeds& needs) {
  needs.yaw = true;
  return std::make_unique<M>(e, run);
}

constexpr const char* kKeys[] = {"min_deg", "max_deg"};

}  // namespace

extern const ExpectationKind kHeadingChangeKind;
constinit const ExpectationKind kHeadingChangeKind = {"heading_change", kKeys, parse_change, start<ChangeMonitor>};
extern const ExpectationKind kHeadingDriftKind;
constinit const ExpectationKind kHeadingDriftKind = {"heading_drift", kKeys, parse_drift, start<DriftMonitor>};

}  // namespace hyperdog::sim
