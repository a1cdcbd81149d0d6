// `min_swing_clearance`: the lowest a swinging paw gets above the terrain under it [m]: the
// contact point (lowest point of the paw sphere) over the controller's swing phases in the
// window, each swing's first and last `edge_s` (default 0.05 s) left out (there the paw
// leaves and reaches the ground). A dragging swing paw shows as a clearance near 0. Needs
// the controller drive with the twin's paws (its swing phases); no swing sample fails.

#include "sim/expect/kind.hpp"
#include "sim/expect/stance.hpp"

namespace hyperdog::sim {
namespace {

struct Params final : ExpectationParams {
  double min_m = 0.0;
  double edge_s = 0.05;
};

class Monitor final : public ExpectationMonitor {
 public:
  Monitor(const Expectation& e, const RunSetup& run)
      : ExpectationMonitor(e, run),
        p_(e.params_as<Params>()),
        clearance_(run.feet.size(), static_cast<size_t>(std::llround(p_.edge_s / run.dt_s))) {}

  void observe(const Observation& o) override {
    if (o.initial || !in_window(o)) return;
    for (size_t i = 0; i < o.in_swing.size(); ++i) clearance_.offer(i, o.in_swing[i] != 0, o.paw_height_m[i], o.t_s);
  }
  // A minimum once below its bound stays below it.
  bool settled(int64_t last_step) const override {
    return last_step >= to_step_ || (clearance_.any() && clearance_.min_m() < p_.min_m);
  }
  ExpectationResult result() const override {
    ExpectationResult res = base_result("m");
    res.metric = "min swing clearance";
    const std::string window = window_text();
    if (!clearance_.any()) {
      res.value = kNaN;
      res.passed = false;
      res.reason = "min swing clearance: no swing sample (swings longer than 2 x " + fmt(p_.edge_s) + " s)" + window;
      return res;
    }
    res.value = clearance_.min_m();
    res.at_s = clearance_.t_s();
    res.passed = res.value >= p_.min_m;
    const int f = clearance_.foot();
    const std::string who =
        f >= 0 && f < static_cast<int>(run_.feet.size()) ? run_.feet[static_cast<size_t>(f)] + " " : "";
    res.reason = "min swing clearance " + with_unit(res.value, "m") + (res.passed ? " >= " : " < ") +
                 with_unit(p_.min_m, "m") + " (" + who + "at t = " + fmt_t(res.at_s) + " s, " +
                 std::to_string(clearance_.samples()) + " swing samples)" + window;
    return res;
  }

 private:
  const Params& p_;
  SwingClearance clearance_;
};

std::shared_ptr<const ExpectationParams> parse(KindReader& r) {
  auto p = std::make_shared<Params>();
  if (!r.scenario.controller_drive)
    r.fail("needs the controller drive (a gamepad section): the swing phases are the controller's");
  p->min_m = r.required("min_m", "min_swing_clearance needs a bound");
  if (!(p->min_m >= 0.0 && p->min_m <= 1.0)) r.params.fail("min_m", "must be in [0, 1], got " + num(p->min_m));
  p->edge_s = r.params.number("edge_s", 0.05, Range{0.0, 1.0, "s"});
  return p;
}

std::unique_ptr<ExpectationMonitor> start(const Expectation& e, const RunSetup& run, ObservationNeeds& needs) {
  if (!run.controller_phases)
    run.unmeasurable(e, "needs the controller drive with the twin's paws as the feet (the controller's swing phases)");
  needs.stance = true;
  return std::make_unique<Monitor>(e, run);
}

constexpr const char* kKeys[] = {"min_m", "edge_s"};

}  // namespace

extern const ExpectationKind kMinSwingClearanceKind;
constinit const ExpectationKind kMinSwingClearanceKind = {"min_swing_clearance", kKeys, parse, start};

}  // namespace hyperdog::sim
