// The shared scalar helpers: the first-order low-pass gain (dt / tau, at most 1, no filter for
// tau <= 0), clamping and angle wrapping.
#include "hyperdog/controller/scalar.hpp"

#include <gtest/gtest.h>

namespace hyperdog::controller {
namespace {

TEST(Scalar, LowpassGainIsDtOverTauUpToOne) {
  EXPECT_FLOAT_EQ(lowpass_gain(0.001f, 0.5f), 0.002f);
  EXPECT_FLOAT_EQ(lowpass_gain(0.5f, 0.5f), 1.0f);
  EXPECT_FLOAT_EQ(lowpass_gain(2.0f, 0.5f), 1.0f);  // a step longer than tau reaches the input
}

TEST(Scalar, LowpassGainWithoutATimeConstantPassesTheInput) {
  EXPECT_EQ(lowpass_gain(0.001f, 0.0f), 1.0f);
  EXPECT_EQ(lowpass_gain(0.001f, -1.0f), 1.0f);
}

TEST(Scalar, LowpassStepsConvergeOverTau) {
  // 1 ms steps with tau 0.1 s: after one tau the output is within 1/e of the input (+- a step).
  float y = 0.0f;
  for (int i = 0; i < 100; ++i) y += lowpass_gain(0.001f, 0.1f) * (1.0f - y);
  EXPECT_NEAR(y, 1.0f - 0.3679f, 0.003f);
}

TEST(Scalar, ClampAndWrap) {
  EXPECT_EQ(clampf(2.0f, -1.0f, 1.0f), 1.0f);
  EXPECT_EQ(clampf(-2.0f, -1.0f, 1.0f), -1.0f);
  EXPECT_EQ(clampf(0.25f, -1.0f, 1.0f), 0.25f);
  EXPECT_NEAR(wrap_pi(3.0f * 3.14159265f), 3.14159265f, 1e-5f);
  EXPECT_NEAR(wrap_pi(-1.5f * 3.14159265f), 0.5f * 3.14159265f, 1e-5f);
}

}  // namespace
}  // namespace hyperdog::controller
