// Tests of sim/actuators/pwm against a hand computation of the PCA9685's timing.

#include "sim/actuators/pwm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "actuator_fixture.hpp"

namespace hyperdog::sim {
namespace {

// Hand computation, 25 MHz oscillator, 50 Hz requested:
//   prescale = round(25e6 / (4096 * 50)) - 1 = round(122.07) - 1 = 121
//   period   = 4096 * (121 + 1) / 25e6 s = 19988.48 us, one count = 19988.48 / 4096 = 4.88 us
//   1500 us  -> 1500 / 4.88 = 307.38 -> 307 counts -> 307 * 4.88 = 1498.16 us
TEST(Pwm, PrescaleAndPeriodMatchTheDatasheetFormula) {
  const PwmParams p = test::rds5160_params().pwm;
  EXPECT_EQ(p.prescale, 121);
  EXPECT_NEAR(p.period_us, 19988.48, 1e-9);
}

TEST(Pwm, CountsFor1500usMatchHandComputation) {
  const PwmParams p = make_pwm_params(25e6, 50, 4096);
  EXPECT_EQ(pwm_counts_from_us(p, 1500.0f), 307);
  EXPECT_NEAR(pwm_us_from_counts(p, 307), 1498.16f, 1e-3f);
  EXPECT_EQ(pwm_counts_from_us(p, 2500.0f), 512);  // 512.30
  EXPECT_EQ(pwm_counts_from_us(p, 500.0f), 102);   // 102.46
  EXPECT_EQ(pwm_counts_from_us(p, 1502.5f), 308);  // 307.889: round to nearest
}

TEST(Pwm, OutOfRangePulsesClampOrGiveNoPulse) {
  const PwmParams p = make_pwm_params(25e6, 50, 4096);
  EXPECT_EQ(pwm_counts_from_us(p, 0.0f), 0);
  EXPECT_EQ(pwm_counts_from_us(p, -10.0f), 0);
  EXPECT_EQ(pwm_counts_from_us(p, std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(pwm_counts_from_us(p, 1e6f), 4095);
}

TEST(Pwm, QuantizationIsIdempotent) {
  const PwmParams p = make_pwm_params(25e6, 50, 4096);
  for (int counts = 1; counts < 600; ++counts) {
    EXPECT_EQ(pwm_counts_from_us(p, pwm_us_from_counts(p, counts)), counts);
  }
}

}  // namespace
}  // namespace hyperdog::sim
