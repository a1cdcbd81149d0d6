// The host HAL: the firmware's HAL interface over plain buffers and emulated devices, for
// host tests and the twin's firmware-in-the-loop mode. The owner drives it: it sets time,
// pushes link bytes, sets ADC codes and IMU physics, then calls Firmware::tick() and reads
// the PCA9685 model's pulses. Fixed size, no heap, deterministic.
#pragma once

#include <array>
#include <cstdint>

#include "../emulated/emulated_ads7828.hpp"
#include "../emulated/emulated_imu.hpp"
#include "../emulated/emulated_pca9685.hpp"
#include "hyperdog/firmware/angle_sense.hpp"
#include "hyperdog/firmware/hal.hpp"
#include "hyperdog/firmware/servo_output.hpp"

namespace hyperdog::firmware::host {

/// Time set by the owner; cycles() returns what the owner sets (0 by default).
class HostClock final : public Clock {
 public:
  uint64_t now_us() override { return now_us_; }
  uint32_t cycles() override { return cycles_; }
  void set_us(uint64_t t_us) { now_us_ = t_us; }
  void advance_us(uint64_t dt_us) { now_us_ += dt_us; }
  void set_cycles(uint32_t c) { cycles_ = c; }

 private:
  uint64_t now_us_ = 0;
  uint32_t cycles_ = 0;
};

/// One code per servo channel; a channel can be made to time out.
class HostAdc final : public CurrentAdc {
 public:
  HostAdc() { codes_.fill(2048); }
  bool read(int channel, uint16_t& code) override;
  void set_code(int channel, uint16_t code) { codes_[channel] = code; }
  /// Sets a channel's current through the sensor's transfer function.
  void set_current(const CurrentSenseParams& p, int channel, float current_A) {
    codes_[channel] = code_from_current(p, current_A);
  }
  void set_timeout(int channel, bool timeout) { timeout_[channel] = timeout; }
  uint32_t conversions() const { return conversions_; }

 private:
  std::array<uint16_t, kNumServos> codes_{};
  std::array<bool, kNumServos> timeout_{};
  uint32_t conversions_ = 0;
};

/// Receive FIFO filled by the owner (bytes "on the wire"); transmitted bytes are kept.
class HostSerial final : public SerialPort {
 public:
  static constexpr size_t kRxCapacity = 4096;
  static constexpr size_t kTxCapacity = 4096;

  size_t read(uint8_t* buf, size_t max_len) override;
  void write(const uint8_t* data, size_t len) override;
  uint32_t rx_errors() const override { return rx_errors_; }

  /// Bytes arriving from the host side; bytes beyond the FIFO's room are lost (counted).
  void push_rx(const uint8_t* data, size_t len);
  size_t rx_pending() const { return rx_count_; }
  const uint8_t* tx_data() const { return tx_.data(); }
  size_t tx_size() const { return tx_len_; }

 private:
  std::array<uint8_t, kRxCapacity> rx_{};
  size_t rx_head_ = 0, rx_count_ = 0;
  std::array<uint8_t, kTxCapacity> tx_{};
  size_t tx_len_ = 0;
  uint32_t rx_errors_ = 0;
};

/// Records start and refreshes; expired() tells whether a real IWDG would have reset.
class HostWatchdog final : public Watchdog {
 public:
  explicit HostWatchdog(Clock& clock) : clock_(clock) {}
  void start(uint32_t timeout_ms) override;
  void refresh() override;
  bool started() const { return started_; }
  uint32_t timeout_ms() const { return timeout_ms_; }
  uint32_t refreshes() const { return refreshes_; }
  uint64_t last_refresh_us() const { return last_refresh_us_; }
  /// True if, at `now_us`, more than the timeout has passed since the last refresh (or start).
  bool expired(uint64_t now_us) const {
    return started_ && now_us - last_refresh_us_ > static_cast<uint64_t>(timeout_ms_) * 1000;
  }

 private:
  Clock& clock_;
  bool started_ = false;
  uint32_t timeout_ms_ = 0;
  uint32_t refreshes_ = 0;
  uint64_t last_refresh_us_ = 0;
};

/// The whole host board: an I2C bus carrying a PCA9685 at 0x40, (optionally) the GY-91's
/// MPU-9250 at 0x68, AK8963 at 0x0C, BMP280 at 0x76 and (optionally) the two potentiometer
/// ADCs (ADS7828) at 0x48 and 0x49; current ADC, link UART, watchdog, clock.
class HostBoard {
 public:
  /// `with_imu`: attach the IMU board's three chips; `with_angle_adcs`: the potentiometer ADCs.
  explicit HostBoard(bool with_imu = true, float pca_oscillator_Hz = 25.0e6f, bool with_angle_adcs = false);
  HostBoard(const HostBoard&) = delete;
  HostBoard& operator=(const HostBoard&) = delete;

  HostClock clock;
  emulated::EmulatedI2cBus i2c;
  emulated::EmulatedPca9685 pca;
  emulated::EmulatedMpu9250 mpu;
  emulated::EmulatedAk8963 mag;
  emulated::EmulatedBmp280 baro;
  std::array<emulated::EmulatedAds7828, 2> angle_adc;  // servo channels 0..7 at 0x48, 8..11 at 0x49
  HostAdc adc;
  HostSerial link;
  HostWatchdog watchdog{clock};
  Hal hal{i2c, adc, link, watchdog, clock};

  /// Sets servo channel `ch`'s potentiometer to servo-space angle `servo_rad` (through the
  /// wiper's transfer function and the channel's calibration).
  void set_servo_angle(const PotSenseParams& p, const controller::ServoCalibration& cal, int ch, float servo_rad) {
    angle_adc[ch / kAngleAdcInputs].set_code(ch % kAngleAdcInputs, code_from_angle(p, cal, servo_rad));
  }
};

}  // namespace hyperdog::firmware::host
