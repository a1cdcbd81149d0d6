// PCA9685 driver against the recorded register sequence and the emulated chip's decoding.
// Oracle: the datasheet's prescale formula and register map, hand-computed counts.
#include "hyperdog/firmware/pca9685.hpp"

#include <gtest/gtest.h>

#include "emulated/emulated_pca9685.hpp"
#include "recording_bus.hpp"

namespace hyperdog::firmware {
namespace {

using Bytes = std::vector<uint8_t>;

struct Rig {
  emulated::EmulatedI2cBus bus;
  emulated::EmulatedPca9685 chip;
  test::RecordingBus rec{bus};
  Pca9685 pca{rec, Pca9685Config{}};
  Rig() { bus.attach(kPca9685DefaultAddr, chip); }
};

TEST(Pca9685, PrescaleAndPeriodFor50HzFromTheDatasheetFormula) {
  // round(25 MHz / (4096 x 50 Hz)) - 1 = round(122.07) - 1 = 121; period = 122 x 4096 / 25 MHz.
  EXPECT_EQ(pca9685_prescale(25.0e6f, 50.0f), 121);
  EXPECT_NEAR(pca9685_period_us(25.0e6f, 121), 19988.48f, 0.01f);
  // The chip's limits: 3 (1526 Hz) .. 255 (24 Hz).
  EXPECT_EQ(pca9685_prescale(25.0e6f, 5000.0f), 3);
  EXPECT_EQ(pca9685_prescale(25.0e6f, 1.0f), 255);
  EXPECT_EQ(pca9685_prescale(25.0e6f, std::numeric_limits<float>::quiet_NaN()), 3);
}

TEST(Pca9685, PulseCountsAreRoundedAndClamped) {
  const float period = pca9685_period_us(25.0e6f, 121);
  EXPECT_EQ(pca9685_counts_from_us(1500.0f, period), 307);  // 307.38
  EXPECT_EQ(pca9685_counts_from_us(500.0f, period), 102);   // 102.46
  EXPECT_EQ(pca9685_counts_from_us(2500.0f, period), 512);  // 512.30
  EXPECT_EQ(pca9685_counts_from_us(0.0f, period), 1);
  EXPECT_EQ(pca9685_counts_from_us(1.0e9f, period), 4095);
}

TEST(Pca9685, InitWritesTheRegisterSequenceAndReadsItBack) {
  Rig r;
  ASSERT_EQ(r.pca.init(1000), I2cStatus::kOk);
  // Sleep + AI + ALLCALL, PRE_SCALE, MODE2 totem pole, ALL_LED_OFF_H full-off, wake.
  const std::vector<Bytes> writes = {{0x00, 0x31}, {0xFE, 121}, {0x01, 0x04}, {0xFD, 0x10}, {0x00, 0x21}};
  ASSERT_EQ(r.rec.log.size(), writes.size() + 2);
  for (size_t i = 0; i < writes.size(); ++i) {
    EXPECT_EQ(r.rec.log[i].addr7, 0x40);
    EXPECT_EQ(r.rec.log[i].tx, writes[i]) << "transaction " << i;
    EXPECT_EQ(r.rec.log[i].rx_len, 0u);
  }
  EXPECT_EQ(r.rec.log[5].tx, Bytes{0x00});
  EXPECT_EQ(r.rec.log[5].rx_len, 1u);
  EXPECT_EQ(r.rec.log[6].tx, Bytes{0xFE});
  // The chip: awake, auto-increment, 50 Hz, every output off.
  EXPECT_FALSE(r.chip.sleeping());
  EXPECT_EQ(r.chip.prescale(), 121);
  for (int ch = 0; ch < 16; ++ch) EXPECT_EQ(r.chip.width_counts(ch), 0);
  // The oscillator gets 500 us before LEDn writes.
  EXPECT_FALSE(r.pca.ready(1499));
  EXPECT_TRUE(r.pca.ready(1500));
}

TEST(Pca9685, ChannelBurstUsesAutoIncrementAndPhaseOffsets) {
  Rig r;
  ASSERT_EQ(r.pca.init(0), I2cStatus::kOk);
  r.rec.log.clear();
  const uint16_t counts[3] = {307, 0, 512};
  ASSERT_EQ(r.pca.write_counts(5, 3, counts), I2cStatus::kOk);
  ASSERT_EQ(r.rec.log.size(), 1u);
  // LED5_ON_L = 0x06 + 4 x 5 = 0x1A; ch5 ON = 5 x 256 = 0x500, OFF = 0x500 + 307 = 0x633;
  // ch6 full-off; ch7 ON = 0x700, OFF = 0x700 + 512 = 0x900.
  const Bytes expect = {0x1A, 0x00, 0x05, 0x33, 0x06, 0x00, 0x00, 0x00, 0x10, 0x00, 0x07, 0x00, 0x09};
  EXPECT_EQ(r.rec.log[0].tx, expect);
  EXPECT_EQ(r.chip.width_counts(5), 307);
  EXPECT_EQ(r.chip.width_counts(6), 0);
  EXPECT_EQ(r.chip.width_counts(7), 512);
  EXPECT_NEAR(r.chip.pulse_us(5), 307 * 19988.48f / 4096, 0.01f);
}

TEST(Pca9685, PulseWrappingTheEndOfThePeriodDecodes) {
  Rig r;
  ASSERT_EQ(r.pca.init(0), I2cStatus::kOk);
  const uint16_t c = 512;
  ASSERT_EQ(r.pca.write_counts(15, 1, &c), I2cStatus::kOk);  // ON 3840, OFF (3840 + 512) % 4096 = 256
  EXPECT_EQ(r.chip.reg(0x06 + 4 * 15 + 2), 0x00);
  EXPECT_EQ(r.chip.reg(0x06 + 4 * 15 + 3), 0x01);
  EXPECT_EQ(r.chip.width_counts(15), 512);
}

TEST(Pca9685, AllOffSilencesEveryChannel) {
  Rig r;
  ASSERT_EQ(r.pca.init(0), I2cStatus::kOk);
  uint16_t counts[16];
  for (uint16_t& c : counts) c = 300;
  ASSERT_EQ(r.pca.write_counts(0, 16, counts), I2cStatus::kOk);
  for (int ch = 0; ch < 16; ++ch) ASSERT_EQ(r.chip.width_counts(ch), 300);
  r.rec.log.clear();
  ASSERT_EQ(r.pca.all_off(), I2cStatus::kOk);
  ASSERT_EQ(r.rec.log.size(), 1u);
  EXPECT_EQ(r.rec.log[0].tx, (Bytes{0xFD, 0x10}));
  for (int ch = 0; ch < 16; ++ch) EXPECT_EQ(r.chip.width_counts(ch), 0) << ch;
}

TEST(Pca9685, MissingChipIsReportedAndNothingIsWritten) {
  emulated::EmulatedI2cBus bus;  // no device
  Pca9685 pca(bus, Pca9685Config{});
  EXPECT_EQ(pca.init(0), I2cStatus::kNack);
  EXPECT_FALSE(pca.initialised());
  EXPECT_FALSE(pca.ready(1000000));
  const uint16_t c = 300;
  EXPECT_NE(pca.write_counts(0, 1, &c), I2cStatus::kOk);
  EXPECT_NE(pca.write_counts(14, 3, &c), I2cStatus::kOk);  // past channel 15: refused
}

TEST(EmulatedPca9685, PrescaleIsIgnoredWhileAwakeAndSleepSilencesOutputs) {
  emulated::EmulatedPca9685 chip;
  const uint8_t wake[] = {0x00, 0x20};
  const uint8_t pre[] = {0xFE, 50};
  chip.on_write(wake, 2);
  chip.on_write(pre, 2);
  EXPECT_EQ(chip.prescale(), 0x1E);                      // reset value kept
  const uint8_t led[] = {0x06, 0x00, 0x00, 0x2C, 0x01};  // ch0 ON 0, OFF 300
  chip.on_write(led, sizeof led);
  EXPECT_EQ(chip.width_counts(0), 300);
  const uint8_t sleep[] = {0x00, 0x30};
  chip.on_write(sleep, 2);
  EXPECT_EQ(chip.width_counts(0), 0);
}

}  // namespace
}  // namespace hyperdog::firmware
