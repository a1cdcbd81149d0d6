// Register models of the GY-91 board's chips: MPU-9250 (accel, gyro; WHO_AM_I 0x71), the
// AK8963 magnetometer behind its bypass (WIA 0x48) and the BMP280 barometer (chip id 0x58).
// The twin (or a test) sets physical values; the models encode them the way the chips do at
// the firmware's configured ranges, so the firmware's driver decodes them back.
#pragma once

#include <array>
#include <cstdint>

#include "hyperdog/firmware/imu.hpp"
#include "i2c_device.hpp"

namespace hyperdog::firmware::emulated {

/// A plain byte register file with a pointer that auto-increments (common to all three).
class RegisterFile {
 public:
  bool write(const uint8_t* data, size_t len);
  void read(uint8_t* data, size_t len);
  std::array<uint8_t, 256> regs{};
  uint8_t pointer = 0;
};

/// MPU-9250: full-scale ranges follow GYRO_CONFIG / ACCEL_CONFIG as written by the driver.
class EmulatedMpu9250 final : public I2cDevice {
 public:
  EmulatedMpu9250();
  bool on_write(const uint8_t* data, size_t len) override;
  bool on_read(uint8_t* data, size_t len) override;
  /// Body-frame specific force [m/s^2] and rates [rad/s]; encoded at the configured full
  /// scale when the registers are read.
  void set_motion(const std::array<float, 3>& accel_mps2, const std::array<float, 3>& gyro_radps);
  uint8_t reg(uint8_t r) const { return f_.regs[r]; }

 private:
  void encode();  // sample registers at the full scale configured now

  RegisterFile f_;
  std::array<float, 3> accel_mps2_{0.0f, 0.0f, kStandardGravity_mps2};  // level, at rest
  std::array<float, 3> gyro_radps_{};
};

/// AK8963 in 16-bit mode; ASA fuse ROM = 128 (adjustment 1.0).
class EmulatedAk8963 final : public I2cDevice {
 public:
  EmulatedAk8963();
  bool on_write(const uint8_t* data, size_t len) override;
  bool on_read(uint8_t* data, size_t len) override;
  /// Field in the MPU-9250's axes [uT] (stored in the AK8963's own axes, like the chip).
  void set_field(const std::array<float, 3>& mag_uT);

 private:
  RegisterFile f_;
};

/// BMP280 with a fixed calibration (the datasheet's example trimming values).
class EmulatedBmp280 final : public I2cDevice {
 public:
  EmulatedBmp280();
  bool on_write(const uint8_t* data, size_t len) override;
  bool on_read(uint8_t* data, size_t len) override;
  /// Raw 20-bit readings.
  void set_raw(int32_t adc_t, int32_t adc_p);
  /// Temperature [degC] and pressure [Pa]: the raw codes whose compensation comes closest.
  void set_physical(float temp_C, float pressure_Pa);
  const Bmp280Calibration& calibration() const { return cal_; }

 private:
  RegisterFile f_;
  Bmp280Calibration cal_{};
};

}  // namespace hyperdog::firmware::emulated
