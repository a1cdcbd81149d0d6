// The last stage before the PWM registers: per-channel calibration table, the guard that
// keeps every written pulse finite and inside its channel's calibrated range, and the
// servo protection (a thermal model per channel: a stalled or jammed servo is de-energised).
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

/// Which servo protection the firmware runs (firmware/README.md, "Servo protection").
enum class ProtectionMode : uint8_t {
  kThermal,       // first-order winding heat model from the rated current (the default)
  kInstantLatch,  // |I| over latch_limit_A for latch_time_us trips: the instantaneous rule
  kOff,           // no current protection (bench studies only)
};

/// Servo protection constants. The thermal ones are assumptions for a 60 kg·cm-class RC
/// servo, stated in firmware/README.md ("Servo protection").
struct ServoProtectionParams {
  ProtectionMode mode = ProtectionMode::kThermal;
  // Thermal model: per channel a heat state h [A^2] with dh/dt = (I^2 - h) / tau (h is the
  // mean of I^2 over about the last tau: the winding's temperature rise in units of the rise
  // per A^2). The channel is cut off when h reaches (service_factor x rated_current_A)^2: a
  // current at the rating never trips, however long it flows.
  float rated_current_A = 2.5f;           // continuous rating (paper III-B)
  float service_factor = 1.15f;           // trip level over the rating (thermal overload relays: 1.05-1.2)
  float thermal_time_constant_s = 30.0f;  // winding heating/cooling time constant tau [s]
  float rearm_fraction = 0.0f;            // in (0, 1): a cut-off channel re-arms once h has cooled
                                          // below rearm_fraction x the trip level; 0: off until reset
  float unreadable_current_A = 10.0f;     // a non-finite reading heats as this current (sensor full scale)
  // Instantaneous latch (kInstantLatch only).
  float latch_limit_A = 2.5f;       // [A]
  uint32_t latch_time_us = 100000;  // every valid reading over latch_limit_A this long trips [us]
};

/// The thermal model's trip level (service_factor x rated_current_A)^2 [A^2].
float thermal_trip_level_A2(const ServoProtectionParams& p);

/// Time [s] the thermal model takes from heat h0_A2 to the cut-off under a constant current
/// `current_A`: tau ln((I^2 - h0) / (I^2 - trip level)); infinite when I^2 is not above it.
float thermal_cutoff_time_s(const ServoProtectionParams& p, float current_A, float h0_A2 = 0.0f);

/// Per-channel servo protection: the thermal model (or the instantaneous latch) on every
/// reading; a channel that trips is cut off (written full-off by the caller) and stays so
/// until reset, or, with rearm_fraction > 0, until its winding has cooled. Fixed size, no heap.
class ServoProtection {
 public:
  /// One set of readings at `now_us`. The thermal model integrates every channel over the
  /// time since the previous call (a timed-out conversion, `valid[ch]` false, heats with the
  /// value the caller kept); the instantaneous latch skips invalid readings. Returns the
  /// channels cut off in this call (bit ch).
  uint16_t update(const ServoProtectionParams& p, const std::array<float, kNumServos>& current_A,
                  const std::array<bool, kNumServos>& valid, uint64_t now_us);
  /// Channels cut off now (bit ch).
  uint16_t cut_off() const { return cut_off_; }
  /// A channel's heat state h [A^2] (thermal mode; 0 otherwise).
  float heat_A2(int ch) const { return heat_A2_[ch]; }

 private:
  std::array<float, kNumServos> heat_A2_{};
  std::array<bool, kNumServos> over_{};
  std::array<uint64_t, kNumServos> over_since_us_{};
  uint64_t last_us_ = 0;
  bool started_ = false;
  uint16_t cut_off_ = 0;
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
