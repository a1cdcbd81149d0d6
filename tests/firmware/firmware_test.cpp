// The main loop on the host HAL, tick by tick, as the twin will drive it: boot with the
// outputs off until the first valid frame, link silence (lost, corrupt, replayed frames)
// feeding the controller's failsafes, watchdog refresh, over-current de-energising and
// latching, and every PWM register write inside the calibrated range.
#include "hyperdog/firmware/firmware.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "host/host_hal.hpp"
#include "hyperdog/model/model_params.hpp"

namespace hyperdog::firmware {
namespace {

using controller::FailsafeState;

struct Rig {
  explicit Rig(bool with_imu = true, FirmwareConfig c = default_firmware_config(model::controller_params()))
      : board(with_imu), config(c), fw(board.hal, config) {
    board.clock.set_us(1000);
    fw.init();
  }

  // Queues one frame (as bytes on the wire).
  void send(const controller::Gamepad& pad) {
    GamepadFrame f;
    f.sequence = seq++;
    f.pad = pad;
    uint8_t bytes[kFrameLen];
    encode_gamepad_frame(f, bytes);
    board.link.push_rx(bytes, kFrameLen);
  }
  void send_garbage_frame() {
    GamepadFrame f;
    f.sequence = seq++;
    uint8_t bytes[kFrameLen];
    encode_gamepad_frame(f, bytes);
    bytes[10] ^= 0x40;  // corrupt: CRC mismatch
    board.link.push_rx(bytes, kFrameLen);
  }
  // One tick 1 ms after the previous one.
  void tick() {
    board.clock.advance_us(1000);
    fw.tick();
    check_pwm_registers();
  }
  // `ms` ticks with a frame of `pad` every 20 ms (50 Hz) when `link`.
  void run(int ms, bool link = true) {
    for (int k = 0; k < ms; ++k) {
      if (link && k % 20 == 0) send(pad);
      tick();
    }
  }
  // Invariant after every tick: every output is off or inside its channel's calibrated range.
  void check_pwm_registers() {
    const float period = board.pca.period_us();
    for (int ch = 0; ch < 16; ++ch) {
      const int w = board.pca.width_counts(ch);
      if (w == 0) continue;
      ASSERT_LT(ch, kNumServos) << "unused channel driven";
      ASSERT_GE(w, fw.servo_output().min_counts(ch)) << ch;
      ASSERT_LE(w, fw.servo_output().max_counts(ch)) << ch;
      const float us = static_cast<float>(w) * period / 4096.0f;
      ASSERT_GE(us, config.calibration[ch].min_us) << ch;
      ASSERT_LE(us, config.calibration[ch].max_us) << ch;
    }
  }
  bool all_outputs_off() const {
    for (int ch = 0; ch < 16; ++ch)
      if (board.pca.width_counts(ch) != 0) return false;
    return true;
  }

