// Register model of the TI ADS7828 (8-channel 12-bit I2C ADC): a write sets the command byte
// (channel select, power-down bits); a read returns the selected input's conversion as two
// bytes, four zero bits then the 12-bit code, MSB first. Single-ended inputs only (the
// firmware uses no differential pairs; a differential command NACKs).
#pragma once

#include <array>
#include <cstdint>

#include "i2c_device.hpp"

namespace hyperdog::firmware::emulated {

class EmulatedAds7828 final : public I2cDevice {
 public:
  static constexpr int kInputs = 8;

  bool on_write(const uint8_t* data, size_t len) override;
  bool on_read(uint8_t* data, size_t len) override;
  /// The code input `input` converts to (0..4095; clamped).
  void set_code(int input, uint16_t code) { codes_[input] = code > 4095 ? 4095 : code; }
  uint16_t code(int input) const { return codes_[input]; }
  /// The input the last command selected.
  int selected() const { return selected_; }
  uint32_t conversions() const { return conversions_; }

 private:
  std::array<uint16_t, kInputs> codes_{};
  int selected_ = 0;
  bool have_command_ = false;
  uint32_t conversions_ = 0;
};

}  // namespace hyperdog::firmware::emulated
