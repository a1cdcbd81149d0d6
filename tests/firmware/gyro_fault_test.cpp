// The main loop's attitude estimate with a gyro that reads off: an offset within the
// MPU-9250's zero-rate tolerance is learned as a bias (attitude right, the controller finds
// nothing wrong); a failed gyro far beyond it is not (the bias estimate is bounded), the
// estimate tilts away from the accelerometer's gravity and the controller's IMU plausibility
// check, running in the firmware, reports the IMU implausible.
#include <gtest/gtest.h>

#include <cmath>

#include "host/host_hal.hpp"
#include "hyperdog/controller/imu_check.hpp"
#include "hyperdog/firmware/firmware.hpp"
#include "hyperdog/model/model_params.hpp"

namespace hyperdog::firmware {
namespace {

constexpr float kRad = 0.017453292f;

struct Rig {
  Rig() : config(default_firmware_config(model::controller_params())), fw(board.hal, config) {
    board.clock.set_us(1000);
    fw.init();
  }
  // Level and still, the gyro reading `offset_radps` about x, with a little noise so every
  // sample differs (a live chip), for `seconds`.
  void run(float offset_radps, float seconds) {
    const float g = kStandardGravity_mps2;
    const int ticks = static_cast<int>(seconds * 1000.0f);
    for (int k = 0; k < ticks; ++k) {
      const float n = ((k / 2) % 2 ? 1.0f : -1.0f) * 0.01f;
      board.mpu.set_motion({n, 0.0f, g}, {offset_radps + 0.001f * n, 0.0f, 0.0f});
      board.clock.advance_us(1000);
      fw.tick();
    }
  }
  host::HostBoard board;
  FirmwareConfig config;
  Firmware fw;
};

TEST(GyroFault, AnOffsetWithinTheChipsToleranceIsLearnedAsABias) {
  Rig r;
  r.run(3.0f * kRad, 60.0f);
  const controller::Imu& imu = r.fw.input().sensors.imu;
  EXPECT_LT(std::fabs(imu.roll_rad), 0.1f * kRad);
  EXPECT_LT(std::fabs(imu.gyro_radps[0]), 0.05f * kRad);  // the controller gets the corrected rate
  EXPECT_EQ(r.fw.output().imu_faults, 0);
}

TEST(GyroFault, AFailedGyroIsFoundByTheControllersImuCheck) {
  Rig r;
  r.run(0.0f, 2.0f);
  EXPECT_EQ(r.fw.output().imu_faults, 0);
  r.run(30.0f * kRad, 5.0f);
  const controller::Imu& imu = r.fw.input().sensors.imu;
  EXPECT_GT(std::fabs(imu.roll_rad), 10.0f * kRad);
  EXPECT_NE(r.fw.output().imu_faults & (controller::kImuGyroMismatch | controller::kImuAccelMismatch), 0);
  EXPECT_FALSE(r.fw.output().imu_plausible);
}

}  // namespace
}  // namespace hyperdog::firmware
