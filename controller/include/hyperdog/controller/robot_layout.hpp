// The HyperDog's layout, the one definition the controller, the firmware and the twin share:
// four legs in the order FR, FL, BR, BL, three servos per leg; servo channel = 3 * leg + k
// (k = 0 hip, 1 upper leg, 2 knee).
#pragma once

namespace hyperdog::controller {

inline constexpr int kNumLegs = 4;
inline constexpr int kJointsPerLeg = 3;                      // servos per leg
inline constexpr int kNumJoints = kNumLegs * kJointsPerLeg;  // servo channels
inline constexpr int kLegFR = 0;
inline constexpr int kLegFL = 1;
inline constexpr int kLegBR = 2;
inline constexpr int kLegBL = 3;
inline constexpr const char* kLegNames[kNumLegs] = {"FR", "FL", "BR", "BL"};

}  // namespace hyperdog::controller
