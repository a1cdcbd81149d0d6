#include "hyperdog/firmware/pca9685.hpp"

#include <cmath>

namespace hyperdog::firmware {

uint8_t pca9685_prescale(float oscillator_Hz, float frequency_Hz) {
  const float raw = std::round(oscillator_Hz / (static_cast<float>(kPcaCounts) * frequency_Hz)) - 1.0f;
  if (!(raw >= 3.0f)) return 3;  // also catches NaN
  if (raw > 255.0f) return 255;
  return static_cast<uint8_t>(raw);
}

float pca9685_period_us(float oscillator_Hz, uint8_t prescale) {
  return (static_cast<float>(prescale) + 1.0f) * static_cast<float>(kPcaCounts) / oscillator_Hz * 1.0e6f;
}

uint16_t pca9685_counts_from_us(float pulse_us, float period_us) {
  const float counts = std::round(pulse_us / period_us * static_cast<float>(kPcaCounts));
  if (!(counts >= 1.0f)) return 1;
  if (counts > static_cast<float>(kPcaCounts - 1)) return kPcaCounts - 1;
  return static_cast<uint16_t>(counts);
}

Pca9685::Pca9685(I2cBus& bus, const Pca9685Config& config) : bus_(bus), config_(config) {
  prescale_ = pca9685_prescale(config_.oscillator_Hz, config_.frequency_Hz);
  period_us_ = pca9685_period_us(config_.oscillator_Hz, prescale_);
}

I2cStatus Pca9685::write_reg(uint8_t reg, uint8_t value) {
  const uint8_t tx[2] = {reg, value};
  return bus_.write(config_.addr7, tx, 2);
}

I2cStatus Pca9685::init(uint64_t now_us) {
  initialised_ = false;
  // Sleep (PRE_SCALE is writable only then), auto-increment on, all-call kept.
  I2cStatus st = write_reg(kPcaMode1, kPcaMode1Sleep | kPcaMode1Ai | kPcaMode1AllCall);
  if (st != I2cStatus::kOk) return st;
  if ((st = write_reg(kPcaPrescale, prescale_)) != I2cStatus::kOk) return st;
  // Totem-pole outputs (servo signal lines), outputs change on STOP.
  if ((st = write_reg(kPcaMode2, kPcaMode2OutDrv)) != I2cStatus::kOk) return st;
  // Every channel full-off before the oscillator starts: no pulse leaves the chip yet.
  if ((st = all_off()) != I2cStatus::kOk) return st;
  // Wake: the oscillator needs 500 us before LEDn registers may be written.
  if ((st = write_reg(kPcaMode1, kPcaMode1Ai | kPcaMode1AllCall)) != I2cStatus::kOk) return st;
  // Read back MODE1 and PRE_SCALE: the chip is there and took the set-up.
  uint8_t mode1 = 0, pre = 0;
  const uint8_t reg_mode1 = kPcaMode1, reg_pre = kPcaPrescale;
  if ((st = bus_.write_read(config_.addr7, &reg_mode1, 1, &mode1, 1)) != I2cStatus::kOk) return st;
  if ((st = bus_.write_read(config_.addr7, &reg_pre, 1, &pre, 1)) != I2cStatus::kOk) return st;
  if ((mode1 & (kPcaMode1Sleep | kPcaMode1Ai)) != kPcaMode1Ai || pre != prescale_) return I2cStatus::kBusError;
  initialised_ = true;
  ready_at_us_ = now_us + kPcaOscillatorStart_us;
  return I2cStatus::kOk;
}

I2cStatus Pca9685::write_counts(int first, int count, const uint16_t* counts) {
  if (!initialised_ || first < 0 || count < 1 || first + count > kPcaNumChannels) return I2cStatus::kBusError;
  // One burst: register pointer, then ON_L, ON_H, OFF_L, OFF_H per channel.
  uint8_t tx[1 + 4 * kPcaNumChannels];
  tx[0] = static_cast<uint8_t>(kPcaLed0OnL + 4 * first);
  for (int i = 0; i < count; ++i) {
    const int ch = first + i;
    uint8_t* r = &tx[1 + 4 * i];
    const uint16_t width = counts[i];
    if (width == 0 || width >= kPcaCounts) {
      // Full-off (bit 4 of OFF_H wins over everything else).
      r[0] = 0;
      r[1] = 0;
      r[2] = 0;
      r[3] = kPcaFullBit;
      continue;
    }
    const uint16_t on = static_cast<uint16_t>((ch * config_.phase_step_counts) % kPcaCounts);
    const uint16_t off = static_cast<uint16_t>((on + width) % kPcaCounts);
    r[0] = static_cast<uint8_t>(on & 0xFF);
    r[1] = static_cast<uint8_t>(on >> 8);
    r[2] = static_cast<uint8_t>(off & 0xFF);
    r[3] = static_cast<uint8_t>(off >> 8);
  }
  return bus_.write(config_.addr7, tx, static_cast<size_t>(1 + 4 * count));
}

I2cStatus Pca9685::all_off() {
  return write_reg(kPcaAllLedOffH, kPcaFullBit);
}

}  // namespace hyperdog::firmware
