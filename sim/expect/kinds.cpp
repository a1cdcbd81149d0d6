// The table of expectation kinds; each row is defined (constant-initialized) with its kind
// in kinds/.

#include "sim/expect/kinds.hpp"

namespace hyperdog::sim {

extern const ExpectationKind kNoFallKind, kDistanceKind, kHeadingChangeKind, kHeightKind, kMaxTiltKind,
    kMaxStanceSlipKind, kMaxTrackingErrorKind, kMaxPawCompressionKind, kMaxServoCurrentKind, kEventKind, kSignalKind,
    kSpeedRatioKind, kHeadingDriftKind, kMeanStanceSlipKind, kMinSwingClearanceKind;

ExpectationKinds expectation_kinds() {
  static constexpr const ExpectationKind* kKinds[] = {
      &kNoFallKind,
      &kDistanceKind,
      &kHeadingChangeKind,
      &kHeightKind,
      &kMaxTiltKind,
      &kMaxStanceSlipKind,
      &kMaxTrackingErrorKind,
      &kMaxPawCompressionKind,
      &kMaxServoCurrentKind,
      &kEventKind,
      &kSignalKind,
      &kSpeedRatioKind,
      &kHeadingDriftKind,
      &kMeanStanceSlipKind,
      &kMinSwingClearanceKind,
  };
  return kKinds;
}

const ExpectationKind* find_expectation_kind(std::string_view name, ExpectationKinds kinds) {
  for (const ExpectationKind* k : kinds)
    if (k->name == name) return k;
  return nullptr;
}

}  // namespace hyperdog::sim
