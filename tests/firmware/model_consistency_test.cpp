// The firmware's device constants against the model file's <twin> element: the PCA9685
// timing, the current sensors' transfer function, the servos' rated current and the IMU rate are
// named in the firmware (it cannot parse XML); this test fails if they drift apart.
#include <gtest/gtest.h>

#include "hyperdog/firmware/firmware.hpp"
#include "hyperdog/model/model_params.hpp"
#include "sim/model/twin_spec.hpp"

namespace hyperdog::firmware {
namespace {

TEST(FirmwareModel, DeviceConstantsMatchTheTwinElement) {
  const sim::TwinSpec twin = sim::parse_twin_spec_file(HYPERDOG_MODEL);
  const FirmwareConfig c = default_firmware_config(model::controller_params());
  EXPECT_EQ(twin.pwm.chip, "PCA9685");
  EXPECT_FLOAT_EQ(c.pwm.oscillator_Hz, static_cast<float>(twin.pwm.oscillator_Hz));
  EXPECT_FLOAT_EQ(c.pwm.frequency_Hz, static_cast<float>(twin.pwm.frequency_Hz));
  EXPECT_EQ(kPcaCounts, twin.pwm.resolution_counts);
  EXPECT_FLOAT_EQ(c.current_sense.range_A, static_cast<float>(twin.current_sensor.range_A));
  EXPECT_EQ(c.current_sense.adc_bits, twin.current_sensor.adc_bits);
  for (const sim::ServoSpec& s : twin.servos)
    EXPECT_FLOAT_EQ(c.protection.rated_current_A, static_cast<float>(twin.type_of(s).current_limit_A)) << s.joint;
  EXPECT_NEAR(1.0e6 / (c.controller.control_period_us * c.imu_period_ticks), twin.imu.rate_Hz, 1e-9);
}

TEST(FirmwareModel, CalibrationTableIsTheModelsAndChannelsAreIndices) {
  const sim::TwinSpec twin = sim::parse_twin_spec_file(HYPERDOG_MODEL);
  const FirmwareConfig c = default_firmware_config(model::controller_params());
  ASSERT_EQ(twin.servos.size(), static_cast<size_t>(kNumServos));
  for (int ch = 0; ch < kNumServos; ++ch) {
    const sim::ServoSpec& s = twin.servos[ch];
    EXPECT_EQ(s.channel, ch);
    EXPECT_FLOAT_EQ(c.calibration[ch].center_us, static_cast<float>(s.center_us));
    EXPECT_FLOAT_EQ(c.calibration[ch].min_us, static_cast<float>(s.min_us));
    EXPECT_FLOAT_EQ(c.calibration[ch].max_us, static_cast<float>(s.max_us));
    EXPECT_NEAR(c.calibration[ch].center_rad, s.center_deg * sim::kRadPerDeg, 1e-6);
    EXPECT_NEAR(c.calibration[ch].us_per_rad, s.us_per_deg / sim::kRadPerDeg, 1e-2);
    EXPECT_FLOAT_EQ(c.calibration[ch].direction, static_cast<float>(s.direction));
  }
}

}  // namespace
}  // namespace hyperdog::firmware
