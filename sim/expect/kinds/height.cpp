// `height`: the base origin above the terrain under it; every step of the window must be
// within the bounds [m]. The metric is the extreme nearest to (or furthest beyond) a bound.

#include "sim/expect/kind.hpp"

namespace hyperdog::sim {
namespace {

class Monitor final : public ExpectationMonitor {
 public:
  Monitor(const Expectation& e, const RunSetup& run)
      : ExpectationMonitor(e, run), bounds_(e_.params_as<BoundsParams>().bounds) {}

  void observe(const Observation& o) override {
    if (!in_window(o)) return;
    hi_.offer(o.height_m, o.t_s, 0);
    lo_.offer(-o.height_m, o.t_s, 0);
  }
  bool settled(int64_t last_step) const override { return last_step >= from_step_; }  // once out, out
  ExpectationResult result() const override {
    ExpectationResult res = base_result("m");
    const std::string window = window_text();
    const double lo = -lo_.value, hi = hi_.value;
    const bool use_lo = bounds_.has_min && (!bounds_.has_max || lo - bounds_.min <= bounds_.max - hi);
    const Peak& p = use_lo ? lo_ : hi_;
    res.metric = use_lo ? "min height" : "max height";
    res.value = use_lo ? lo : hi;
    res.at_s = p.t_s;
    res.passed = bounds_.within(lo) && bounds_.within(hi);
    const std::string range = "range [" + fmt(lo) + ", " + fmt(hi) + "] m";
    res.reason = res.passed ? "height " + range + window + ", " + verdict(bounds_, res.value, "m")
                            : "height " + with_unit(res.value, "m") + " " + verdict(bounds_, res.value, "m") +
                                  " (at t = " + fmt_t(p.t_s) + " s; " + range + ")" + window;
    return res;
  }

 private:
  const Bounds& bounds_;  // [m]
  Peak hi_, lo_;          // lo_ holds the negated minimum
};

std::shared_ptr<const ExpectationParams> parse(KindReader& r) {
  auto p = std::make_shared<BoundsParams>();
  p->bounds = r.bounds("min_m", "max_m");
  return p;
}

std::unique_ptr<ExpectationMonitor> start(const Expectation& e, const RunSetup& run, ObservationNeeds& needs) {
  needs.height = true;
  return std::make_unique<Monitor>(e, run);
}

constexpr const char* kKeys[] = {"min_m", "max_m"};

}  // namespace

extern const ExpectationKind kHeightKind;
constinit const ExpectationKind kHeightKind = {"height", kKeys, parse, start};

}  // namespace hyperdog::sim
