// Firmware-in-the-loop: the host-built firmware on an emulated board, driven by the twin.

#include "sim/app/firmware_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hyperdog::sim {
namespace {

// The firmware's configuration: the controller's parameters, and the device constants the
// twin's model file gives (PCA9685 oscillator, current-sensor scale), so both sides agree.
firmware::FirmwareConfig make_config(const controller::ControllerParams& params, const TwinParams& twin,
                                     const FirmwareLoopOptions& options) {
  firmware::FirmwareConfig c = firmware::default_firmware_config(params);
  c.angle_sense_enabled = options.angle_feedback;
  c.attitude = options.attitude;
  c.pwm_frame_snapshot = options.pwm_frame_snapshot;
  c.pwm.oscillator_Hz = static_cast<float>(twin.servo[0].pwm.oscillator_Hz);
  c.current_sense.range_A = static_cast<float>(twin.current_sensor.range_A);
  c.current_sense.adc_bits = twin.current_sensor.adc_bits;
  return c;
}

std::array<float, 3> to_float3(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

// The servo protection's rule in words (the detail of its cut-off events).
std::string describe(const firmware::ServoProtectionParams& p) {
  char buf[200];
  switch (p.mode) {
    case firmware::ProtectionMode::kThermal:
      std::snprintf(buf, sizeof buf,
                    "thermal model at its limit (mean I^2 over tau %.0f s reached (%.2f x %.2f A)^2): channel "
                    "de-energised, %s",
                    static_cast<double>(p.thermal_time_constant_s), static_cast<double>(p.service_factor),
                    static_cast<double>(p.rated_current_A),
                    p.rearm_fraction > 0.0f ? "re-armed once cooled" : "off until reboot");
      break;
    case firmware::ProtectionMode::kInstantLatch:
      std::snprintf(buf, sizeof buf, "|I| above %.3g A for %.0f ms: channel de-energised, latched until reboot",
                    static_cast<double>(p.latch_limit_A), p.latch_time_us / 1000.0);
      break;
    case firmware::ProtectionMode::kOff:
      std::snprintf(buf, sizeof buf, "protection off");
      break;
  }
  return buf;
}

// ISA barometric formula (troposphere) [Pa] at height z_m above sea level.
double pressure_at_Pa(double z_m) {
  return kSeaLevelPressure_Pa * std::pow(1.0 - 2.25577e-5 * z_m, 5.25588);
}

}  // namespace

FirmwareInLoop::FirmwareInLoop(const controller::ControllerParams& params, const TwinParams& twin,
                               const FirmwareLoopOptions& options)
    : config_(make_config(params, twin, options)),
      board_(true, config_.pwm.oscillator_Hz, options.angle_feedback),
      fw_(board_.hal, config_),
      cutoff_rule_(describe(config_.protection)) {
  // Boot before t = 0: the robot at rest, level (the emulated chips' power-on values), the
  // potentiometers at the controller's start-up pose.
  controller::ControllerState start{};
  controller::init(params, start);
  for (int ch = 0; ch < kNumServos; ++ch)
    board_.set_servo_angle(config_.pot_sense, config_.calibration[ch], ch, start.last.servo_angle_rad[ch]);
  board_.clock.set_us(0);
  fw_.init();
}

void FirmwareInLoop::tick(uint64_t time_us, bool gamepad_message, const controller::Gamepad& pad,
                          const HyperdogTwin& twin, const Robot& robot) {
  const uint64_t now_us = time_us + kFirmwareBootLead_us;
  board_.clock.set_us(now_us);
  // A watchdog not refreshed within its timeout would have reset the MCU before this tick.
  if (board_.watchdog.expired(now_us)) ++watchdog_resets_;

  // Link: one frame per gamepad message, as the teleop host sends it.
  if (gamepad_message) {
    firmware::GamepadFrame frame;
    frame.sequence = sequence_++;
    frame.pad = pad;
    uint8_t bytes[firmware::kFrameLen];
    firmware::encode_gamepad_frame(frame, bytes);
    board_.link.push_rx(bytes, sizeof bytes);
  }

  // Current sensors: the servos' true supply currents through the sensor's transfer function.
  // Potentiometers: the twin's readings (its pot model: resolution, noise) on the ADCs.
  const TwinReadout& r = twin.readout();
  for (int ch = 0; ch < kNumServos; ++ch) {
    board_.adc.set_current(config_.current_sense, ch, static_cast<float>(r.current_A[ch]));
    board_.set_servo_angle(config_.pot_sense, config_.calibration[ch], ch, twin.sensors().servo_angle_rad[ch]);
  }

  // MPU-9250: the twin's IMU model's accelerometer and gyro readings (specific force
  // R^T (a - g) and body rates of the base, its noise, sample rate and injected faults:
  // stuck, noisy, saturated), encoded into the chip's registers at its configured ranges.
  const Eigen::Isometry3d pose = robot.base_pose();
  const Eigen::Matrix3d world_from_body = pose.linear();
  const controller::Imu& imu = twin.sensors().imu;
  board_.mpu.set_motion(imu.accel_mps2, imu.gyro_radps);
  board_.mag.set_field(to_float3(world_from_body.transpose() * kEarthField_world_uT));
  board_.baro.set_physical(static_cast<float>(kAirTemperature_C),
                           static_cast<float>(pressure_at_Pa(pose.translation().z())));

  fw_.tick();
}

std::array<float, kNumServos> FirmwareInLoop::pulses() const {
  std::array<float, kNumServos> out{};
  for (int ch = 0; ch < kNumServos; ++ch) out[ch] = board_.pca.pulse_us(ch);
  return out;
}

ProtectionStatus FirmwareInLoop::protection() const {
  ProtectionStatus p;
  p.latched_channels = fw_.status().current_faults;
  p.rejected_commands = fw_.status().rejected_commands;
  p.watchdog_resets = watchdog_resets_;
  const float limit_A2 = firmware::thermal_trip_level_A2(config_.protection);
  if (config_.protection.mode == firmware::ProtectionMode::kThermal && limit_A2 > 0.0f)
    for (float h : fw_.status().servo_heat_A2) p.thermal_load_max = std::max(p.thermal_load_max, h / limit_A2);
  p.cutoff_rule = cutoff_rule_.c_str();
  return p;
}

void FirmwareInLoop::set_protection(const firmware::ServoProtectionParams& p) {
  config_.protection = p;
  cutoff_rule_ = describe(p);
}

ExternalControllerFactory firmware_in_loop(const FirmwareLoopOptions& options) {
  return [options](const controller::ControllerParams& params,
                   const TwinParams& twin) -> std::unique_ptr<ExternalController> {
    return std::make_unique<FirmwareInLoop>(params, twin, options);
  };
}

FirmwareInLoop* firmware_of(ScenarioSim& sim) {
  return dynamic_cast<FirmwareInLoop*>(sim.external_controller());
}
const FirmwareInLoop* firmware_of(const ScenarioSim& sim) {
  return dynamic_cast<const FirmwareInLoop*>(sim.external_controller());
}

}  // namespace hyperdog::sim
