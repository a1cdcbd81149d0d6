#include "hyperdog/firmware/servo_output.hpp"

#include <cmath>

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

uint16_t CurrentLimiter::update(const CurrentLimitParams& p, const std::array<float, kNumServos>& current_A,
                                const std::array<bool, kNumServos>& valid, uint64_t now_us) {
  uint16_t tripped = 0;
  for (int ch = 0; ch < kNumServos; ++ch) {
    const uint16_t bit = static_cast<uint16_t>(1u << ch);
    if ((latched_ & bit) || !valid[ch]) continue;
    // A non-finite reading counts as over the limit (a broken sensor must not hide a stall).
    const float i = current_A[ch];
    const bool over = !std::isfinite(i) || std::fabs(i) > p.limit_A;
    if (!over) {
      over_[ch] = false;
      continue;
    }
    if (!over_[ch]) {
      over_[ch] = true;
      over_since_us_[ch] = now_us;
    }
    if (now_us - over_since_us_[ch] >= p.trip_time_us) {
      latched_ = static_cast<uint16_t>(latched_ | bit);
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
