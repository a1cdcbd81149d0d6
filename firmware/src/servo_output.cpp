#include "hyperdog/firmware/servo_output.hpp"

#include <cmath>
#include <limits>

#include "hyperdog/controller/servo_map.hpp"
#include "hyperdog/firmware/pca9685.hpp"

namespace hyperdog::firmware {

bool calibration_valid(const controller::ServoCalibration& c, float period_us) {
  const bool finite = std::isfinite(c.center_us) && std::isfinite(c.us_per_rad) && std::isfinite(c.center_rad) &&
                      std::isfinite(c.direction) && std::isfinite(c.min_us) && std::isfinite(c.max_us);
  return finite && c.min_us > 0.0f && c.min_us < c.max_us && c.max_us < period_us && c.us_per_rad != 0.0f &&
         c.direction != 0.0f;
}

void ServoOutput::init(const CalibrationTable& table, float period_us) {
  table_ = table;
  period_us_ = period_us;
  rejected_ = 0;
  const float counts_per_us = static_cast<float>(kPcaCounts) / period_us;
  for (int ch = 0; ch < kNumServos; ++ch) {
    last_pulse_us_[ch] = 0.0f;
    enabled_[ch] = calibration_valid(table[ch], period_us);
    min_counts_[ch] = max_counts_[ch] = 0;
    if (!enabled_[ch]) continue;
    // Whole counts inside [min_us, max_us]: quantisation never leaves the calibrated range.
    const float lo = std::ceil(table[ch].min_us * counts_per_us);
    const float hi = std::floor(table[ch].max_us * counts_per_us);
    if (lo < 1.0f || hi > static_cast<float>(kPcaCounts - 1) || lo > hi) {
      enabled_[ch] = false;
      continue;
    }
    min_counts_[ch] = static_cast<uint16_t>(lo);
    max_counts_[ch] = static_cast<uint16_t>(hi);
  }
}

uint16_t ServoOutput::counts_for(int ch, float servo_rad) {
  if (ch < 0 || ch >= kNumServos || !enabled_[ch]) return 0;
  float pulse_us = last_pulse_us_[ch];
  if (std::isfinite(servo_rad)) {
    pulse_us = controller::pulse_us_from_servo_angle(table_[ch], servo_rad);
  } else {
    ++rejected_;
  }
  if (!(pulse_us > 0.0f)) return 0;  // never had a good command: stay off
  // Belt and braces: clamp again (the table could differ from the controller's).
  if (pulse_us < table_[ch].min_us) pulse_us = table_[ch].min_us;
  if (pulse_us > table_[ch].max_us) pulse_us = table_[ch].max_us;
  last_pulse_us_[ch] = pulse_us;
  uint16_t counts = pca9685_counts_from_us(pulse_us, period_us_);
  if (counts < min_counts_[ch]) counts = min_counts_[ch];
  if (counts > max_counts_[ch]) counts = max_counts_[ch];
  return counts;
}

float thermal_trip_level_A2(const ServoProtectionParams& p) {
  const float trip_A = p.service_factor * p.rated_current_A;
  return trip_A * trip_A;
}

float thermal_cutoff_time_s(const ServoProtectionParams& p, float current_A, float h0_A2) {
  const float i2 = current_A * current_A, limit = thermal_trip_level_A2(p);
  if (!(i2 > limit)) return std::numeric_limits<float>::infinity();
  if (h0_A2 >= limit) return 0.0f;
  return p.thermal_time_constant_s * std::log((i2 - h0_A2) / (i2 - limit));
}

uint16_t ServoProtection::update(const ServoProtectionParams& p, const std::array<float, kNumServos>& current_A,
                                 const std::array<bool, kNumServos>& valid, uint64_t now_us) {
  // Time since the previous readings; the first call only starts the clock.
  const float dt_s = started_ ? static_cast<float>(now_us - last_us_) * 1e-6f : 0.0f;
  started_ = true;
  last_us_ = now_us;
  if (p.mode == ProtectionMode::kOff) return 0;
  uint16_t tripped = 0;
  const float limit_A2 = thermal_trip_level_A2(p);
  // Explicit Euler on dh/dt = (I^2 - h) / tau; at 1 ms and tau of tens of seconds the step is
  // far inside its stability bound (alpha = 1 would be the jump to I^2).
  float alpha = p.thermal_time_constant_s > 0.0f ? dt_s / p.thermal_time_constant_s : 1.0f;
  if (alpha > 1.0f) alpha = 1.0f;
  for (int ch = 0; ch < kNumServos; ++ch) {
    const uint16_t bit = static_cast<uint16_t>(1u << ch);
    // A non-finite reading counts as a large current (a broken sensor must not hide a stall).
    const float i = std::isfinite(current_A[ch]) ? current_A[ch] : p.unreadable_current_A;
    if (p.mode == ProtectionMode::kThermal) {
      heat_A2_[ch] += alpha * (i * i - heat_A2_[ch]);
      if (!(cut_off_ & bit) && heat_A2_[ch] >= limit_A2) {
        cut_off_ = static_cast<uint16_t>(cut_off_ | bit);
        tripped = static_cast<uint16_t>(tripped | bit);
      } else if ((cut_off_ & bit) && p.rearm_fraction > 0.0f && heat_A2_[ch] < p.rearm_fraction * limit_A2) {
        cut_off_ = static_cast<uint16_t>(cut_off_ & ~bit);
      }
      continue;
    }
    // Instantaneous latch: every valid reading over the limit for latch_time_us.
    if ((cut_off_ & bit) || !valid[ch]) continue;
    if (!(std::fabs(i) > p.latch_limit_A)) {
      over_[ch] = false;
      continue;
    }
    if (!over_[ch]) {
      over_[ch] = true;
      over_since_us_[ch] = now_us;
    }
    if (now_us - over_since_us_[ch] >= p.latch_time_us) {
      cut_off_ = static_cast<uint16_t>(cut_off_ | bit);
      tripped = static_cast<uint16_t>(tripped | bit);
    }
  }
  return tripped;
}

float current_from_code(const CurrentSenseParams& p, uint16_t code) {
  const int half = 1 << (p.adc_bits - 1);
  const float lsb_A = 2.0f * p.range_A / static_cast<float>(1 << p.adc_bits);
  return static_cast<float>(static_cast<int>(code) - half) * lsb_A;
}

uint16_t code_from_current(const CurrentSenseParams& p, float current_A) {
  const int half = 1 << (p.adc_bits - 1);
  const float lsb_A = 2.0f * p.range_A / static_cast<float>(1 << p.adc_bits);
  if (!std::isfinite(current_A)) return static_cast<uint16_t>(half);
  float code = std::round(current_A / lsb_A) + static_cast<float>(half);
  if (code < 0.0f) code = 0.0f;
  if (code > static_cast<float>(2 * half - 1)) code = static_cast<float>(2 * half - 1);
  return static_cast<uint16_t>(code);
}

}  // namespace hyperdog::firmware
