// Register model of the PCA9685 (NXP datasheet rev. 4): MODE1 (SLEEP, AI, RESTART), MODE2,
// PRE_SCALE (writable only while sleeping), LEDn_ON/OFF with full-on / full-off bits,
// ALL_LED_* broadcast, register auto-increment. Decodes the registers into the pulse width
// each output produces, so the twin can drive its servo models from real register writes.
#pragma once

#include <array>
#include <cstdint>

#include "hyperdog/firmware/report.hpp"
#include "i2c_device.hpp"

namespace hyperdog::firmware::emulated {

class EmulatedPca9685 final : public I2cDevice {
 public:
  static constexpr int kChannels = 16;

  /// `oscillator_Hz`: the chip's internal oscillator (the model's <pwm oscillator_Hz>).
  explicit EmulatedPca9685(float oscillator_Hz = 25.0e6f) : oscillator_Hz_(oscillator_Hz) { reset(); }

  /// Power-on reset: MODE1 = 0x11 (SLEEP, ALLCALL), MODE2 = 0x04, PRE_SCALE = 0x1E, all LEDn full-off.
  void reset();

  bool on_write(const uint8_t* data, size_t len) override;
  bool on_read(uint8_t* data, size_t len) override;

  /// Raw register file (0x00..0xFF; ALL_LED_* read back as 0 like the chip).
  uint8_t reg(uint8_t addr) const { return regs_[addr]; }
  bool sleeping() const { return regs_[0x00] & 0x10; }
  uint8_t prescale() const { return regs_[0xFE]; }
  /// Real PWM period from PRE_SCALE [us].
  float period_us() const;
  /// Pulse width output `ch` produces [us]: 0 for full-off, a sleeping chip or no pulse;
  /// the whole period for full-on.
  float pulse_us(int ch) const;
  /// OFF - ON counts of an output (0 full-off or sleeping, 4096 full-on).
  int width_counts(int ch) const;
  /// Number of register bytes written since reset (tests: no writes when there should be none).
  uint32_t bytes_written() const { return bytes_written_; }
  /// Register bytes written to LEDn / ALL_LED registers since reset.
  uint32_t led_bytes_written() const { return led_bytes_written_; }

 private:
  void write_byte(uint8_t value);

  float oscillator_Hz_;
  std::array<uint8_t, 256> regs_{};
  uint8_t pointer_ = 0;
  uint32_t bytes_written_ = 0;
  uint32_t led_bytes_written_ = 0;
};

/// Appends "hyperdog-fw: pca_pulse_us <outputs 0..11 in whole us>\n" (the report line that
/// shows what really left the PWM chip).
void format_pca_pulses(const EmulatedPca9685& pca, TextBuffer& out);

}  // namespace hyperdog::firmware::emulated
