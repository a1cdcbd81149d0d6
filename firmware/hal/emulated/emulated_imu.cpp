#include "emulated_imu.hpp"

#include <cmath>

namespace hyperdog::firmware::emulated {
namespace {

constexpr float kRadToDeg = 57.29578f;

int16_t saturate16(float v) {
  if (!(v == v)) return 0;
  if (v > 32767.0f) return 32767;
  if (v < -32768.0f) return -32768;
  return static_cast<int16_t>(std::lround(v));
}

void put_be16(uint8_t* p, int16_t v) {
  p[0] = static_cast<uint8_t>((static_cast<uint16_t>(v) >> 8) & 0xFF);
  p[1] = static_cast<uint8_t>(static_cast<uint16_t>(v) & 0xFF);
}

void put_le16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v & 0xFF);
  p[1] = static_cast<uint8_t>(v >> 8);
}

}  // namespace

bool RegisterFile::write(const uint8_t* data, size_t len) {
  if (len == 0) return true;
  pointer = data[0];
  for (size_t i = 1; i < len; ++i) regs[pointer++] = data[i];
  return true;
}

void RegisterFile::read(uint8_t* data, size_t len) {
  for (size_t i = 0; i < len; ++i) data[i] = regs[pointer++];
}

// ---- MPU-9250 ----
EmulatedMpu9250::EmulatedMpu9250() {
  f_.regs[kMpuWhoAmI] = kMpuWhoAmIValue;
  f_.regs[kMpuPwrMgmt1] = 0x01;
}

bool EmulatedMpu9250::on_write(const uint8_t* data, size_t len) {
  if (!f_.write(data, len)) return false;
  f_.regs[kMpuWhoAmI] = kMpuWhoAmIValue;  // read-only
  f_.regs[kMpuPwrMgmt1] &= 0x7F;          // H_RESET self-clears
  return true;
}

bool EmulatedMpu9250::on_read(uint8_t* data, size_t len) {
  encode();
  f_.read(data, len);
  return true;
}

void EmulatedMpu9250::set_motion(const std::array<float, 3>& accel_mps2, const std::array<float, 3>& gyro_radps) {
  accel_mps2_ = accel_mps2;
  gyro_radps_ = gyro_radps;
}

void EmulatedMpu9250::encode() {
  // LSB per unit at the configured full scale: 16384 / 2^AFS per g, the datasheet's table per dps.
  const int afs = (f_.regs[kMpuAccelConfig] >> 3) & 3;
  const int gfs = (f_.regs[kMpuGyroConfig] >> 3) & 3;
  const float lsb_per_g = 16384.0f / static_cast<float>(1 << afs);
  constexpr float kGyroLsbPerDps[4] = {131.0f, 65.5f, 32.8f, 16.4f};  // register map, GYRO_FS_SEL
  const float lsb_per_dps = kGyroLsbPerDps[gfs];
  for (int i = 0; i < 3; ++i) {
    put_be16(&f_.regs[kMpuAccelXoutH + 2 * i], saturate16(accel_mps2_[i] / kStandardGravity_mps2 * lsb_per_g));
    put_be16(&f_.regs[kMpuAccelXoutH + 8 + 2 * i], saturate16(gyro_radps_[i] * kRadToDeg * lsb_per_dps));
  }
}

// ---- AK8963 ----
EmulatedAk8963::EmulatedAk8963() {
  f_.regs[kAkWia] = kAkWiaValue;
  f_.regs[0x10] = f_.regs[0x11] = f_.regs[0x12] = 128;
}

bool EmulatedAk8963::on_write(const uint8_t* data, size_t len) {
  return f_.write(data, len);
}

bool EmulatedAk8963::on_read(uint8_t* data, size_t len) {
  const uint8_t start = f_.pointer;
  f_.read(data, len);
  // Reading through ST2 ends the sample: DRDY clears until the next set_field.
  if (start <= 0x09 && start + len > 0x09) f_.regs[kAkSt1] = 0;
  return true;
}

