#include "i2c_device.hpp"

namespace hyperdog::firmware::emulated {

bool EmulatedI2cBus::attach(uint8_t addr7, I2cDevice& dev) {
  for (int i = 0; i < kMaxDevices; ++i) {
    if (dev_[i] != nullptr && addr_[i] != addr7) continue;
    addr_[i] = addr7;
    dev_[i] = &dev;
    return true;
  }
  return false;
}

void EmulatedI2cBus::detach(uint8_t addr7) {
  for (int i = 0; i < kMaxDevices; ++i)
    if (dev_[i] != nullptr && addr_[i] == addr7) dev_[i] = nullptr;
}

I2cDevice* EmulatedI2cBus::find(uint8_t addr7) {
  for (int i = 0; i < kMaxDevices; ++i)
    if (dev_[i] != nullptr && addr_[i] == addr7) return dev_[i];
  return nullptr;
}

bool EmulatedI2cBus::take_fault(I2cStatus& st) {
  if (fault_count_ <= 0) return false;
  --fault_count_;
  st = fault_;
  return true;
}

I2cStatus EmulatedI2cBus::write(uint8_t addr7, const uint8_t* tx, size_t tx_len) {
  ++transactions_;
  I2cStatus st = I2cStatus::kOk;
  if (!take_fault(st)) {
    I2cDevice* d = find(addr7);
    st = (d != nullptr && d->on_write(tx, tx_len)) ? I2cStatus::kOk : I2cStatus::kNack;
  }
  if (st != I2cStatus::kOk) ++failures_;
  return st;
}

I2cStatus EmulatedI2cBus::write_read(uint8_t addr7, const uint8_t* tx, size_t tx_len, uint8_t* rx, size_t rx_len) {
  ++transactions_;
  I2cStatus st = I2cStatus::kOk;
  if (!take_fault(st)) {
    I2cDevice* d = find(addr7);
    st = (d != nullptr && d->on_write(tx, tx_len) && d->on_read(rx, rx_len)) ? I2cStatus::kOk : I2cStatus::kNack;
  }
  if (st != I2cStatus::kOk) ++failures_;
  return st;
}

}  // namespace hyperdog::firmware::emulated
