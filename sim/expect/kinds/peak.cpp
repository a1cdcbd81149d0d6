// A maximum against an upper bound, with where and when it was reached.

#include "sim/expect/kinds/peak.hpp"

namespace hyperdog::sim {

PeakMonitor::PeakMonitor(const Expectation& e, const RunSetup& run)
    : ExpectationMonitor(e, run), max_(e.params_as<MaxParams>().max) {}

ExpectationResult PeakMonitor::peak_result(const char* metric, const char* unit,
                                           const std::vector<std::string>& where) const {
  ExpectationResult res = base_result(unit);
  const std::string window = window_text();
  res.metric = metric;
  if (hi_.which < 0 && hi_.value <= 0.0) {  // nothing sampled: no servo had a pulse, no paw stood
    res.value = 0.0;
    res.passed = true;
    res.reason = std::string(metric) + ": nothing to measure" + window + " (no servo with a pulse, no paw in stance)";
    return res;
  }
  res.value = hi_.value;
  res.at_s = hi_.t_s;
  res.passed = res.value <= max_;
  const std::string who = hi_.which >= 0 && hi_.which < static_cast<int>(where.size()) ? where[hi_.which] + " " : "";
  res.reason = std::string(metric) + " " + with_unit(res.value, unit) + (res.passed ? " <= " : " > ") +
               with_unit(max_, unit) + " (" + who + "at t = " + fmt_t(hi_.t_s) + " s)" + window;
  return res;
}

std::shared_ptr<const ExpectationParams> parse_max(KindReader& r, const char* key, double limit) {
  return std::make_shared<MaxParams>(r.max(key, limit));
}

}  // namespace hyperdog::sim
