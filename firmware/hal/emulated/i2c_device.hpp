// Emulated I2C devices on an emulated bus: register models of the chips the firmware talks
// to, for the host HAL (tests, the twin's firmware-in-the-loop mode) and for the QEMU build
// (QEMU does not emulate the STM32's I2C). Portable, fixed size, no heap.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "hyperdog/firmware/hal.hpp"

namespace hyperdog::firmware::emulated {

/// A device's side of I2C transactions (7-bit address chosen by the bus).
class I2cDevice {
 public:
  /// A write transaction's bytes (the first is normally the register pointer). false = NACK.
  virtual bool on_write(const uint8_t* data, size_t len) = 0;
  /// A read transaction: fill `len` bytes from the current register pointer. false = NACK.
  virtual bool on_read(uint8_t* data, size_t len) = 0;

 protected:
  ~I2cDevice() = default;
};

/// An I2C bus with up to kMaxDevices devices. Unknown addresses NACK. A fault can be
/// injected for the next transactions (tests of the drivers' error paths).
class EmulatedI2cBus final : public I2cBus {
 public:
  static constexpr int kMaxDevices = 8;

  /// Attaches `dev` at `addr7` (replaces a device already there). false if full.
  bool attach(uint8_t addr7, I2cDevice& dev);
  /// Detaches the device at `addr7` (it NACKs from now on, like an unplugged board).
  void detach(uint8_t addr7);
  /// The next `count` transactions fail with `status` (no device sees them).
  void inject_fault(I2cStatus status, int count = 1) {
    fault_ = status;
    fault_count_ = count;
  }

  I2cStatus write(uint8_t addr7, const uint8_t* tx, size_t tx_len) override;
  I2cStatus write_read(uint8_t addr7, const uint8_t* tx, size_t tx_len, uint8_t* rx, size_t rx_len) override;

  uint32_t transactions() const { return transactions_; }
  uint32_t failures() const { return failures_; }

 private:
  I2cDevice* find(uint8_t addr7);
  bool take_fault(I2cStatus& st);

  std::array<uint8_t, kMaxDevices> addr_{};
  std::array<I2cDevice*, kMaxDevices> dev_{};
  I2cStatus fault_ = I2cStatus::kOk;
  int fault_count_ = 0;
  uint32_t transactions_ = 0;
  uint32_t failures_ = 0;
};

}  // namespace hyperdog::firmware::emulated
