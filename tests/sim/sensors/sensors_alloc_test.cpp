// Every per-step sensor function allocates nothing (under the allocation guard).

#include <gtest/gtest.h>

#include <cmath>

#include "sim/sensors/imu.hpp"
#include "sim/sensors/servo_feedback.hpp"
#include "tests/common/alloc_guard.hpp"

namespace hyperdog::sim {
namespace {

TEST(SensorsAlloc, StepsAllocateNothing) {
  ImuParams imu;
  imu.steps_per_sample = 2;
  imu.accel_noise_mps2 = 0.02;
  const PotParams pot{0.004, 0.001};
  const CurrentSensorParams current{10, 12, 20.0 / 4096, 0.02};
  ImuState imu_state = imu_initial_state(3);
  SensorNoiseState pot_state = pot_initial_state(3, 0);
  SensorNoiseState current_state = current_sensor_initial_state(3, 0);
  ImuTruth truth;

  double sink = 0;
  hyperdog::test::LimitMalloc guard;
  for (int i = 0; i < 1000; ++i) {
    truth.angular_velocity_body_radps.x() = 0.001 * i;
    sink += imu_step(imu, imu_state, truth).accel_body_mps2.z();
    sink += pot_read(pot, pot_state, 0.01 * i) + current_sensor_read(current, current_state, 1.0);
  }
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace hyperdog::sim
