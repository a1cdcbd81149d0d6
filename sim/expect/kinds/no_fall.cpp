// `no_fall`: metric the max tilt [deg]; fails at the first step the base touches anything or
// the tilt exceeds tilt_deg.

#include "sim/expect/kinds/no_fall.hpp"

#include "sim/expect/kind.hpp"

namespace hyperdog::sim {
namespace {

class Monitor final : public ExpectationMonitor {
 public:
  Monitor(const Expectation& e, const RunSetup& run)
      : ExpectationMonitor(e, run), tilt_deg_(e.params_as<NoFallParams>().tilt_deg) {}

  void observe(const Observation& o) override {
    if (!in_window(o)) return;
    hi_.offer(o.tilt_deg, o.t_s, 0);
    if (std::isnan(fall_t_s_) && (o.base_contact || o.tilt_deg > tilt_deg_)) {
      fall_t_s_ = o.t_s;
      fall_by_contact_ = o.base_contact;
      fall_tilt_deg_ = o.tilt_deg;
    }
  }
  bool settled(int64_t last_step) const override { return last_step >= from_step_; }  // a fall stays a fall
  ExpectationResult result() const override {
    ExpectationResult res = base_result("deg");
    const std::string window = window_text();
    res.metric = "max tilt";
    res.value = hi_.value;
    res.passed = std::isnan(fall_t_s_);
    if (res.passed) {
      res.at_s = hi_.t_s;
      res.reason = "no fall: the base touched nothing, max tilt " + with_unit(res.value, "deg") +
                   " <= " + with_unit(tilt_deg_, "deg") + window;
    } else {
      res.at_s = fall_t_s_;
      res.reason =
          "fell at t = " + fmt_t(fall_t_s_) + " s: " +
          (fall_by_contact_ ? "the base touched the ground (tilt " + with_unit(fall_tilt_deg_, "deg") + ")"
                            : "tilt " + with_unit(fall_tilt_deg_, "deg") + " > " + with_unit(tilt_deg_, "deg")) +
          window;
    }
    return res;
  }

 private:
  double tilt_deg_;
  Peak hi_;
  double fall_t_s_ = kNaN;  // the first fall
  bool fall_by_contact_ = false;
  double fall_tilt_deg_ = 0.0;
};

std::shared_ptr<const ExpectationParams> parse(KindReader& r) {
  auto p = std::make_shared<NoFallParams>();
  p->tilt_deg = r.params.number("tilt_deg", kFallTilt_deg);
  if (!(p->tilt_deg > 0.0 && p->tilt_deg <= 180.0)) r.params.fail("tilt_deg", "must be in (0, 180] deg");
  return p;
}

std::unique_ptr<ExpectationMonitor> start(const Expectation& e, const RunSetup& run, ObservationNeeds& needs) {
  needs.contact = true;
  return std::make_unique<Monitor>(e, run);
}

constexpr const char* kKeys[] = {"tilt_deg"};

}  // namespace

extern const ExpectationKind kNoFallKind;
constinit const ExpectationKind kNoFallKind = {"no_fall", kKeys, parse, start};

}  // namespace hyperdog::sim
