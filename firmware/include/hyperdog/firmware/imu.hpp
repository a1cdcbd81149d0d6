// The body IMU: a GY-91 10-DoF board on the I2C bus, i.e. an InvenSense MPU-9250
// (3-axis accelerometer + gyroscope, with the AK8963 3-axis magnetometer inside, reached
// through the MPU-9250's I2C bypass) and a Bosch BMP280 barometer. Register facts from the
// MPU-9250 register map rev. 1.6, the AK8963 datasheet and the BMP280 datasheet rev. 1.19.
// The board is mounted with its x axis forward, y left, z up (the body frame).
#pragma once

#include <array>
#include <cstdint>

#include "hyperdog/firmware/hal.hpp"

namespace hyperdog::firmware {

// ---- MPU-9250 ----
inline constexpr uint8_t kMpuAddr = 0x68;  // AD0 low
inline constexpr uint8_t kMpuWhoAmIValue = 0x71;
inline constexpr uint8_t kMpuSmplrtDiv = 0x19;
inline constexpr uint8_t kMpuConfig = 0x1A;
inline constexpr uint8_t kMpuGyroConfig = 0x1B;
inline constexpr uint8_t kMpuAccelConfig = 0x1C;
inline constexpr uint8_t kMpuAccelConfig2 = 0x1D;
inline constexpr uint8_t kMpuIntPinCfg = 0x37;   // bit 1 BYPASS_EN
inline constexpr uint8_t kMpuAccelXoutH = 0x3B;  // 14 bytes: accel xyz, temp, gyro xyz (big-endian)
inline constexpr uint8_t kMpuUserCtrl = 0x6A;
inline constexpr uint8_t kMpuPwrMgmt1 = 0x6B;  // bit 7 H_RESET, CLKSEL 1 = PLL
inline constexpr uint8_t kMpuWhoAmI = 0x75;
inline constexpr float kMpuAccelLsbPerG = 4096.0f;  // ACCEL_FS_SEL = 2 (+-8 g)
inline constexpr float kMpuGyroLsbPerDps = 32.8f;   // GYRO_FS_SEL = 2 (+-1000 dps)
// ---- AK8963 (inside the MPU-9250, via bypass) ----
inline constexpr uint8_t kAkAddr = 0x0C;
inline constexpr uint8_t kAkWia = 0x00;
inline constexpr uint8_t kAkWiaValue = 0x48;
inline constexpr uint8_t kAkSt1 = 0x02;  // bit 0 DRDY
inline constexpr uint8_t kAkHxl = 0x03;  // HXL..HZH little-endian, then ST2 (read ends the sample)
inline constexpr uint8_t kAkCntl1 = 0x0A;
inline constexpr uint8_t kAkCntl1Continuous2_16bit = 0x16;  // 100 Hz, 16 bit
inline constexpr float kAkUtPerLsb = 0.15f;                 // 16-bit output
// ---- BMP280 ----
inline constexpr uint8_t kBmpAddr = 0x76;  // SDO low (GY-91 default)
inline constexpr uint8_t kBmpChipId = 0xD0;
inline constexpr uint8_t kBmpChipIdValue = 0x58;
inline constexpr uint8_t kBmpCalib = 0x88;  // 24 bytes dig_T1..dig_P9, little-endian
inline constexpr uint8_t kBmpCtrlMeas = 0xF4;
inline constexpr uint8_t kBmpConfig = 0xF5;
inline constexpr uint8_t kBmpPressMsb = 0xF7;  // 6 bytes: press msb lsb xlsb, temp msb lsb xlsb
inline constexpr float kStandardGravity_mps2 = 9.80665f;

/// BMP280 trimming parameters (dig_T1..dig_P9).
struct Bmp280Calibration {
  uint16_t t1 = 0;
  int16_t t2 = 0, t3 = 0;
  uint16_t p1 = 0;
  int16_t p2 = 0, p3 = 0, p4 = 0, p5 = 0, p6 = 0, p7 = 0, p8 = 0, p9 = 0;
};

/// The datasheet's compensation (floating-point form, section 8.1) of raw 20-bit readings:
/// temperature [degC] and pressure [Pa]. Pressure is 0 for a zero dig_P1.
void bmp280_compensate(const Bmp280Calibration& cal, int32_t adc_t, int32_t adc_p, float& temp_C, float& pressure_Pa);

/// One IMU sample in the body frame.
struct ImuSample {
  std::array<float, 3> accel_mps2{};  // specific force
  std::array<float, 3> gyro_radps{};
  std::array<float, 3> mag_uT{};  // last magnetometer reading
  float temp_C = 0;               // BMP280 temperature
  float pressure_Pa = 0;          // BMP280 pressure
};

/// Which chips answered at init.
struct ImuPresence {
  bool mpu = false;
  bool mag = false;
  bool baro = false;
};

/// GY-91 driver: init checks WHO_AM_I / WIA / chip id and configures the chips; reads are
/// single register-burst transactions. A failed read leaves the previous values.
class Imu {
 public:
  explicit Imu(I2cBus& bus) : bus_(bus) {}

