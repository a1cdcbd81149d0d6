#include "hyperdog/firmware/angle_sense.hpp"

#include <cmath>

namespace hyperdog::firmware {
namespace {

constexpr uint8_t kAdsSingleEnded = 0x80;  // SD = 1
constexpr uint8_t kAdsConverterOn = 0x04;  // PD1 PD0 = 0 1: reference off, A/D on
constexpr int kLegChannels = 3;

float full_scale(const PotSenseParams& p) {
  return static_cast<float>((1 << p.adc_bits) - 1);
}

}  // namespace

uint8_t ads7828_command(int input) {
  // Single-ended channel select C2 C1 C0 = (input & 1), (input >> 1) (datasheet table 2).
  const uint8_t c2 = static_cast<uint8_t>((input & 1) << 6);
  const uint8_t c10 = static_cast<uint8_t>(((input >> 1) & 3) << 4);
  return static_cast<uint8_t>(kAdsSingleEnded | c2 | c10 | kAdsConverterOn);
}

float angle_from_code(const PotSenseParams& p, const controller::ServoCalibration& cal, uint16_t code) {
  const float pulse_us = p.low_us + static_cast<float>(code) / full_scale(p) * (p.high_us - p.low_us);
  return cal.center_rad + cal.direction * (pulse_us - cal.center_us) / cal.us_per_rad;
}

uint16_t code_from_angle(const PotSenseParams& p, const controller::ServoCalibration& cal, float servo_rad) {
  const float pulse_us = cal.center_us + cal.direction * cal.us_per_rad * (servo_rad - cal.center_rad);
  const float c = std::round((pulse_us - p.low_us) / (p.high_us - p.low_us) * full_scale(p));
  if (!(c > 0.0f)) return 0;
  if (c >= full_scale(p)) return static_cast<uint16_t>(full_scale(p));
  return static_cast<uint16_t>(c);
}

bool AngleSense::read_channel(int ch) {
  const uint8_t addr = ch < kAngleAdcInputs ? kAngleAdcAddr0 : kAngleAdcAddr1;
  const uint8_t cmd = ads7828_command(ch % kAngleAdcInputs);
  uint8_t b[2];
  if (bus_.write_read(addr, &cmd, 1, b, sizeof b) != I2cStatus::kOk) return false;
  codes_[ch] = static_cast<uint16_t>(((b[0] & 0x0F) << 8) | b[1]);
  ++conversions_;
  return true;
}

bool AngleSense::init() {
  bool ok = true;
  for (int ch = 0; ch < kNumServos; ++ch) ok = read_channel(ch) && ok;
  present_ = ok;
  return ok;
}

int AngleSense::read_leg(int leg) {
  int failed = 0;
  for (int k = 0; k < kLegChannels; ++k) failed += read_channel(kLegChannels * leg + k) ? 0 : 1;
  return failed;
}

}  // namespace hyperdog::firmware
