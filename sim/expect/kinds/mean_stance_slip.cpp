// `mean_stance_slip`: the mean slip per step [m]: over the whole stance phases within the
// window (StanceSlip's phases and travel, as max_stance_slip), each begun by a touchdown and
// ended by a lift-off inside it. Phases cut by the window's ends are left out, so the initial
// stand (before the first lift-off) and the stand after the gait stops are not steps. No
// whole phase in the window fails.

#include "sim/expect/kinds/peak.hpp"
#include "sim/expect/stance.hpp"

namespace hyperdog::sim {
namespace {

class Monitor final : public ExpectationMonitor {
 public:
  Monitor(const Expectation& e, const RunSetup& run)
      : ExpectationMonitor(e, run), max_(e.params_as<MaxParams>().max), slips_(run.feet.size(), false) {}

  void observe(const Observation& o) override {
    if (o.initial || !in_window(o)) return;
    for (size_t i = 0; i < o.in_stance.size(); ++i) slips_.offer(i, o.in_stance[i] != 0, o.slip_travel_m[i], o.t_s);
  }
  // The mean can change with every phase until the window closes.
  bool settled(int64_t last_step) const override { return last_step >= to_step_; }
  ExpectationResult result() const override {
    ExpectationResult res = base_result("m");
    res.metric = "mean stance slip";
    const SlipStats& st = slips_.stats();
    const std::string window = window_text();
    if (st.phases == 0) {
      res.value = kNaN;
      res.passed = false;
      res.reason = "mean stance slip: no whole stance phase (touchdown to lift-off)" + window;
      return res;
    }
    res.value = st.mean_m();
    res.passed = res.value <= max_;
    const std::string who = st.max_foot >= 0 && st.max_foot < static_cast<int>(run_.feet.size())
                                ? run_.feet[static_cast<size_t>(st.max_foot)] + " "
                                : "";
    res.reason = "mean stance slip " + with_unit(res.value, "m") + (res.passed ? " <= " : " > ") +
                 with_unit(max_, "m") + " over " + std::to_string(st.phases) + " stance phases (largest " +
                 with_unit(st.max_m, "m") + ", " + who + "lift-off at t = " + fmt_t(st.max_t_s) + " s)" + window;
    return res;
  }

 private:
  double max_ = 0.0;         // the bound [m]
  StanceAccumulator slips_;  // phases under way at the window's start or end are not counted
};

constexpr const char* kKeys[] = {"max_m"};

}  // namespace

extern const ExpectationKind kMeanStanceSlipKind;
constinit const ExpectationKind kMeanStanceSlipKind = {
    "mean_stance_slip", kKeys, [](KindReader& r) { return parse_max(r, "max_m"); },
    [](const Expectation& e, const RunSetup& run, ObservationNeeds& needs) -> std::unique_ptr<ExpectationMonitor> {
      needs.stance = true;
      return std::make_unique<Monitor>(e, run);
    }};

}  // namespace hyperdog::sim