void EmulatedAk8963::set_field(const std::array<float, 3>& mag_uT) {
  // MPU axes -> AK8963 axes: x_ak = y_mpu, y_ak = x_mpu, z_ak = -z_mpu.
  const float ak[3] = {mag_uT[1], mag_uT[0], -mag_uT[2]};
  for (int i = 0; i < 3; ++i)
    put_le16(&f_.regs[kAkHxl + 2 * i], static_cast<uint16_t>(saturate16(ak[i] / kAkUtPerLsb)));
  f_.regs[kAkSt1] = 0x01;
  f_.regs[0x09] = 0x10;  // ST2: BITM = 16-bit output, no overflow
}

// ---- BMP280 ----
EmulatedBmp280::EmulatedBmp280() {
  cal_ = {27504, 26435, -1000, 36477, -10685, 3024, 2855, 140, -7, 15500, -14600, 6000};
  f_.regs[kBmpChipId] = kBmpChipIdValue;
  const uint16_t words[12] = {cal_.t1,
                              static_cast<uint16_t>(cal_.t2),
                              static_cast<uint16_t>(cal_.t3),
                              cal_.p1,
                              static_cast<uint16_t>(cal_.p2),
                              static_cast<uint16_t>(cal_.p3),
                              static_cast<uint16_t>(cal_.p4),
                              static_cast<uint16_t>(cal_.p5),
                              static_cast<uint16_t>(cal_.p6),
                              static_cast<uint16_t>(cal_.p7),
                              static_cast<uint16_t>(cal_.p8),
                              static_cast<uint16_t>(cal_.p9)};
  for (int i = 0; i < 12; ++i) put_le16(&f_.regs[kBmpCalib + 2 * i], words[i]);
  set_raw(519888, 415148);
}

bool EmulatedBmp280::on_write(const uint8_t* data, size_t len) {
  if (!f_.write(data, len)) return false;
  f_.regs[kBmpChipId] = kBmpChipIdValue;
  return true;
}

bool EmulatedBmp280::on_read(uint8_t* data, size_t len) {
  f_.read(data, len);
  return true;
}

void EmulatedBmp280::set_raw(int32_t adc_t, int32_t adc_p) {
  uint8_t* r = &f_.regs[kBmpPressMsb];
  r[0] = static_cast<uint8_t>((adc_p >> 12) & 0xFF);
  r[1] = static_cast<uint8_t>((adc_p >> 4) & 0xFF);
  r[2] = static_cast<uint8_t>((adc_p & 0x0F) << 4);
  r[3] = static_cast<uint8_t>((adc_t >> 12) & 0xFF);
  r[4] = static_cast<uint8_t>((adc_t >> 4) & 0xFF);
  r[5] = static_cast<uint8_t>((adc_t & 0x0F) << 4);
}

void EmulatedBmp280::set_physical(float temp_C, float pressure_Pa) {
  // Both compensations are monotonic in their raw code: bisect temperature (rising), then
  // pressure (falling in adc_p) at that temperature.
  int32_t lo = 0, hi = (1 << 20) - 1;
  float t = 0, p = 0;
  while (lo < hi) {
    const int32_t mid = (lo + hi) / 2;
    bmp280_compensate(cal_, mid, 0x80000, t, p);
    if (t < temp_C)
      lo = mid + 1;
    else
      hi = mid;
  }
  const int32_t adc_t = lo;
  lo = 0;
  hi = (1 << 20) - 1;
  while (lo < hi) {
    const int32_t mid = (lo + hi) / 2;
    bmp280_compensate(cal_, adc_t, mid, t, p);
    if (p > pressure_Pa)
      lo = mid + 1;
    else
      hi = mid;
  }
  set_raw(adc_t, lo);
}

}  // namespace hyperdog::firmware::emulated
