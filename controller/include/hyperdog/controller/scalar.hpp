// Scalar helpers the controller's stages share (float, no state).
#pragma once

#include <algorithm>

namespace hyperdog::controller {

/// `v` limited to [lo, hi].
inline float clampf(float v, float lo, float hi) {
  return std::min(std::max(v, lo), hi);
}

/// Gain of a first-order low-pass step of `dt_s` with time constant `tau_s` (y += gain (x - y)):
/// dt / tau, at most 1; 1 (no filter) for tau <= 0.
inline float lowpass_gain(float dt_s, float tau_s) {
  return tau_s > 0.0f ? std::min(dt_s / tau_s, 1.0f) : 1.0f;
}

/// The angle `a` [rad] brought into (-pi, pi].
inline float wrap_pi(float a) {
  constexpr float kPi = 3.14159265f;
  while (a > kPi) a -= 2.0f * kPi;
  while (a <= -kPi) a += 2.0f * kPi;
  return a;
}

}  // namespace hyperdog::controller
