// `speed_ratio`: the base's travel along the controller's commanded body velocity over the
// travel the command asks for, both summed over the window's steps with a command (the
// command rotated into the world by the base's heading); 1 = the commanded speed.

#include <cmath>

#include "sim/expect/kind.hpp"

namespace hyperdog::sim {
namespace {

class Monitor final : public ExpectationMonitor {
 public:
  Monitor(const Expectation& e, const RunSetup& run)
      : ExpectationMonitor(e, run), bounds_(e_.params_as<BoundsParams>().bounds) {}

  void observe(const Observation& o) override {
    // Before the first step the controller has not run.
    if (o.initial || !o.controller || !in_window(o)) return;
    const double dt_s = have_t_ ? o.t_s - t_prev_s_ : 0.0;
    t_prev_s_ = o.t_s;
    have_t_ = true;
    const double vx = o.controller->vx_mps, vy = o.controller->vy_mps;
    const double c_mps = std::hypot(vx, vy);
    if (c_mps <= 0.0 || dt_s <= 0.0) return;
    const double yaw = o.yaw_unwrapped_rad;
    const double ux = (vx * std::cos(yaw) - vy * std::sin(yaw)) / c_mps;
    const double uy = (vx * std::sin(yaw) + vy * std::cos(yaw)) / c_mps;
    actual_m_ += (o.v_mps.x() * ux + o.v_mps.y() * uy) * dt_s;
    commanded_m_ += c_mps * dt_s;
  }
  bool settled(int64_t last_step) const override { return last_step >= to_step_; }
  ExpectationResult result() const override {
    ExpectationResult res = base_result("");
    res.metric = "speed ratio";
    res.value = commanded_m_ > 0.0 ? actual_m_ / commanded_m_ : std::nan("");
    res.passed = bounds_.within(res.value);
    res.reason = commanded_m_ > 0.0 ? "travelled " + with_unit(actual_m_, "m") + " along the command of " +
                                          with_unit(commanded_m_, "m") + " (ratio " + fmt(res.value) + ")"
                                    : std::string("no velocity command");
    res.reason += window_text() + ", " + verdict(bounds_, res.value, "");
    return res;
  }

 private:
  const Bounds& bounds_;
  bool have_t_ = false;
  double t_prev_s_ = 0.0;
  double actual_m_ = 0.0, commanded_m_ = 0.0;  // along the command, and commanded [m]
};

std::shared_ptr<const ExpectationParams> parse(KindReader& r) {
  auto p = std::make_shared<BoundsParams>();
  p->bounds = r.bounds("min", "max");
  if (!r.scenario.controller_drive)
    r.params.fail("min",
                  "speed_ratio reads the controller's command: the scenario needs the controller drive (a "
                  "gamepad section)");
  return p;
}

std::unique_ptr<ExpectationMonitor> start(const Expectation& e, const RunSetup& run, ObservationNeeds& needs) {
  needs.yaw = true;
  return std::make_unique<Monitor>(e, run);
}

constexpr const char* kKeys[] = {"min", "max"};

}  // namespace

extern const ExpectationKind kSpeedRatioKind;
constinit const ExpectationKind kSpeedRatioKind = {"speed_ratio", kKeys, parse, start};

}  // namespace hyperdog::sim