  host::HostBoard board;
  FirmwareConfig config;
  Firmware fw;
  controller::Gamepad pad{};
  uint16_t seq = 1;
};

TEST(Firmware, InitSetsUpEveryDeviceWithOutputsOff) {
  Rig r;
  const FirmwareStatus& s = r.fw.status();
  EXPECT_TRUE(s.pca_ok);
  EXPECT_TRUE(s.imu.mpu && s.imu.mag && s.imu.baro);
  EXPECT_EQ(r.board.pca.prescale(), 121);
  EXPECT_TRUE(r.all_outputs_off());
  EXPECT_TRUE(r.board.watchdog.started());
  EXPECT_EQ(r.board.watchdog.timeout_ms(), 50u);
}

TEST(Firmware, OutputsStayOffUntilTheFirstValidFrame) {
  Rig r;
  // Silence, garbage and corrupt frames: nothing is energised.
  r.run(300, false);
  const uint8_t junk[] = {0xA5, 0x5A, 0x01, 0x12, 0x00, 0xA5, 0xFF, 0x13};
  r.board.link.push_rx(junk, sizeof junk);
  for (int k = 0; k < 10; ++k) {
    r.send_garbage_frame();
    r.run(20, false);
  }
  EXPECT_TRUE(r.all_outputs_off());
  EXPECT_FALSE(r.fw.status().armed);
  EXPECT_FALSE(r.fw.status().outputs_on);
  EXPECT_EQ(r.fw.status().link.frames_ok, 0u);
  EXPECT_GE(r.fw.status().link.crc_errors, 10u);
  // The first valid frame arms the outputs: within one 20 ms refresh all 12 carry pulses.
  r.send(r.pad);
  r.run(21, false);
  EXPECT_TRUE(r.fw.status().armed);
  EXPECT_TRUE(r.fw.status().outputs_on);
  for (int ch = 0; ch < kNumServos; ++ch) {
    EXPECT_GT(r.board.pca.width_counts(ch), 0) << ch;
    // The pulse on the wire is the controller's, to within one count.
    const float expect_us = r.fw.output().pulse_us[ch];
    EXPECT_NEAR(r.board.pca.pulse_us(ch), expect_us, r.board.pca.period_us() / 4096.0f) << ch;
  }
  for (int ch = kNumServos; ch < 16; ++ch) EXPECT_EQ(r.board.pca.width_counts(ch), 0);
}

TEST(Firmware, WatchdogIsRefreshedEveryTickAndWouldFireWhenTheLoopStops) {
  Rig r;
  r.run(500);
  EXPECT_EQ(r.board.watchdog.refreshes(), 500u);
  EXPECT_EQ(r.board.watchdog.last_refresh_us(), r.board.clock.now_us());
  EXPECT_FALSE(r.board.watchdog.expired(r.board.clock.now_us() + 50000));
  // The loop hangs: 51 ms later a real IWDG resets the MCU.
  EXPECT_TRUE(r.board.watchdog.expired(r.board.clock.now_us() + 51000));
}

TEST(Firmware, CorruptAndReplayedFramesCountAsSilenceForTheFailsafes) {
  Rig r;
  r.pad.buttons[controller::kButtonStart] = 1;
  r.run(100);
  r.pad.buttons[controller::kButtonStart] = 0;
  r.run(400);
  ASSERT_TRUE(r.fw.output().active);
  ASSERT_EQ(r.fw.output().failsafe, FailsafeState::kNormal);
  // From now on only corrupt frames and replays of an old frame arrive at 50 Hz.
  GamepadFrame old;
  old.sequence = 1;
  uint8_t replay[kFrameLen];
  encode_gamepad_frame(old, replay);
  for (int k = 0; k < 2600; ++k) {
    if (k % 20 == 0) r.send_garbage_frame();
    if (k % 20 == 10) r.board.link.push_rx(replay, kFrameLen);
    r.tick();
    if (k == 450) {
      EXPECT_EQ(r.fw.output().failsafe, FailsafeState::kNormal);
    }
    if (k == 550) {
      EXPECT_EQ(r.fw.output().failsafe, FailsafeState::kLinkHold);
    }
  }
  EXPECT_EQ(r.fw.output().failsafe, FailsafeState::kLinkLost);
  EXPECT_FALSE(r.fw.output().active);
  EXPECT_GT(r.fw.status().link.replayed, 100u);
  EXPECT_GT(r.fw.status().link.crc_errors, 100u);
  // A valid frame brings the link back.
  r.run(40);
  EXPECT_EQ(r.fw.output().failsafe, FailsafeState::kNormal);
}

TEST(Firmware, AStallDeenergisesThatChannelAtOnceAfterTheThermalModelsTime) {
  Rig r;
  r.run(100);
  ASSERT_TRUE(r.fw.status().outputs_on);
  ASSERT_GT(r.board.pca.width_counts(4), 0);
  // Channel 4 (FL upper) stalls at 5.8 A (through the ADC's 4.9 mA steps): cut off after the
  // thermal model's 8.46 s from cold (servo_output.hpp).
  const float stall_A = current_from_code(r.config.current_sense, code_from_current(r.config.current_sense, 5.8f));
  r.board.adc.set_current(r.config.current_sense, 4, 5.8f);
  int trip_ms = -1;
  for (int k = 0; k < 12000 && trip_ms < 0; ++k) {
    r.run(1);
    if (r.fw.status().current_faults) trip_ms = k;
  }
  EXPECT_NEAR(trip_ms, 1000.0 * thermal_cutoff_time_s(r.config.protection, stall_A), 3.0);
  EXPECT_GE(r.fw.status().servo_heat_A2[4], thermal_trip_level_A2(r.config.protection));
  EXPECT_EQ(r.fw.status().current_faults, 1u << 4);
  EXPECT_EQ(r.board.pca.width_counts(4), 0);  // the same tick, not at the next refresh
  // The current falls (servo limp); the channel stays off, the others keep running.
  r.board.adc.set_current(r.config.current_sense, 4, 0.0f);
  r.run(500);
  EXPECT_EQ(r.board.pca.width_counts(4), 0);
  EXPECT_EQ(r.fw.status().current_faults, 1u << 4);
  for (int ch = 0; ch < kNumServos; ++ch)
    if (ch != 4) {
      EXPECT_GT(r.board.pca.width_counts(ch), 0) << ch;
    }
}

TEST(Firmware, GaitLikeCurrentPeaksDoNotTrip) {
  // A minute of 0.8 s cycles with 300 ms at 3.5 A and 500 ms at 1 A (RMS 2.28 A): every
  // stance would have tripped a 2.5 A / 100 ms latch; the thermal model stays below its level.
  Rig r;
  r.run(100);
  for (int k = 0; k < 75; ++k) {
    r.board.adc.set_current(r.config.current_sense, 7, 3.5f);
    r.run(300);
    r.board.adc.set_current(r.config.current_sense, 7, 1.0f);
    r.run(500);
  }
  EXPECT_EQ(r.fw.status().current_faults, 0);
  EXPECT_GT(r.fw.status().servo_heat_A2[7], 4.0f);
  EXPECT_LT(r.fw.status().servo_heat_A2[7], thermal_trip_level_A2(r.config.protection));
}

TEST(Firmware, TheInstantLatchModeTripsOnTheSamePeaks) {
  FirmwareConfig c = default_firmware_config(model::controller_params());
  c.protection.mode = ProtectionMode::kInstantLatch;
  Rig r(true, c);
  r.run(100);
  r.board.adc.set_current(r.config.current_sense, 7, 3.5f);
  r.run(300);
  EXPECT_EQ(r.fw.status().current_faults, 1u << 7);
}

TEST(Firmware, RandomDrivingKeepsEveryPwmWriteInsideANarrowedCalibration) {
  // Narrow some channels in the firmware's table: the firmware, not the controller, enforces it.
  FirmwareConfig c = default_firmware_config(model::controller_params());
  c.calibration[1].min_us = 1100.0f;
  c.calibration[1].max_us = 1300.0f;
  c.calibration[8].min_us = 1400.0f;
  c.calibration[8].max_us = 1600.0f;
  Rig r(true, c);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> axis(-1.0f, 1.0f);
  r.pad.buttons[controller::kButtonStart] = 1;
  r.run(40);
  r.pad.buttons[controller::kButtonStart] = 0;
  for (int k = 0; k < 8000; ++k) {  // 8 s: random sticks, gait buttons and walk toggles
    if (k % 20 == 0) {
      for (float& a : r.pad.axes) a = axis(rng);
      for (int b : {controller::kButtonA, controller::kButtonB, controller::kButtonX, controller::kButtonY,
                    controller::kButtonBack, controller::kButtonLB})
        r.pad.buttons[b] = (rng() % 10 == 0);
      r.send(r.pad);
    }
    r.tick();  // check_pwm_registers() asserts the range after every tick
    if (HasFatalFailure()) return;
  }
  EXPECT_TRUE(r.fw.status().outputs_on);
  EXPECT_EQ(r.fw.status().i2c_errors, 0u);
}

TEST(Firmware, I2cFaultsAreCountedAndTheLoopKeepsRunning) {
  Rig r;
  r.run(100);
  const uint32_t before = r.fw.status().i2c_errors;
  r.board.i2c.inject_fault(I2cStatus::kTimeout, 10);
  r.run(100);
  EXPECT_GT(r.fw.status().i2c_errors, before);
  EXPECT_EQ(r.board.watchdog.refreshes(), r.fw.status().ticks);
  r.run(40);
  EXPECT_TRUE(r.fw.status().outputs_on);
}

TEST(Firmware, MissingPcaKeepsOutputsOffAndIsRetried) {
  host::HostBoard board(false);
  board.i2c.detach(kPca9685DefaultAddr);
  const FirmwareConfig c = default_firmware_config(model::controller_params());
  Firmware fw(board.hal, c);
  fw.init();
  EXPECT_FALSE(fw.status().pca_ok);
  GamepadFrame f;
  f.sequence = 1;
  uint8_t bytes[kFrameLen];
  encode_gamepad_frame(f, bytes);
  board.link.push_rx(bytes, kFrameLen);
  for (int k = 0; k < 150; ++k) {
    board.clock.advance_us(1000);
    fw.tick();
  }
  EXPECT_FALSE(fw.status().outputs_on);
  // The board comes back: the next retry initialises it, the outputs follow.
  board.i2c.attach(kPca9685DefaultAddr, board.pca);
  for (int k = 0; k < 150; ++k) {
    board.clock.advance_us(1000);
    fw.tick();
  }
  EXPECT_TRUE(fw.status().pca_ok);
  EXPECT_TRUE(fw.status().outputs_on);
  EXPECT_GT(board.pca.width_counts(0), 0);
}

TEST(Firmware, ImuFeedsTheControllerAttitude) {
  Rig r;
  const float roll = 0.2f, g = 9.80665f;
  r.board.mpu.set_motion({0.0f, std::sin(roll) * g, std::cos(roll) * g}, {0, 0, 0});
  r.run(3000);
  EXPECT_TRUE(r.fw.input().sensors.imu.valid);
  EXPECT_NEAR(r.fw.input().sensors.imu.roll_rad, roll, 2e-3f);
  EXPECT_NEAR(r.fw.input().sensors.imu.pitch_rad, 0.0f, 2e-3f);
  // The board unplugged: the reading goes stale and is no longer used.
  r.board.i2c.detach(kMpuAddr);
  r.run(100);
  EXPECT_FALSE(r.fw.input().sensors.imu.valid);
}

TEST(Firmware, SameInputsGiveBitIdenticalOutputs) {
  auto run = [] {
    Rig r;
    r.pad.buttons[controller::kButtonStart] = 1;
    r.run(40);
    r.pad.buttons[controller::kButtonStart] = 0;
    r.pad.buttons[controller::kButtonBack] = 1;
    r.run(400);
    r.pad.buttons[controller::kButtonBack] = 0;
    r.pad.axes[controller::kAxisRightY] = 0.5f;
    r.run(2000);
    std::vector<int> widths;
    for (int ch = 0; ch < 16; ++ch) widths.push_back(r.board.pca.width_counts(ch));
    return std::make_pair(widths, r.fw.output().pulse_us);
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace hyperdog::firmware
