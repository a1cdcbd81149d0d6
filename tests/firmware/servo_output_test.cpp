// The output stage: calibration guard (non-finite and out-of-range commands never reach a
// PWM register; every count stays inside the channel's calibrated range), current sensing
// and the servo protection (thermal model, the instantaneous latch). Oracle: hand computation
// with the PCA9685 period; the thermal model's closed form for constant currents.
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

// Runs `seconds` of 1 ms readings with channel `ch` at current(t) (the others at 0 A) and
// returns the time of the first cut-off on that channel [s], or -1.
template <class F>
double first_cutoff_s(ServoProtection& prot, const ServoProtectionParams& p, int ch, double seconds, F current,
                      uint64_t& t_us) {
  std::array<float, kNumServos> i{};
  std::array<bool, kNumServos> valid;
  valid.fill(true);
  const uint64_t start = t_us;
  double cut = -1.0;
  for (uint64_t k = 0; k <= static_cast<uint64_t>(seconds * 1000.0 + 0.5); ++k, t_us += 1000) {
    const double t_s = static_cast<double>(t_us - start) * 1e-6;
    i[ch] = current(t_s);
    const uint16_t now = prot.update(p, i, valid, t_us);
    if (now & ~(1u << ch)) ADD_FAILURE() << "another channel cut off at " << t_s;
    if ((now >> ch & 1) && cut < 0) cut = t_s;
  }
  return cut;
}

TEST(ServoProtection, StallAtTheMotorsStallCurrentIsCutOffAtTheThermalModelsTime) {
  // 5.8 A (the twin's stall current) from cold: h = I^2 (1 - exp(-t / tau)) reaches the trip
  // level (1.15 x 2.5 A)^2 = 8.27 A^2 at tau ln(I^2 / (I^2 - 8.27)) = 30 s x ln(33.64 / 25.37) = 8.46 s.
  const ServoProtectionParams p;
  EXPECT_FLOAT_EQ(thermal_trip_level_A2(p), 2.875f * 2.875f);
  EXPECT_NEAR(thermal_cutoff_time_s(p, 5.8f), 8.459f, 0.002f);
  ServoProtection prot;
  uint64_t t = 0;
  const double cut = first_cutoff_s(
      prot, p, 2, 12.0, [](double) { return 5.8f; }, t);
  EXPECT_NEAR(cut, 8.459, 0.004);
  EXPECT_EQ(prot.cut_off(), 1u << 2);
  // A jam the servo drives at 4 A still stops within a minute ...
  ServoProtection jam;
  t = 0;
  EXPECT_NEAR(first_cutoff_s(
                  jam, p, 7, 60.0, [](double) { return 4.0f; }, t),
              thermal_cutoff_time_s(p, 4.0f), 0.005);
  EXPECT_NEAR(thermal_cutoff_time_s(p, 4.0f), 30.0f * std::log(16.0f / (16.0f - 8.265625f)), 1e-3f);
  // ... while the rated current runs for good.
  ServoProtection rated;
  t = 0;
  EXPECT_LT(first_cutoff_s(
                rated, p, 7, 300.0, [](double) { return 2.5f; }, t),
            0.0);
  EXPECT_TRUE(std::isinf(thermal_cutoff_time_s(p, 2.875f)));
}

// A trot-like knee current: per 0.8 s cycle a 50 ms peak at 7 A (touchdown), 274 ms at 3 A
// (stance on that leg; the twin's front knees stay above 2.5 A up to that long) and 476 ms at
// 1 A: RMS sqrt((0.05 x 49 + 0.274 x 9 + 0.476 x 1) / 0.8) = 2.60 A, a little over the
// rating (the twin's front knees trot at 2.45 A RMS).
float trot_like_A(double t_s) {
  const double phase = std::fmod(t_s, 0.8);
  return phase < 0.05 ? 7.0f : (phase < 0.324 ? 3.0f : 1.0f);
}

TEST(ServoProtection, GaitPeaksNeverTripTheThermalModel) {
  const ServoProtectionParams p;
  ServoProtection prot;
  uint64_t t = 0;
  EXPECT_LT(first_cutoff_s(prot, p, 5, 600.0, trot_like_A, t), 0.0);  // ten minutes
  // Near its mean square after 20 tau: 6.74 A^2, 82 % of the trip level.
  EXPECT_NEAR(prot.heat_A2(5), (0.05 * 49 + 0.274 * 9 + 0.476 * 1) / 0.8, 0.1);
  EXPECT_LT(prot.heat_A2(5), 0.85f * thermal_trip_level_A2(p));
  // The instantaneous 2.5 A / 100 ms latch cuts the same servo off in its first stance.
  ServoProtectionParams latch = p;
  latch.mode = ProtectionMode::kInstantLatch;
  ServoProtection old;
  t = 0;
  const double cut = first_cutoff_s(old, latch, 5, 600.0, trot_like_A, t);
  EXPECT_NEAR(cut, 0.100, 0.002);  // over 2.5 A from t = 0 (the peak, then the stance)
}

