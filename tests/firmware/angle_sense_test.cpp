// Servo angle feedback: the ADS7828 command bytes against the datasheet's table, the wiper
// transfer against a hand computation, the emulated ADC's register protocol, and the main
// loop reading the potentiometers (measured angles in, the last command without the ADCs).
#include "hyperdog/firmware/angle_sense.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "host/host_hal.hpp"
#include "hyperdog/firmware/firmware.hpp"
#include "hyperdog/model/model_params.hpp"

namespace hyperdog::firmware {
namespace {

TEST(AngleSense, CommandBytesFollowTheDatasheetTable) {
  // ADS7828 table 2, single-ended: SD C2 C1 C0 for CH0..CH7, PD1 PD0 = 0 1.
  const uint8_t expected[8] = {0x84, 0xC4, 0x94, 0xD4, 0xA4, 0xE4, 0xB4, 0xF4};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(ads7828_command(i), expected[i]) << "input " << i;
}

TEST(AngleSense, TransferMatchesAHandComputation) {
  controller::ServoCalibration cal;
  cal.center_us = 1500.0f;
  cal.us_per_rad = 600.0f;
  cal.center_rad = 0.5f;
  cal.direction = -1.0f;
  const PotSenseParams p;  // 500..2500 us over 12 bits
  // 0.7 rad: pulse 1500 - 600 x 0.2 = 1380 us; code (1380 - 500) / 2000 x 4095 = 1801.8 -> 1802.
  EXPECT_EQ(code_from_angle(p, cal, 0.7f), 1802);
  // Back: 500 + 1802 / 4095 x 2000 = 1380.098 us -> 0.5 - (1380.098 - 1500) / 600 = 0.69984 rad.
  EXPECT_NEAR(angle_from_code(p, cal, 1802), 0.69984f, 1e-5f);
  // Outside the travel: the codes' ends.
  EXPECT_EQ(code_from_angle(p, cal, 10.0f), 0);
  EXPECT_EQ(code_from_angle(p, cal, -10.0f), 4095);
  // Round trip within half a code (2000 / 4095 / 2 us) everywhere inside the travel.
  for (float a = -1.0f; a <= 2.0f; a += 0.01f)
    EXPECT_NEAR(angle_from_code(p, cal, code_from_angle(p, cal, a)), a, 1000.0f / 4095.0f / 600.0f + 1e-5f);
}

TEST(AngleSense, DriverReadsTheEmulatedChips) {
  host::HostBoard board(false, 25.0e6f, true);
  for (int ch = 0; ch < kNumServos; ++ch) board.angle_adc[ch / 8].set_code(ch % 8, static_cast<uint16_t>(100 * ch + 7));
  AngleSense sense(board.i2c);
  ASSERT_TRUE(sense.init());
  for (int ch = 0; ch < kNumServos; ++ch) EXPECT_EQ(sense.code(ch), 100 * ch + 7) << "channel " << ch;
  // One leg per call; the others keep their codes.
  board.angle_adc[1].set_code(1, 4000);  // channel 9: leg 3 (BL) hip
  board.angle_adc[0].set_code(0, 1);     // channel 0: leg 0
  EXPECT_EQ(sense.read_leg(3), 0);
  EXPECT_EQ(sense.code(9), 4000);
  EXPECT_EQ(sense.code(0), 7);
  // A chip that stops answering: failed conversions counted, the last codes kept.
  board.i2c.detach(kAngleAdcAddr1);
  EXPECT_EQ(sense.read_leg(3), 3);
  EXPECT_EQ(sense.code(9), 4000);
}

TEST(AngleSense, AbsentChipsLeaveTheSenseUnused) {
  host::HostBoard board(false, 25.0e6f, false);
  AngleSense sense(board.i2c);
  EXPECT_FALSE(sense.init());
  EXPECT_FALSE(sense.present());
}

TEST(AngleSense, EmulatedChipRejectsDifferentialCommands) {
  emulated::EmulatedAds7828 adc;
  uint8_t b[2];
  EXPECT_FALSE(adc.on_read(b, 2));  // no command yet
  const uint8_t diff = 0x04;        // SD = 0
  EXPECT_FALSE(adc.on_write(&diff, 1));
  adc.set_code(5, 0xABC);
  const uint8_t cmd = ads7828_command(5);
  ASSERT_TRUE(adc.on_write(&cmd, 1));
  ASSERT_TRUE(adc.on_read(b, 2));
  EXPECT_EQ(b[0], 0x0A);
  EXPECT_EQ(b[1], 0xBC);
}

// The main loop with the potentiometer ADCs: the controller's angle feedback is what the
// wipers say (within one code), refreshed one leg per free PWM slot; without them, the command.
TEST(AngleSense, FirmwareFeedsTheControllerMeasuredAngles) {
  for (bool with_adcs : {true, false}) {
    host::HostBoard board(true, 25.0e6f, with_adcs);
    const FirmwareConfig config = default_firmware_config(model::controller_params());
    Firmware fw(board.hal, config);
    const float offset_rad = 0.2f;  // every servo 0.2 rad away from its command
    for (int ch = 0; ch < kNumServos; ++ch)
      board.set_servo_angle(config.pot_sense, config.calibration[ch], ch, offset_rad);
    board.clock.set_us(1000);
    fw.init();
    EXPECT_EQ(fw.status().angle_sense, with_adcs);
    for (int k = 0; k < 40; ++k) {
      board.clock.advance_us(1000);
      fw.tick();
    }
    const controller::ControllerParams& cp = config.controller;
    for (int ch = 0; ch < kNumServos; ++ch) {
      const float lsb_rad = 2000.0f / 4095.0f / cp.servo[ch].us_per_rad;
      if (with_adcs)
        EXPECT_NEAR(fw.input().sensors.servo_angle_rad[ch], offset_rad, lsb_rad) << "channel " << ch;
      else
        EXPECT_EQ(fw.input().sensors.servo_angle_rad[ch], fw.output().servo_angle_rad[ch]) << "channel " << ch;
    }
    // A changed wiper shows up within one PWM frame (20 ticks), not before its leg's slot.
    if (!with_adcs) continue;
    board.set_servo_angle(config.pot_sense, config.calibration[4], 4, -0.3f);  // FL upper: leg 1
    const uint32_t slot = fw.status().ticks % config.pwm_refresh_ticks;
    int seen_after = -1;
    for (int k = 0; k < 20 && seen_after < 0; ++k) {
      board.clock.advance_us(1000);
      fw.tick();
      if (std::fabs(fw.input().sensors.servo_angle_rad[4] + 0.3f) < 0.01f) seen_after = k;
    }
    ASSERT_GE(seen_after, 0);
    const uint32_t read_slot = (slot + static_cast<uint32_t>(seen_after)) % config.pwm_refresh_ticks;
    EXPECT_GE(read_slot, 4u);
    EXPECT_EQ(read_slot % 4, 1u);
  }
}

// Each leg's reading is dated with the tick its ADC conversions ran in (the controller's leg
// odometry extrapolates readings held since): over one PWM frame each leg's date moves on in
// its own slots only, four ticks apart; without the ADCs the dates stay 0 (this step's commands).
TEST(AngleSense, FirmwareDatesEachLegsReading) {
  for (bool with_adcs : {true, false}) {
    host::HostBoard board(true, 25.0e6f, with_adcs);
    const FirmwareConfig config = default_firmware_config(model::controller_params());
    Firmware fw(board.hal, config);
    board.clock.set_us(1000);
    fw.init();
    for (int k = 0; k < 40; ++k) {
      board.clock.advance_us(1000);
      fw.tick();
    }
    std::array<int, controller::kNumLegs> updates{};
    for (int k = 0; k < static_cast<int>(config.pwm_refresh_ticks); ++k) {
      const auto before = fw.input().sensors.angle_read_us;
      board.clock.advance_us(1000);
      fw.tick();
      const auto& after = fw.input().sensors.angle_read_us;
      int moved = 0;
      for (int leg = 0; leg < controller::kNumLegs; ++leg) {
        if (!with_adcs) {
          EXPECT_EQ(after[leg], 0u) << "leg " << leg;
          continue;
        }
        EXPECT_LE(after[leg], board.clock.now_us()) << "leg " << leg;
        EXPECT_LE(board.clock.now_us() - after[leg], 8000u) << "leg " << leg << ": read every 4 ms, 8 across the burst";
        if (after[leg] != before[leg]) {
          EXPECT_EQ(after[leg], board.clock.now_us()) << "leg " << leg << ": dated with its tick";
          ++updates[leg];
          ++moved;
        }
      }
      EXPECT_LE(moved, 1) << "one leg per tick";
    }
    for (int leg = 0; leg < controller::kNumLegs; ++leg)
      EXPECT_EQ(updates[leg], with_adcs ? 4 : 0) << "leg " << leg << ": four slots a frame";
  }
}

}  // namespace
}  // namespace hyperdog::firmware
