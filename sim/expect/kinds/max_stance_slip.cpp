// `max_stance_slip`: the largest slip of one paw within one stance phase [m]. The phases and
// the per-step travel are StanceSlip's (sim/run/stance_slip.hpp): with the controller drive
// from its touchdown to its lift-off, so a stance split by touchdown bounces is one phase;
// with the hold drives an unbroken run of contact force. A phase under way when the window
// opens counts from the window's start.

#include "sim/expect/kinds/peak.hpp"

namespace hyperdog::sim {
namespace {

class Monitor final : public PeakMonitor {
 public:
  Monitor(const Expectation& e, const RunSetup& run) : PeakMonitor(e, run), slip_m_(run.feet.size(), 0.0) {}

  void observe(const Observation& o) override {
    if (!in_window(o)) return;
    hi_.offer(0.0, o.t_s, -1);
    if (o.initial) return;
    for (size_t i = 0; i < slip_m_.size(); ++i) {
      if (!o.in_stance[i]) {
        slip_m_[i] = 0.0;
        continue;
      }
      slip_m_[i] += o.slip_travel_m[i];
      hi_.offer(slip_m_[i], o.t_s, static_cast<int>(i));
    }
  }
  ExpectationResult result() const override { return peak_result("max stance slip", "m", run_.feet); }

 private:
  std::vector<double> slip_m_;  // per contact link, this stance phase so far [m]
};

constexpr const char* kKeys[] = {"max_m"};

}  // namespace

extern const ExpectationKind kMaxStanceSlipKind;
constinit const ExpectationKind kMaxStanceSlipKind = {
    "max_stance_slip", kKeys, [](KindReader& r) { return parse_max(r, "max_m"); },
    [](const Expectation& e, const RunSetup& run, ObservationNeeds& needs) -> std::unique_ptr<ExpectationMonitor> {
      needs.stance = true;
      return std::make_unique<Monitor>(e, run);
    }};

}  // namespace hyperdog::sim