  /// Resets and configures the three chips. Returns presence (the MPU-9250 is required for
  /// attitude; magnetometer and barometer are optional).
  ImuPresence init();

  /// Accelerometer + gyroscope (one 14-byte burst).
  bool read_inertial(ImuSample& s);
  /// Magnetometer (if present and a sample is ready).
  bool read_mag(ImuSample& s);
  /// Barometer (if present).
  bool read_baro(ImuSample& s);

  const ImuPresence& presence() const { return presence_; }

 private:
  bool write_reg(uint8_t addr, uint8_t reg, uint8_t value);
  bool read_regs(uint8_t addr, uint8_t reg, uint8_t* out, size_t n);

  I2cBus& bus_;
  ImuPresence presence_{};
  Bmp280Calibration bmp_cal_{};
  std::array<float, 3> mag_adjust_{1.0f, 1.0f, 1.0f};  // AK8963 fuse-ROM sensitivity
};

/// Which attitude estimator the firmware runs.
enum class AttitudeMode : uint8_t {
  kGravityWeighted,  // quaternion filter, accelerometer correction linear in the specific force,
                     // weighted by |a| against g and by the body rate, gyro bias estimated
  kComplementary,    // per-sample blend of roll and pitch toward the accelerometer's angles: the
                     // filter the weighted one replaced (kept for comparison tests)
};

/// The attitude estimator's constants (firmware/README.md, "Attitude estimate").
struct AttitudeParams {
  AttitudeMode mode = AttitudeMode::kGravityWeighted;
  float tau_s = 2.0f;  // accelerometer correction time constant [s] (gain 1 / tau)
  float bias_gain_per_s2 =
      0.0625f;  // gyro bias integral gain [1/s^2] (kGravityWeighted; 1 / (4 tau^2): critically damped)
  float max_bias_radps = 0.0873f;  // bias estimate bound per axis [rad/s] (5 deg/s: the MPU-9250's zero-rate offset)
  float bias_max_error = 0.1f;     // the bias learns only while the correction is below this (sin of ~6 deg):
                                   // a larger one is a transient (start-up, a fall), not a bias
  float accel_full_weight = 2.0f;  // | |a| / g - 1 | up to this: full correction weight (a gait's
                                   // accelerations and touchdowns stay inside: weighting them down
                                   // would bias the mean)
  float accel_zero_weight = 3.0f;  // | |a| / g - 1 | from this: no correction (beyond 4 g: a crash, a
                                   // railed axis)
  float rate_full_weight_radps = 5.0f;   // body rate up to this: full correction weight [rad/s]
  float rate_zero_weight_radps = 10.0f;  // body rate from this: no correction (tumbling) [rad/s]
};

/// The firmware's attitude estimate from the MPU-9250's accelerometer and gyro. Roll and pitch
/// come from the gyro, pulled toward gravity's direction in the accelerometer; yaw integrates
/// the gyro (no magnetic heading). The accelerometer measures gravity plus the body's own
/// acceleration (a trot's is 1-2 m/s^2 at the stride rate): kGravityWeighted corrects with the
/// cross product of the specific force (over g, not normalised) and the estimated up direction,
/// which is linear in the accelerometer vector, so accelerations that average to zero over a
/// stride average out of the estimate instead of biasing it the way a mean of angles is biased;
/// readings far from 1 g and fast rotations correct less, and an integral term learns the
/// gyro's bias (firmware/README.md, "Attitude estimate").
struct AttitudeFilter {
  AttitudeParams params{};
  float roll_rad = 0, pitch_rad = 0, yaw_rad = 0;  // R = Rz(yaw) Ry(pitch) Rx(roll), world <- body
  std::array<float, 4> q{1.0f, 0.0f, 0.0f, 0.0f};  // kGravityWeighted: (w, x, y, z), world <- body
  std::array<float, 3> gyro_bias_radps{};          // kGravityWeighted: bias estimate [rad/s]
  std::array<float, 3> rate_radps{};               // the last sample's gyro minus the bias [rad/s]
  float correction_weight = 0;                     // the last sample's accelerometer weight in [0, 1]
  bool initialised = false;

  /// One update with a sample taken dt_s after the previous one. The first sample sets roll
  /// and pitch from the accelerometer and yaw to 0.
  void update(const ImuSample& s, float dt_s);
  /// Puts the estimate at the given attitude (bias kept).
  void set_attitude(float roll, float pitch, float yaw);
};

}  // namespace hyperdog::firmware
