// GY-91 driver (MPU-9250 + AK8963 + BMP280) against the emulated chips; the BMP280
// compensation against the datasheet's worked example; the attitude filter against a
// static tilt.
#include "hyperdog/firmware/imu.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "emulated/emulated_imu.hpp"
#include "recording_bus.hpp"

namespace hyperdog::firmware {
namespace {

struct Rig {
  emulated::EmulatedI2cBus bus;
  emulated::EmulatedMpu9250 mpu;
  emulated::EmulatedAk8963 mag;
  emulated::EmulatedBmp280 baro;
  Imu imu{bus};
  Rig() {
    bus.attach(kMpuAddr, mpu);
    bus.attach(kAkAddr, mag);
    bus.attach(kBmpAddr, baro);
  }
};

TEST(Bmp280, CompensationMatchesTheDatasheetExample) {
  // BMP280 datasheet 3.12: these trimming values and raw readings give 25.08 degC, 100653.27 Pa.
  const Bmp280Calibration cal{27504, 26435, -1000, 36477, -10685, 3024, 2855, 140, -7, 15500, -14600, 6000};
  float t = 0, p = 0;
  bmp280_compensate(cal, 519888, 415148, t, p);
  EXPECT_NEAR(t, 25.08f, 0.01f);
  EXPECT_NEAR(p, 100653.27f, 2.0f);
}

TEST(Imu, InitFindsAllThreeChipsAndConfiguresRanges) {
  Rig r;
  const ImuPresence p = r.imu.init();
  EXPECT_TRUE(p.mpu);
  EXPECT_TRUE(p.mag);
  EXPECT_TRUE(p.baro);
  EXPECT_EQ(r.mpu.reg(kMpuGyroConfig), 0x10);        // +-1000 dps
  EXPECT_EQ(r.mpu.reg(kMpuAccelConfig), 0x10);       // +-8 g
  EXPECT_EQ(r.mpu.reg(kMpuIntPinCfg) & 0x02, 0x02);  // bypass to the AK8963
}

TEST(Imu, InertialReadingsDecodeToSiUnits) {
  Rig r;
  ASSERT_TRUE(r.imu.init().mpu);
  r.mpu.set_motion({1.0f, -2.0f, 9.80665f}, {0.5f, -1.0f, 2.0f});
  ImuSample s;
  ASSERT_TRUE(r.imu.read_inertial(s));
  const float accel_lsb = 9.80665f / 4096.0f, gyro_lsb = 0.017453292f / 32.8f;
  EXPECT_NEAR(s.accel_mps2[0], 1.0f, accel_lsb);
  EXPECT_NEAR(s.accel_mps2[1], -2.0f, accel_lsb);
  EXPECT_NEAR(s.accel_mps2[2], 9.80665f, accel_lsb);
  EXPECT_NEAR(s.gyro_radps[0], 0.5f, gyro_lsb);
  EXPECT_NEAR(s.gyro_radps[1], -1.0f, gyro_lsb);
  EXPECT_NEAR(s.gyro_radps[2], 2.0f, gyro_lsb);
}

TEST(Imu, MagnetometerAxesAreMappedIntoTheMpuFrame) {
  Rig r;
  ASSERT_TRUE(r.imu.init().mag);
  r.mag.set_field({20.0f, -5.0f, 40.0f});
  ImuSample s;
  ASSERT_TRUE(r.imu.read_mag(s));
  EXPECT_NEAR(s.mag_uT[0], 20.0f, 0.15f);
  EXPECT_NEAR(s.mag_uT[1], -5.0f, 0.15f);
  EXPECT_NEAR(s.mag_uT[2], 40.0f, 0.15f);
  EXPECT_FALSE(r.imu.read_mag(s));  // the sample was consumed (DRDY cleared by reading ST2)
}

TEST(Imu, BarometerRoundTrip) {
  Rig r;
  ASSERT_TRUE(r.imu.init().baro);
  r.baro.set_physical(21.5f, 95000.0f);
  ImuSample s;
  ASSERT_TRUE(r.imu.read_baro(s));
  EXPECT_NEAR(s.temp_C, 21.5f, 0.01f);
  EXPECT_NEAR(s.pressure_Pa, 95000.0f, 3.0f);
}

TEST(Imu, AbsentBoardIsReportedAndReadsFail) {
  emulated::EmulatedI2cBus bus;
  Imu imu(bus);
  const ImuPresence p = imu.init();
  EXPECT_FALSE(p.mpu || p.mag || p.baro);
  ImuSample s;
  EXPECT_FALSE(imu.read_inertial(s));
  EXPECT_FALSE(imu.read_baro(s));
}

TEST(AttitudeFilter, ConvergesToAStaticTiltAndIntegratesYaw) {
  const float roll = 0.3f, pitch = -0.2f, g = 9.80665f;
  ImuSample s;
  // Specific force of a body at rest with R = Ry(pitch) Rx(roll): R^T (0, 0, g).
  s.accel_mps2 = {-std::sin(pitch) * g, std::sin(roll) * std::cos(pitch) * g, std::cos(roll) * std::cos(pitch) * g};
  AttitudeFilter f;
  f.update(s, 0.0f);
  EXPECT_NEAR(f.roll_rad, roll, 1e-5f);
  EXPECT_NEAR(f.pitch_rad, pitch, 1e-5f);
  // Start away from it: converges (20 tau: the last of it at the bias loop's pace, about
  // 2 tau per e-fold).
  f.set_attitude(0.0f, 0.0f, 0.0f);
  const int samples = static_cast<int>(20.0f * f.params.tau_s / 0.002f);
  for (int k = 0; k < samples; ++k) f.update(s, 0.002f);
  EXPECT_NEAR(f.roll_rad, roll, 1e-3f);
  EXPECT_NEAR(f.pitch_rad, pitch, 1e-3f);
  // Level, turning at 0.5 rad/s for 2 s.
  ImuSample t;
  t.accel_mps2 = {0, 0, g};
  t.gyro_radps = {0, 0, 0.5f};
  AttitudeFilter y;
  y.update(t, 0.0f);
  for (int k = 0; k < 1000; ++k) y.update(t, 0.002f);
  EXPECT_NEAR(y.yaw_rad, 1.0f, 1e-3f);
}

}  // namespace
}  // namespace hyperdog::firmware
