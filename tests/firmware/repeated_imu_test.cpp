// The main loop's IMU path: a sample bit-identical to the previous one (a chip that stopped
// converting) does not move the attitude filter, so the controller sees unchanged readings
// and its plausibility check finds the IMU frozen; a live (changing) sample moves it again.
#include <gtest/gtest.h>

#include "host/host_hal.hpp"
#include "hyperdog/controller/imu_check.hpp"
#include "hyperdog/firmware/firmware.hpp"
#include "hyperdog/model/model_params.hpp"

namespace hyperdog::firmware {
namespace {

struct Rig {
  Rig() : config(default_firmware_config(model::controller_params())), fw(board.hal, config) {
    board.clock.set_us(1000);
    fw.init();
  }
  void tick() {
    board.clock.advance_us(1000);
    fw.tick();
  }
  host::HostBoard board;
  FirmwareConfig config;
  Firmware fw;
};

TEST(RepeatedImuSample, HoldsTheFilterAndLetsTheControllerFindAFrozenImu) {
  Rig r;
  // A live IMU: the specific force changes a little every sample (noise), tilted 5 deg in roll.
  const float g = kStandardGravity_mps2;
  const float s5 = 0.0871557f, c5 = 0.9961947f;
  for (int k = 0; k < 400; ++k) {
    const float n = ((k / 2) % 2 ? 1.0f : -1.0f) * 0.01f;  // the firmware samples every 2 ticks
    r.board.mpu.set_motion({n, g * s5, g * c5}, {0.001f * n, 0.0f, 0.002f});
    r.tick();
  }
  EXPECT_EQ(r.fw.status().imu_repeated_samples, 0u);
  EXPECT_NEAR(r.fw.input().sensors.imu.roll_rad, 0.0873f, 0.01f);
  EXPECT_EQ(r.fw.output().imu_faults, 0);
  // Frozen: the same codes from now on (the gyro's z rate non-zero: integrating it would move
  // the yaw every sample).
  r.board.mpu.set_motion({0.0f, g * s5, g * c5}, {0.0f, 0.0f, 0.01f});
  r.tick();
  r.tick();
  const controller::Imu first = r.fw.input().sensors.imu;
  for (int k = 0; k < 300; ++k) r.tick();
  const controller::Imu& now = r.fw.input().sensors.imu;
  EXPECT_GE(r.fw.status().imu_repeated_samples, 140u);
  EXPECT_EQ(now.roll_rad, first.roll_rad);
  EXPECT_EQ(now.pitch_rad, first.pitch_rad);
  EXPECT_EQ(now.yaw_rad, first.yaw_rad);
  EXPECT_TRUE(now.valid);  // still fresh readings: the controller judges them
  EXPECT_NE(r.fw.output().imu_faults & controller::kImuFrozen, 0);
}

}  // namespace
}  // namespace hyperdog::firmware
