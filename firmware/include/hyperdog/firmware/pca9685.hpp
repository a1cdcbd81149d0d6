// PCA9685 16-channel 12-bit PWM driver on I2C (NXP datasheet, rev. 4): register map,
// 50 Hz servo set-up, per-channel pulse writes and all-off. Pure logic over I2cBus.
#pragma once

#include <array>
#include <cstdint>

#include "hyperdog/firmware/hal.hpp"

namespace hyperdog::firmware {

// ---- Register map and bits (datasheet section 7.3) ----
inline constexpr uint8_t kPca9685DefaultAddr = 0x40;  // A5..A0 strapped low
inline constexpr uint8_t kPcaMode1 = 0x00;
inline constexpr uint8_t kPcaMode2 = 0x01;
inline constexpr uint8_t kPcaLed0OnL = 0x06;  // LEDn_ON_L = 0x06 + 4 n; ON_H, OFF_L, OFF_H follow
inline constexpr uint8_t kPcaAllLedOnL = 0xFA;
inline constexpr uint8_t kPcaAllLedOffH = 0xFD;
inline constexpr uint8_t kPcaPrescale = 0xFE;  // writable only while MODE1.SLEEP = 1
inline constexpr uint8_t kPcaMode1Restart = 0x80;
inline constexpr uint8_t kPcaMode1Ai = 0x20;     // register auto-increment
inline constexpr uint8_t kPcaMode1Sleep = 0x10;  // oscillator off
inline constexpr uint8_t kPcaMode1AllCall = 0x01;
inline constexpr uint8_t kPcaMode2OutDrv = 0x04;  // totem-pole outputs
inline constexpr uint8_t kPcaFullBit = 0x10;      // bit 4 of LEDn_ON_H (full on) / LEDn_OFF_H (full off)
inline constexpr int kPcaNumChannels = 16;
inline constexpr int kPcaCounts = 4096;                  // counts per PWM period
inline constexpr uint32_t kPcaOscillatorStart_us = 500;  // after SLEEP is cleared (datasheet 7.3.1.1)

/// Constant set-up of one PCA9685.
struct Pca9685Config {
  uint8_t addr7 = kPca9685DefaultAddr;
  float oscillator_Hz = 25.0e6f;     // internal oscillator (datasheet: 25 MHz typical)
  float frequency_Hz = 50.0f;        // RC servo frame rate
  uint16_t phase_step_counts = 256;  // ON time of channel c = c x this (spreads current peaks)
};

/// PRE_SCALE for an update rate: round(osc / (4096 x f)) - 1, clamped to the chip's 3..255.
uint8_t pca9685_prescale(float oscillator_Hz, float frequency_Hz);

/// The real PWM period [us] for a prescale: (prescale + 1) x 4096 / osc.
float pca9685_period_us(float oscillator_Hz, uint8_t prescale);

/// Pulse width [us] -> OFF - ON counts: round(pulse / period x 4096), clamped to 1..4095.
/// Callers pass only finite, calibrated pulses (ServoOutput guarantees it).
uint16_t pca9685_counts_from_us(float pulse_us, float period_us);

/// One PCA9685 behind an I2cBus. Holds no I2C state between calls; every write is one
/// transaction and reports the bus status.
class Pca9685 {
 public:
  Pca9685(I2cBus& bus, const Pca9685Config& config);

  /// Set-up: MODE1 = SLEEP|AI|ALLCALL, PRE_SCALE, MODE2 = OUTDRV, all channels full-off,
  /// MODE1 = AI|ALLCALL (wake), then reads MODE1 and PRE_SCALE back. `now_us` starts the
  /// oscillator wait: channel writes before ready(now) are refused.
  I2cStatus init(uint64_t now_us);

  /// True once the oscillator has had 500 us since init.
  bool ready(uint64_t now_us) const { return initialised_ && now_us >= ready_at_us_; }
  bool initialised() const { return initialised_; }

  /// Writes channels first..first+count-1 in one auto-increment burst. counts[i] = 0 means
  /// full-off; otherwise a pulse of counts[i] counts starting at the channel's phase.
  I2cStatus write_counts(int first, int count, const uint16_t* counts);

  /// All 16 channels full-off in one write (ALL_LED_OFF_H).
  I2cStatus all_off();

  uint8_t prescale() const { return prescale_; }
  float period_us() const { return period_us_; }
  const Pca9685Config& config() const { return config_; }

 private:
  I2cStatus write_reg(uint8_t reg, uint8_t value);

  I2cBus& bus_;
  Pca9685Config config_;
  uint8_t prescale_ = 0;
  float period_us_ = 0;  // real period from the prescale [us]
  bool initialised_ = false;
  uint64_t ready_at_us_ = 0;  // oscillator running from here [us]
};

}  // namespace hyperdog::firmware
