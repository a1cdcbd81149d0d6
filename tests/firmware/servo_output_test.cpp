// The output stage: calibration guard (non-finite and out-of-range commands never reach a
// PWM register; every count stays inside the channel's calibrated range), current sensing
// and the over-current latch. Oracle: hand computation with the PCA9685 period.
#include "hyperdog/firmware/servo_output.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "hyperdog/firmware/pca9685.hpp"
#include "hyperdog/model/model_params.hpp"

namespace hyperdog::firmware {
namespace {

const float kPeriod_us = pca9685_period_us(25.0e6f, 121);
constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

float us_of(uint16_t counts) {
  return static_cast<float>(counts) * kPeriod_us / 4096.0f;
}

TEST(ServoOutput, CountsRangeIsTheWholeCountsInsideTheCalibration) {
  ServoOutput out;
  out.init(model::controller_params().servo, kPeriod_us);
  for (int ch = 0; ch < kNumServos; ++ch) {
    ASSERT_TRUE(out.channel_enabled(ch));
    // 500 us = 102.46 counts -> 103; 2500 us = 512.30 counts -> 512.
    EXPECT_EQ(out.min_counts(ch), 103);
    EXPECT_EQ(out.max_counts(ch), 512);
    EXPECT_GE(us_of(out.min_counts(ch)), 500.0f);
    EXPECT_LE(us_of(out.max_counts(ch)), 2500.0f);
  }
}

TEST(ServoOutput, CentreAngleGivesTheCentrePulse) {
  ServoOutput out;
  const CalibrationTable table = model::controller_params().servo;
  out.init(table, kPeriod_us);
  for (int ch = 0; ch < kNumServos; ++ch) {
    const uint16_t c = out.counts_for(ch, table[ch].center_rad);
    EXPECT_EQ(c, 307) << ch;  // 1500 us
    EXPECT_NEAR(out.pulse_us(ch), 1500.0f, 1e-3f);
  }
}

TEST(ServoOutput, NonFiniteAndHugeCommandsNeverLeaveTheCalibratedRange) {
  ServoOutput out;
  out.init(model::controller_params().servo, kPeriod_us);
  // Before any good command, a NaN leaves the channel off.
  EXPECT_EQ(out.counts_for(0, kNan), 0);
  EXPECT_EQ(out.counts_for(0, kInf), 0);
  const uint16_t good = out.counts_for(0, 0.3f);
  EXPECT_GT(good, 0);
  // NaN/inf hold the previous pulse; huge values clamp to the ends.
  EXPECT_EQ(out.counts_for(0, kNan), good);
  EXPECT_EQ(out.counts_for(0, -kInf), good);
  EXPECT_EQ(out.counts_for(0, 1e30f), out.max_counts(0));
  EXPECT_EQ(out.counts_for(0, -1e30f), out.min_counts(0));
  EXPECT_EQ(out.rejected(), 4u);
  // Random sweep, including special values, on every channel.
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> angle(-20.0f, 20.0f);
  const float specials[] = {kNan, kInf, -kInf, std::numeric_limits<float>::max(), -0.0f, 1e-40f};
  for (int k = 0; k < 20000; ++k) {
    const int ch = k % kNumServos;
    const float a = (k % 7 == 0) ? specials[(k / 7) % 6] : angle(rng);
    const uint16_t c = out.counts_for(ch, a);
    if (c == 0) continue;
    ASSERT_GE(c, out.min_counts(ch));
    ASSERT_LE(c, out.max_counts(ch));
  }
}

TEST(ServoOutput, TheFirmwareTableIsEnforcedAndBadEntriesDisableTheirChannel) {
  CalibrationTable table = model::controller_params().servo;
  table[3].min_us = 1200.0f;  // a mechanically limited joint: narrower than the controller's
  table[3].max_us = 1800.0f;
  table[4].us_per_rad = kNan;  // a broken entry
  table[5].min_us = 2000.0f;   // min above max
  table[5].max_us = 1000.0f;
  table[6].max_us = 30000.0f;  // longer than the period
  ServoOutput out;
  out.init(table, kPeriod_us);
  EXPECT_TRUE(out.channel_enabled(3));
  EXPECT_GE(us_of(out.counts_for(3, 10.0f)), 1200.0f);
  EXPECT_LE(us_of(out.counts_for(3, 10.0f)), 1800.0f);
  EXPECT_GE(us_of(out.counts_for(3, -10.0f)), 1200.0f);
  for (int ch : {4, 5, 6}) {
    EXPECT_FALSE(out.channel_enabled(ch)) << ch;
    EXPECT_EQ(out.counts_for(ch, 0.0f), 0) << ch;
  }
}

TEST(CurrentSense, TransferFunctionIsBipolarAroundMidScale) {
  const CurrentSenseParams p;  // +-10 A over 12 bits: 4.8828 mA per count
  EXPECT_FLOAT_EQ(current_from_code(p, 2048), 0.0f);
  EXPECT_NEAR(current_from_code(p, 2048 + 512), 2.5f, 1e-6f);
  EXPECT_NEAR(current_from_code(p, 0), -10.0f, 1e-6f);
  EXPECT_EQ(code_from_current(p, 2.5f), 2560);
  EXPECT_EQ(code_from_current(p, 100.0f), 4095);
  EXPECT_EQ(code_from_current(p, -100.0f), 0);
  EXPECT_EQ(code_from_current(p, kNan), 2048);
}

TEST(CurrentLimiter, TripsAfterTheTripTimeAndStaysLatched) {
  const CurrentLimitParams p{2.5f, 100000};
  CurrentLimiter lim;
  std::array<float, kNumServos> i{};
  std::array<bool, kNumServos> valid;
  valid.fill(true);
  uint64_t t = 0;
  // Below the limit: nothing.
  i[4] = 2.4f;
  for (int k = 0; k < 500; ++k, t += 1000) EXPECT_EQ(lim.update(p, i, valid, t), 0);
  // Over for 99 ms, back under: the timer restarts.
  i[4] = -3.0f;  // the magnitude counts
  for (int k = 0; k < 99; ++k, t += 1000) EXPECT_EQ(lim.update(p, i, valid, t), 0);
  i[4] = 1.0f;
  EXPECT_EQ(lim.update(p, i, valid, t), 0);
  t += 1000;
  // Over for the full 100 ms: trips exactly once, on channel 4 only.
  i[4] = 3.0f;
  uint16_t tripped = 0;
  int trip_tick = -1;
  for (int k = 0; k < 200; ++k, t += 1000) {
    const uint16_t now = lim.update(p, i, valid, t);
    if (now && trip_tick < 0) trip_tick = k;
    tripped |= now;
    if (trip_tick >= 0 && k > trip_tick) {
      EXPECT_EQ(now, 0);
    }
  }
  EXPECT_EQ(trip_tick, 100);
  EXPECT_EQ(tripped, 1u << 4);
  // Latched after the current is gone.
  i[4] = 0.0f;
  for (int k = 0; k < 100; ++k, t += 1000) lim.update(p, i, valid, t);
  EXPECT_EQ(lim.latched(), 1u << 4);
}

TEST(CurrentLimiter, InvalidReadingsAreSkippedAndNonFiniteOnesCountAsOver) {
  const CurrentLimitParams p{2.5f, 10000};
  CurrentLimiter lim;
  std::array<float, kNumServos> i{};
  std::array<bool, kNumServos> valid;
  valid.fill(true);
  i[0] = 5.0f;
  valid[0] = false;  // a conversion that timed out
  i[1] = kNan;       // a broken sensor
  for (uint64_t t = 0; t <= 20000; t += 1000) lim.update(p, i, valid, t);
  EXPECT_EQ(lim.latched(), 1u << 1);
}

}  // namespace
}  // namespace hyperdog::firmware
