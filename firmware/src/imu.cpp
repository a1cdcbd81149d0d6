#include "hyperdog/firmware/imu.hpp"

#include <cmath>

namespace hyperdog::firmware {
namespace {

constexpr float kDegToRad = 0.017453292f;

int16_t be16(const uint8_t* p) {
  return static_cast<int16_t>((p[0] << 8) | p[1]);
}
int16_t le16(const uint8_t* p) {
  return static_cast<int16_t>((p[1] << 8) | p[0]);
}
uint16_t le16u(const uint8_t* p) {
  return static_cast<uint16_t>((p[1] << 8) | p[0]);
}

}  // namespace

void bmp280_compensate(const Bmp280Calibration& c, int32_t adc_t, int32_t adc_p, float& temp_C, float& pressure_Pa) {
  // Temperature first: t_fine carries it into the pressure formula.
  const float t = static_cast<float>(adc_t);
  const float a = t / 16384.0f - static_cast<float>(c.t1) / 1024.0f;
  const float b = t / 131072.0f - static_cast<float>(c.t1) / 8192.0f;
  const float t_fine = a * static_cast<float>(c.t2) + b * b * static_cast<float>(c.t3);
  temp_C = t_fine / 5120.0f;
  // Pressure.
  float v1 = t_fine / 2.0f - 64000.0f;
  float v2 = v1 * v1 * static_cast<float>(c.p6) / 32768.0f;
  v2 = v2 + v1 * static_cast<float>(c.p5) * 2.0f;
  v2 = v2 / 4.0f + static_cast<float>(c.p4) * 65536.0f;
  v1 = (static_cast<float>(c.p3) * v1 * v1 / 524288.0f + static_cast<float>(c.p2) * v1) / 524288.0f;
  v1 = (1.0f + v1 / 32768.0f) * static_cast<float>(c.p1);
  if (v1 == 0.0f) {
    pressure_Pa = 0.0f;
    return;
  }
  float p = 1048576.0f - static_cast<float>(adc_p);
  p = (p - v2 / 4096.0f) * 6250.0f / v1;
  v1 = static_cast<float>(c.p9) * p * p / 2147483648.0f;
  v2 = p * static_cast<float>(c.p8) / 32768.0f;
  pressure_Pa = p + (v1 + v2 + static_cast<float>(c.p7)) / 16.0f;
}

bool Imu::write_reg(uint8_t addr, uint8_t reg, uint8_t value) {
  const uint8_t tx[2] = {reg, value};
  return bus_.write(addr, tx, 2) == I2cStatus::kOk;
}

bool Imu::read_regs(uint8_t addr, uint8_t reg, uint8_t* out, size_t n) {
  return bus_.write_read(addr, &reg, 1, out, n) == I2cStatus::kOk;
}

ImuPresence Imu::init() {
  presence_ = {};
  uint8_t id = 0;
  // MPU-9250: identity, PLL clock, +-1000 dps, +-8 g, 92 Hz / 99 Hz low-pass, bypass for the AK8963.
  if (read_regs(kMpuAddr, kMpuWhoAmI, &id, 1) && id == kMpuWhoAmIValue) {
    presence_.mpu = write_reg(kMpuAddr, kMpuPwrMgmt1, 0x01) && write_reg(kMpuAddr, kMpuConfig, 0x02) &&
                    write_reg(kMpuAddr, kMpuSmplrtDiv, 0x00) && write_reg(kMpuAddr, kMpuGyroConfig, 0x10) &&
                    write_reg(kMpuAddr, kMpuAccelConfig, 0x10) && write_reg(kMpuAddr, kMpuAccelConfig2, 0x02) &&
                    write_reg(kMpuAddr, kMpuUserCtrl, 0x00) && write_reg(kMpuAddr, kMpuIntPinCfg, 0x02);
  }
  // AK8963: identity, fuse-ROM sensitivity adjustment, then continuous 100 Hz 16-bit.
  if (presence_.mpu && read_regs(kAkAddr, kAkWia, &id, 1) && id == kAkWiaValue) {
    uint8_t asa[3] = {128, 128, 128};
    const bool ok = write_reg(kAkAddr, kAkCntl1, 0x00) && write_reg(kAkAddr, kAkCntl1, 0x0F) &&
                    read_regs(kAkAddr, 0x10, asa, 3) && write_reg(kAkAddr, kAkCntl1, 0x00) &&
                    write_reg(kAkAddr, kAkCntl1, kAkCntl1Continuous2_16bit);
    for (int i = 0; i < 3; ++i) mag_adjust_[i] = (static_cast<float>(asa[i]) - 128.0f) / 256.0f + 1.0f;
    presence_.mag = ok;
  }
  // BMP280: identity, trimming parameters, normal mode, x2 temperature, x16 pressure, filter 16.
  uint8_t cal[24] = {};
  if (read_regs(kBmpAddr, kBmpChipId, &id, 1) && id == kBmpChipIdValue && read_regs(kBmpAddr, kBmpCalib, cal, 24)) {
    Bmp280Calibration& c = bmp_cal_;
    c.t1 = le16u(&cal[0]);
    c.t2 = le16(&cal[2]);
    c.t3 = le16(&cal[4]);
    c.p1 = le16u(&cal[6]);
    c.p2 = le16(&cal[8]);
    c.p3 = le16(&cal[10]);
    c.p4 = le16(&cal[12]);
    c.p5 = le16(&cal[14]);
    c.p6 = le16(&cal[16]);
    c.p7 = le16(&cal[18]);
    c.p8 = le16(&cal[20]);
    c.p9 = le16(&cal[22]);
    presence_.baro = c.p1 != 0 && write_reg(kBmpAddr, kBmpConfig, 0x10) &&
                     write_reg(kBmpAddr, kBmpCtrlMeas, static_cast<uint8_t>((2 << 5) | (5 << 2) | 3));
  }
  return presence_;
}

bool Imu::read_inertial(ImuSample& s) {
  if (!presence_.mpu) return false;
  uint8_t b[14];
  if (!read_regs(kMpuAddr, kMpuAccelXoutH, b, sizeof b)) return false;
  for (int i = 0; i < 3; ++i) {
    s.accel_mps2[i] = static_cast<float>(be16(&b[2 * i])) / kMpuAccelLsbPerG * kStandardGravity_mps2;
    s.gyro_radps[i] = static_cast<float>(be16(&b[8 + 2 * i])) / kMpuGyroLsbPerDps * kDegToRad;
  }
  return true;
}

bool Imu::read_mag(ImuSample& s) {
  if (!presence_.mag) return false;
  uint8_t b[8];  // ST1, HXL..HZH, ST2
  if (!read_regs(kAkAddr, kAkSt1, b, sizeof b)) return false;
  if (!(b[0] & 0x01) || (b[7] & 0x08)) return false;  // no new data, or magnetic overflow
  // AK8963 axes in MPU-9250 axes: x_mpu = y_ak, y_mpu = x_ak, z_mpu = -z_ak (register map 9.1).
  const float hx = static_cast<float>(le16(&b[1])) * mag_adjust_[0] * kAkUtPerLsb;
  const float hy = static_cast<float>(le16(&b[3])) * mag_adjust_[1] * kAkUtPerLsb;
  const float hz = static_cast<float>(le16(&b[5])) * mag_adjust_[2] * kAkUtPerLsb;
  s.mag_uT = {hy, hx, -hz};
  return true;
}

bool Imu::read_baro(ImuSample& s) {
  if (!presence_.baro) return false;
  uint8_t b[6];
  if (!read_regs(kBmpAddr, kBmpPressMsb, b, sizeof b)) return false;
  const int32_t adc_p = (b[0] << 12) | (b[1] << 4) | (b[2] >> 4);
  const int32_t adc_t = (b[3] << 12) | (b[4] << 4) | (b[5] >> 4);
  bmp280_compensate(bmp_cal_, adc_t, adc_p, s.temp_C, s.pressure_Pa);
  return true;
}

namespace {

constexpr float kPi = 3.14159265f;

// 1 at or below `full`, 0 at or above `zero`, linear between.
float ramp_down(float x, float full, float zero) {
  if (x <= full) return 1.0f;
  if (x >= zero) return 0.0f;
  return (zero - x) / (zero - full);
}

float clamp_abs(float x, float limit) {
  return std::fmax(std::fmin(x, limit), -limit);
}

// Roll and pitch of gravity's direction in a specific-force reading.
void accel_roll_pitch(const std::array<float, 3>& a, float& roll, float& pitch) {
  roll = std::atan2(a[1], a[2]);
  pitch = std::atan2(-a[0], std::sqrt(a[1] * a[1] + a[2] * a[2]));
}

// The per-sample angle blend (AttitudeMode::kComplementary).
void complementary_update(AttitudeFilter& f, const ImuSample& s, float dt_s) {
  float acc_roll = 0, acc_pitch = 0;
  accel_roll_pitch(s.accel_mps2, acc_roll, acc_pitch);
  // Body rates -> Euler rates (ZYX), then blend toward the accelerometer.
  const float sr = std::sin(f.roll_rad), cr = std::cos(f.roll_rad);
  const float cp = std::cos(f.pitch_rad), tp = std::tan(f.pitch_rad);
  const float gx = s.gyro_radps[0], gy = s.gyro_radps[1], gz = s.gyro_radps[2];
  const float roll_rate = gx + (sr * gy + cr * gz) * tp;
  const float pitch_rate = cr * gy - sr * gz;
  const float yaw_rate = std::fabs(cp) > 1e-3f ? (sr * gy + cr * gz) / cp : 0.0f;
  const float k = dt_s / (f.params.tau_s + dt_s);
  const float roll_pred = f.roll_rad + roll_rate * dt_s;
  const float pitch_pred = f.pitch_rad + pitch_rate * dt_s;
  // Blend on the wrapped difference so +-pi does not jump.
  float d_roll = acc_roll - roll_pred;
  if (d_roll > kPi) d_roll -= 2.0f * kPi;
  if (d_roll < -kPi) d_roll += 2.0f * kPi;
  f.roll_rad = roll_pred + k * d_roll;
  f.pitch_rad = pitch_pred + k * (acc_pitch - pitch_pred);
  f.yaw_rad += yaw_rate * dt_s;
  f.rate_radps = s.gyro_radps;
  f.correction_weight = 1.0f;
}

// Euler angles (ZYX) of the quaternion.
void euler_from_quaternion(AttitudeFilter& f) {
  const float w = f.q[0], x = f.q[1], y = f.q[2], z = f.q[3];
  f.roll_rad = std::atan2(2.0f * (w * x + y * z), 1.0f - 2.0f * (x * x + y * y));
  f.pitch_rad = std::asin(std::fmax(std::fmin(2.0f * (w * y - z * x), 1.0f), -1.0f));
  f.yaw_rad = std::atan2(2.0f * (w * z + x * y), 1.0f - 2.0f * (y * y + z * z));
}

// The weighted quaternion filter (AttitudeMode::kGravityWeighted).
void gravity_weighted_update(AttitudeFilter& f, const ImuSample& s, float dt_s) {
  const AttitudeParams& p = f.params;
  const float w = f.q[0], x = f.q[1], y = f.q[2], z = f.q[3];
  // Estimated up direction in the body frame: the third row of R (world <- body).
  const float up[3] = {2.0f * (x * z - w * y), 2.0f * (y * z + w * x), 1.0f - 2.0f * (x * x + y * y)};
  // Correction: (a / g) x up, linear in the accelerometer vector; weighted down away from 1 g
  // and at high body rates (centripetal and tangential accelerations).
  const float ax = s.accel_mps2[0] / kStandardGravity_mps2, ay = s.accel_mps2[1] / kStandardGravity_mps2,
              az = s.accel_mps2[2] / kStandardGravity_mps2;
  const float a_norm = std::sqrt(ax * ax + ay * ay + az * az);
  float rate[3];
  for (int k = 0; k < 3; ++k) rate[k] = s.gyro_radps[k] - f.gyro_bias_radps[k];
  const float rate_norm = std::sqrt(rate[0] * rate[0] + rate[1] * rate[1] + rate[2] * rate[2]);
  const float weight = ramp_down(std::fabs(a_norm - 1.0f), p.accel_full_weight, p.accel_zero_weight) *
                       ramp_down(rate_norm, p.rate_full_weight_radps, p.rate_zero_weight_radps);
  const float e[3] = {weight * (ay * up[2] - az * up[1]), weight * (az * up[0] - ax * up[2]),
                      weight * (ax * up[1] - ay * up[0])};
  // Bias integral (bounded), then the corrected rate that turns the estimate.
  const float kp = p.tau_s > 0.0f ? 1.0f / p.tau_s : 0.0f;
  const bool learn_bias = e[0] * e[0] + e[1] * e[1] + e[2] * e[2] < p.bias_max_error * p.bias_max_error;
  float omega[3];
  for (int k = 0; k < 3; ++k) {
    if (learn_bias)
      f.gyro_bias_radps[k] = clamp_abs(f.gyro_bias_radps[k] - p.bias_gain_per_s2 * e[k] * dt_s, p.max_bias_radps);
    f.rate_radps[k] = s.gyro_radps[k] - f.gyro_bias_radps[k];
    omega[k] = f.rate_radps[k] + kp * e[k];
  }
  // q <- q (x) (1, omega dt / 2), renormalised.
  const float hx = 0.5f * omega[0] * dt_s, hy = 0.5f * omega[1] * dt_s, hz = 0.5f * omega[2] * dt_s;
  float nq[4] = {w - x * hx - y * hy - z * hz, x + w * hx + y * hz - z * hy, y + w * hy + z * hx - x * hz,
                 z + w * hz + x * hy - y * hx};
  const float n = std::sqrt(nq[0] * nq[0] + nq[1] * nq[1] + nq[2] * nq[2] + nq[3] * nq[3]);
  if (n > 0.0f && std::isfinite(n)) {
    for (int k = 0; k < 4; ++k) f.q[k] = nq[k] / n;
  }
  f.correction_weight = weight;
  euler_from_quaternion(f);
}

}  // namespace

void AttitudeFilter::set_attitude(float roll, float pitch, float yaw) {
  // q = qz(yaw) qy(pitch) qx(roll).
  const float cr = std::cos(0.5f * roll), sr = std::sin(0.5f * roll);
  const float cp = std::cos(0.5f * pitch), sp = std::sin(0.5f * pitch);
  const float cy = std::cos(0.5f * yaw), sy = std::sin(0.5f * yaw);
  q = {cy * cp * cr + sy * sp * sr, cy * cp * sr - sy * sp * cr, cy * sp * cr + sy * cp * sr,
       sy * cp * cr - cy * sp * sr};
  roll_rad = roll;
  pitch_rad = pitch;
  yaw_rad = yaw;
}

void AttitudeFilter::update(const ImuSample& s, float dt_s) {
  if (!initialised) {
    float roll = 0, pitch = 0;
    accel_roll_pitch(s.accel_mps2, roll, pitch);
    set_attitude(roll, pitch, 0.0f);
    rate_radps = s.gyro_radps;
    initialised = true;
    return;
  }
  if (params.mode == AttitudeMode::kComplementary) {
    complementary_update(*this, s, dt_s);
  } else {
    gravity_weighted_update(*this, s, dt_s);
  }
}

}  // namespace hyperdog::firmware
