// The firmware's main loop as a class the board (STM32 main) or a host test / the twin drives
// tick by tick: link frames in, controller step (linked unchanged), servo protection, PCA9685
// pulses out, watchdog refresh. One instance, statically allocated by its owner; no heap.
//
// One tick (every control_period_us, 1 ms):
//   1. drain the link UART into the frame decoder (corrupt, truncated, replayed frames: silence)
//   2. read the 12 servo currents (ADC); IMU every imu_period_ticks (attitude filter); the
//      servo angles (potentiometer ADCs), one leg per tick in the slots the PWM refresh leaves
//      free (angle feedback; the last command when the ADCs are absent)
//   3. controller::step (timed with Clock::cycles)
//   4. servo protection (thermal model): a channel that trips is written full-off at once
//   5. PWM: outputs stay full-off until the first accepted frame after boot; then every
//      pwm_refresh_ticks the 12 channels are written, one leg (3 channels) per tick, all of
//      one frame from the controller output of the frame's first tick (pwm_frame_snapshot)
//   6. watchdog refresh
#pragma once

#include <array>
#include <cstdint>

#include "hyperdog/controller/controller.hpp"
#include "hyperdog/firmware/angle_sense.hpp"
#include "hyperdog/firmware/hal.hpp"
#include "hyperdog/firmware/imu.hpp"
#include "hyperdog/firmware/link_protocol.hpp"
#include "hyperdog/firmware/pca9685.hpp"
#include "hyperdog/firmware/servo_output.hpp"

namespace hyperdog::firmware {

/// Everything constant. Build it with default_firmware_config(model params).
struct FirmwareConfig {
  controller::ControllerParams controller{};  // model-derived (generated header) + defaults
  CalibrationTable calibration{};             // per-channel table; default = controller.servo
  Pca9685Config pwm{};
  CurrentSenseParams current_sense{};
  PotSenseParams pot_sense{};
  ServoProtectionParams protection{};
  AttitudeParams attitude{};               // attitude estimate from the MPU-9250 (imu.hpp)
  uint32_t watchdog_timeout_ms = 50;       // independent watchdog
  uint32_t pwm_refresh_ticks = 20;         // full PWM refresh every 20 ms (the 50 Hz servo frame)
  uint32_t imu_period_ticks = 2;           // accel/gyro at 500 Hz (the model's <imu rate_Hz>)
  uint32_t slow_sensor_period_ticks = 50;  // magnetometer, barometer at 20 Hz
  uint32_t pca_retry_ticks = 100;          // re-initialise a failed PCA9685 this often
  bool imu_enabled = true;
  bool angle_sense_enabled = true;  // read the potentiometer ADCs (false: the last command is the feedback)
  // One PWM frame's 12 pulses from one controller output, the one of the frame's first tick,
  // though its four leg bursts go out in ticks 0..3 (false: each burst carries the output of
  // its own tick, so one frame mixes four controller steps; kept for the comparison tests).
  bool pwm_frame_snapshot = true;
};

/// The configuration for a given set of controller parameters (model file -> generated header).
FirmwareConfig default_firmware_config(const controller::ControllerParams& params);

/// What the firmware reports (counters monotonic since boot).
struct FirmwareStatus {
  uint32_t ticks = 0;
  bool pca_ok = false;  // PCA9685 initialised
  ImuPresence imu{};
  bool angle_sense = false;                       // the potentiometer ADCs answered at init: measured angle feedback
  bool armed = false;                             // an accepted frame has arrived since boot
  bool outputs_on = false;                        // pulses are being written this tick
  uint16_t current_faults = 0;                    // channels the servo protection has cut off (bit = channel)
  std::array<float, kNumServos> servo_heat_A2{};  // each channel's thermal-model heat state [A^2]
  uint32_t i2c_errors = 0;
  uint32_t adc_errors = 0;
  uint32_t imu_repeated_samples = 0;  // inertial samples bit-identical to the previous (filter held)
  uint32_t link_rx_errors = 0;        // UART-level losses
  LinkStats link{};
  uint32_t rejected_commands = 0;  // non-finite servo angles held at the previous pulse
  uint32_t pwm_writes = 0;         // PCA9685 LEDn bursts written
  uint32_t step_cycles_last = 0;   // controller::step cost (Clock::cycles)
  uint32_t step_cycles_max = 0;
  uint64_t step_cycles_total = 0;  // sum over all ticks (mean = total / ticks)
};

class Firmware {
 public:
  /// `hal` and `config` are kept by reference and must outlive the Firmware.
  Firmware(Hal& hal, const FirmwareConfig& config);

  /// Boot: PCA9685 set-up (all channels off), IMU set-up, controller init, watchdog start.
  void init();
  /// One control period. Call every config.controller.control_period_us.
  void tick();

  const FirmwareStatus& status() const { return status_; }
  const controller::ControllerInput& input() const { return in_; }
  const controller::ControllerOutput& output() const { return out_; }
  /// Counts last sent to each channel (0 = full-off).
  const std::array<uint16_t, kNumServos>& pwm_counts() const { return counts_; }
  const Pca9685& pca() const { return pca_; }
  const AngleSense& angle_sense() const { return angles_; }
  const ServoOutput& servo_output() const { return servo_out_; }
  const FirmwareConfig& config() const { return config_; }

 private:
  void poll_link(uint64_t now_us);
  void read_sensors(uint64_t now_us);
  void write_outputs(uint64_t now_us, uint16_t tripped);
  void count_i2c(I2cStatus st) {
    if (st != I2cStatus::kOk) ++status_.i2c_errors;
  }

  Hal& hal_;
  const FirmwareConfig& config_;
  Pca9685 pca_;
  Imu imu_;
  AngleSense angles_;
  std::array<uint64_t, controller::kNumLegs>
      angle_read_us_{};  // when each leg's angles were last read [us] (0: not yet)
  ServoOutput servo_out_;
  ServoProtection protection_;
  FrameDecoder decoder_;
  AttitudeFilter attitude_;
  ImuSample imu_sample_{};
  uint64_t last_imu_us_ = 0;     // last inertial reading [us]
  uint64_t last_filter_us_ = 0;  // last sample the attitude filter took [us]
  bool imu_fresh_ = false;
  controller::ControllerState state_{};
  controller::ControllerInput in_{};
  controller::ControllerOutput out_{};
  std::array<float, kNumServos> current_A_{};
  std::array<bool, kNumServos> current_valid_{};
  std::array<uint16_t, kNumServos> counts_{};
  std::array<float, kNumServos> frame_angles_rad_{};  // the PWM frame's commands (servo space)
  bool outputs_were_on_ = false;
  FirmwareStatus status_{};
};

}  // namespace hyperdog::firmware
