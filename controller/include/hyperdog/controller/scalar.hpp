// Scalar helpers the controller's stages share (float, no state).
#pragma once

#include <algorithm>

namespace hyperdog::controller {

/// `v` limited to [lo, hi].
inline float clampf(float v, float lo, float hi) {
  return std::min(std::max(v, lo), hi);
}

/// The angle `a` [rad] brought into (-pi, pi].
inline float wrap_pi(float a) {
  constexpr float kPi = 3.14159265f;
  while (a > kPi) a -= 2.0f * kPi;
  while (a <= -kPi) a += 2.0f * kPi;
  return a;
}

}  // namespace hyperdog::controller
