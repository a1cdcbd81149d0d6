// A test I2C bus: records every transaction (address, bytes written, bytes read) and
// forwards it to an emulated bus, so tests can check both the exact register sequence and
// the device's resulting state.
#pragma once

#include <cstdint>
#include <vector>

#include "emulated/i2c_device.hpp"

namespace hyperdog::firmware::test {

struct Transaction {
  uint8_t addr7 = 0;
  std::vector<uint8_t> tx;
  size_t rx_len = 0;  // 0: a plain write
  I2cStatus status = I2cStatus::kOk;
};

class RecordingBus final : public I2cBus {
 public:
  explicit RecordingBus(emulated::EmulatedI2cBus& inner) : inner_(inner) {}
  I2cStatus write(uint8_t addr7, const uint8_t* tx, size_t tx_len) override {
    const I2cStatus st = inner_.write(addr7, tx, tx_len);
    log.push_back({addr7, std::vector<uint8_t>(tx, tx + tx_len), 0, st});
    return st;
  }
  I2cStatus write_read(uint8_t addr7, const uint8_t* tx, size_t tx_len, uint8_t* rx, size_t rx_len) override {
    const I2cStatus st = inner_.write_read(addr7, tx, tx_len, rx, rx_len);
    log.push_back({addr7, std::vector<uint8_t>(tx, tx + tx_len), rx_len, st});
    return st;
  }
  std::vector<Transaction> log;

 private:
  emulated::EmulatedI2cBus& inner_;
};

}  // namespace hyperdog::firmware::test
