// The last stage before the PWM registers: per-channel calibration table, the guard that
// keeps every written pulse finite and inside its channel's calibrated range, and the
// servo current limit (a channel over the limit for too long is de-energised and latched).
#pragma once

#include <array>
#include <cstdint>

#include "hyperdog/controller/params.hpp"

namespace hyperdog::firmware {

inline constexpr int kNumServos = controller::kNumJoints;  // 12 channels, 3 x leg + k

/// Per-channel servo calibration (servo space <-> pulse), index = PCA9685 channel.
using CalibrationTable = std::array<controller::ServoCalibration, kNumServos>;

/// A calibration entry the guard accepts: finite, 0 < min_us < max_us < period, slope != 0.
bool calibration_valid(const controller::ServoCalibration& cal, float period_us);

/// Turns servo angles into PCA9685 counts, channel by channel. Fixed size, no heap.
class ServoOutput {
 public:
  /// `period_us`: the PCA9685's real PWM period. Invalid calibration entries disable their
  /// channel for good (it only ever gets full-off).
  void init(const CalibrationTable& table, float period_us);

  /// Counts for channel `ch` from a servo-space angle: a non-finite angle keeps the
  /// channel's previous pulse (full-off if it never had one) and counts a rejection; the
  /// pulse is clamped to [min_us, max_us] and the counts to the whole counts inside it.
  /// Returns 0 (full-off) for a disabled channel.
  uint16_t counts_for(int ch, float servo_rad);

  /// The counts range a channel may be written with (inclusive), 0..0 if disabled.
  uint16_t min_counts(int ch) const { return min_counts_[ch]; }
  uint16_t max_counts(int ch) const { return max_counts_[ch]; }
  bool channel_enabled(int ch) const { return enabled_[ch]; }
  uint32_t rejected() const { return rejected_; }
  /// Last pulse [us] chosen for a channel (before quantisation), 0 if none yet.
  float pulse_us(int ch) const { return last_pulse_us_[ch]; }

 private:
  CalibrationTable table_{};
  float period_us_ = 0;
  std::array<bool, kNumServos> enabled_{};
  std::array<uint16_t, kNumServos> min_counts_{};
  std::array<uint16_t, kNumServos> max_counts_{};
  std::array<float, kNumServos> last_pulse_us_{};
  uint32_t rejected_ = 0;
};

/// Current-limit constants.
struct CurrentLimitParams {
  float limit_A = 2.5f;            // per-servo current figure (paper III-B: 2.5 A maximum)
  uint32_t trip_time_us = 100000;  // |I| above the limit this long trips the channel
};

/// Per-channel over-current latch. A channel trips when every valid reading for
/// trip_time_us is above the limit; a tripped channel stays latched until reboot.
class CurrentLimiter {
 public:
  /// One set of readings at `now_us`; `valid[ch]` false skips that channel (no reading).
  /// Returns the channels that tripped in this call (bit ch).
  uint16_t update(const CurrentLimitParams& p, const std::array<float, kNumServos>& current_A,
                  const std::array<bool, kNumServos>& valid, uint64_t now_us);
  /// Latched channels (bit ch).
  uint16_t latched() const { return latched_; }

 private:
  std::array<bool, kNumServos> over_{};
  std::array<uint64_t, kNumServos> over_since_us_{};
  uint16_t latched_ = 0;
};

/// Bipolar current sensor on a unipolar ADC: 0 A at mid-scale, one count = 2 range / 2^bits
/// (the twin's <current_sensor range_A adc_bits>).
struct CurrentSenseParams {
  float range_A = 10.0f;  // full scale: -range_A .. +range_A
  int adc_bits = 12;
};

/// ADC code -> current [A].
float current_from_code(const CurrentSenseParams& p, uint16_t code);

/// Current [A] -> ADC code (the inverse, clamped to the codes; for emulated ADCs and tests).
uint16_t code_from_current(const CurrentSenseParams& p, float current_A);

}  // namespace hyperdog::firmware