TEST(ServoProtection, AWarmServoIsCutOffSoonerThanAColdOne) {
  // Two minutes at 2 A RMS (h -> 4 A^2, 98 % of the way), then a stall at 5.8 A: the model's
  // time from h0 = 4 A^2 is 30 s x ln((33.64 - 4) / (33.64 - 8.27)) = 4.66 s.
  const ServoProtectionParams p;
  ServoProtection prot;
  uint64_t t = 0;
  ASSERT_LT(first_cutoff_s(
                prot, p, 0, 120.0, [](double) { return 2.0f; }, t),
            0.0);
  const float h0 = prot.heat_A2(0);
  EXPECT_NEAR(h0, 4.0f * (1.0f - std::exp(-4.0f)), 0.01f);
  const double cut = first_cutoff_s(
      prot, p, 0, 10.0, [](double) { return 5.8f; }, t);
  EXPECT_NEAR(cut, thermal_cutoff_time_s(p, 5.8f, h0), 0.004);
  EXPECT_LT(cut, 4.8);
}

TEST(ServoProtection, ACutOffChannelStaysOffUntilResetAndCoolsDown) {
  const ServoProtectionParams p;
  ServoProtection prot;
  uint64_t t = 0;
  ASSERT_GT(first_cutoff_s(
                prot, p, 5, 10.0, [](double) { return 5.8f; }, t),
            0.0);
  // De-energised, the servo draws nothing: the heat decays with tau, the channel stays off.
  const float h_cut = prot.heat_A2(5);
  first_cutoff_s(
      prot, p, 5, 60.0, [](double) { return 0.0f; }, t);
  EXPECT_EQ(prot.cut_off(), 1u << 5);
  EXPECT_NEAR(prot.heat_A2(5), h_cut * std::exp(-60.0f / 30.0f), 0.01f);
}

TEST(ServoProtection, WithRearmAChannelComesBackOnceCooled) {
  // rearm_fraction 0.5: back once h < 0.5 x the trip level, tau ln(h_cut / (0.5 x 8.27)) ~ tau ln 2
  // = 20.8 s after the cut-off.
  ServoProtectionParams p;
  p.rearm_fraction = 0.5f;
  ServoProtection prot;
  uint64_t t = 0;
  const double cut = first_cutoff_s(
      prot, p, 3, 10.0, [](double) { return 5.8f; }, t);
  ASSERT_GT(cut, 0.0);
  const float h_cut = prot.heat_A2(3);
  std::array<float, kNumServos> i{};
  std::array<bool, kNumServos> valid;
  valid.fill(true);
  double back_s = -1;
  for (int k = 1; k <= 40000 && back_s < 0; ++k) {
    t += 1000;
    prot.update(p, i, valid, t);
    if (!(prot.cut_off() >> 3 & 1)) back_s = k * 1e-3;
  }
  EXPECT_NEAR(back_s, 30.0 * std::log(h_cut / (0.5 * thermal_trip_level_A2(p))), 0.01);
  // A servo that is still jammed trips again, sooner (it starts warm).
  const double again = first_cutoff_s(
      prot, p, 3, 10.0, [](double) { return 5.8f; }, t);
  EXPECT_GT(again, 0.0);
  EXPECT_LT(again, cut);
}

TEST(ServoProtection, NonFiniteReadingsHeatAsTheSensorsFullScale) {
  // A broken sensor must not hide a stall: NaN heats as 10 A, 30 s x ln(100 / 91.73) = 2.59 s.
  const ServoProtectionParams p;
  ServoProtection prot;
  uint64_t t = 0;
  const double cut = first_cutoff_s(
      prot, p, 1, 4.0, [](double) { return kNan; }, t);
  EXPECT_NEAR(cut, thermal_cutoff_time_s(p, 10.0f), 0.003);
}

TEST(ServoProtection, OffNeverCutsOff) {
  ServoProtectionParams p;
  p.mode = ProtectionMode::kOff;
  ServoProtection prot;
  uint64_t t = 0;
  EXPECT_LT(first_cutoff_s(
                prot, p, 2, 30.0, [](double) { return 5.8f; }, t),
            0.0);
  EXPECT_EQ(prot.cut_off(), 0u);
}

TEST(InstantLatch, TripsAfterTheTripTimeAndStaysLatched) {
  ServoProtectionParams p;
  p.mode = ProtectionMode::kInstantLatch;
  ServoProtection lim;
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
  EXPECT_EQ(lim.cut_off(), 1u << 4);
}

TEST(InstantLatch, InvalidReadingsAreSkippedAndNonFiniteOnesCountAsOver) {
  ServoProtectionParams p;
  p.mode = ProtectionMode::kInstantLatch;
  p.latch_time_us = 10000;
  ServoProtection lim;
  std::array<float, kNumServos> i{};
  std::array<bool, kNumServos> valid;
  valid.fill(true);
  i[0] = 5.0f;
  valid[0] = false;  // a conversion that timed out
  i[1] = kNan;       // a broken sensor
  for (uint64_t t = 0; t <= 20000; t += 1000) lim.update(p, i, valid, t);
  EXPECT_EQ(lim.cut_off(), 1u << 1);
}

}  // namespace
}  // namespace hyperdog::firmware
