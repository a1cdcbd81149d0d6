#include "host_hal.hpp"

#include "hyperdog/firmware/imu.hpp"
#include "hyperdog/firmware/pca9685.hpp"

namespace hyperdog::firmware::host {

bool HostAdc::read(int channel, uint16_t& code) {
  if (channel < 0 || channel >= kNumServos || timeout_[channel]) return false;
  ++conversions_;
  code = codes_[channel];
  return true;
}

size_t HostSerial::read(uint8_t* buf, size_t max_len) {
  size_t n = 0;
  while (n < max_len && rx_count_ > 0) {
    buf[n++] = rx_[rx_head_];
    rx_head_ = (rx_head_ + 1) % kRxCapacity;
    --rx_count_;
  }
  return n;
}

void HostSerial::write(const uint8_t* data, size_t len) {
  for (size_t i = 0; i < len && tx_len_ < kTxCapacity; ++i) tx_[tx_len_++] = data[i];
}

void HostSerial::push_rx(const uint8_t* data, size_t len) {
  for (size_t i = 0; i < len; ++i) {
    if (rx_count_ == kRxCapacity) {
      ++rx_errors_;
      continue;
    }
    rx_[(rx_head_ + rx_count_) % kRxCapacity] = data[i];
    ++rx_count_;
  }
}

void HostWatchdog::start(uint32_t timeout_ms) {
  started_ = true;
  timeout_ms_ = timeout_ms;
  last_refresh_us_ = clock_.now_us();
}

void HostWatchdog::refresh() {
  ++refreshes_;
  last_refresh_us_ = clock_.now_us();
}

HostBoard::HostBoard(bool with_imu, float pca_oscillator_Hz, bool with_angle_adcs) : pca(pca_oscillator_Hz) {
  i2c.attach(kPca9685DefaultAddr, pca);
  if (with_imu) {
    i2c.attach(kMpuAddr, mpu);
    i2c.attach(kAkAddr, mag);
    i2c.attach(kBmpAddr, baro);
  }
  if (with_angle_adcs) {
    i2c.attach(kAngleAdcAddr0, angle_adc[0]);
    i2c.attach(kAngleAdcAddr1, angle_adc[1]);
  }
}

}  // namespace hyperdog::firmware::host
