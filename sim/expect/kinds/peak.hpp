#pragma once
// The kinds whose metric is a maximum against an upper bound (max_tilt, max_stance_slip,
// max_tracking_error, max_paw_compression, max_servo_current): MaxParams, and a monitor that
// keeps the peak with when and where it was reached.

#include <string>
#include <vector>

#include "sim/expect/kind.hpp"

namespace hyperdog::sim {

class PeakMonitor : public ExpectationMonitor {
 public:
  PeakMonitor(const Expectation& e, const RunSetup& run);
  /// A maximum once past its bound stays past it.
  bool settled(int64_t last_step) const override { return last_step >= from_step_; }

 protected:
  /// "METRIC V UNIT <= MAX UNIT (WHERE at t = T s)"; `where` names hi_.which (a channel, paw,
  /// ...). Nothing offered: passed, "nothing to measure".
  ExpectationResult peak_result(const char* metric, const char* unit, const std::vector<std::string>& where) const;

  Peak hi_;
  double max_ = 0.0;  // the bound
};

/// The parameters of a peak kind: an upper bound under `key`, in [0, limit].
std::shared_ptr<const ExpectationParams> parse_max(KindReader& r, const char* key, double limit = 1e300);

}  // namespace hyperdog::sim
