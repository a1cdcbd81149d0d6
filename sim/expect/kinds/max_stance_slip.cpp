// `max_stance_slip`: the largest slip of one paw's contact point within one stance phase [m].

#include "sim/expect/kinds/peak.hpp"

namespace hyperdog::sim {
namespace {

class Monitor final : public PeakMonitor {
 public:
  Monitor(const Expectation& e, const RunSetup& run) : PeakMonitor(e, run), slip_m_(run.feet.size(), 0.0) {}

  // Slip of each paw's contact point since its stance phase began (or the window did).
  void observe(const Observation& o) override {
    if (!in_window(o)) return;
    hi_.offer(0.0, o.t_s, -1);
    if (o.initial) return;
    for (size_t i = 0; i < slip_m_.size(); ++i) {
      if (!o.in_stance[i]) {
        slip_m_[i] = 0.0;
        continue;
      }
      slip_m_[i] += o.slip_speed_mps[i] * run_.dt_s;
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
