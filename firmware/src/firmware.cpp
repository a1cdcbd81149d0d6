#include "hyperdog/firmware/firmware.hpp"

#include <cmath>

namespace hyperdog::firmware {
namespace {

constexpr int kLegs = controller::kNumLegs;
constexpr size_t kLinkChunk = 32;             // bytes per UART read
constexpr size_t kLinkMaxBytesPerTick = 256;  // bound on link work per tick (> 115200 baud x 1 ms x 20)
constexpr uint64_t kImuStale_us = 20000;      // IMU reading older than this is not used

}  // namespace

FirmwareConfig default_firmware_config(const controller::ControllerParams& params) {
  FirmwareConfig c;
  c.controller = params;
  c.calibration = params.servo;
  return c;
}

Firmware::Firmware(Hal& hal, const FirmwareConfig& config)
    : hal_(hal), config_(config), pca_(hal.i2c, config.pwm), imu_(hal.i2c), angles_(hal.i2c) {}

void Firmware::init() {
  status_ = {};
  const uint64_t now_us = hal_.clock.now_us();
  // PWM driver first: every channel full-off before anything else can happen.
  const I2cStatus st = pca_.init(now_us);
  count_i2c(st);
  status_.pca_ok = st == I2cStatus::kOk;
  servo_out_.init(config_.calibration, pca_.period_us());
  counts_ = {};
  // IMU board (optional: without it the controller runs without levelling and fall detection).
  if (config_.imu_enabled) status_.imu = imu_.init();
  attitude_ = AttitudeFilter{};
  attitude_.params = config_.attitude;
  // Potentiometer ADCs (optional: without them the last command is the angle feedback).
  if (config_.angle_sense_enabled) status_.angle_sense = angles_.init();
  // Controller at start-up; the watchdog last, once the slow set-up is done.
  controller::init(config_.controller, state_);
  out_ = state_.last;
  frame_angles_rad_ = out_.servo_angle_rad;
  in_ = {};
  hal_.watchdog.start(config_.watchdog_timeout_ms);
}

void Firmware::poll_link(uint64_t now_us) {
  in_.gamepad_message = false;
  uint8_t buf[kLinkChunk];
  for (size_t total = 0; total < kLinkMaxBytesPerTick;) {
    const size_t n = hal_.link.read(buf, sizeof buf);
    if (n == 0) break;
    total += n;
    for (size_t i = 0; i < n; ++i) {
      if (!decoder_.push(buf[i], now_us)) continue;
      // The newest accepted frame of the tick wins; earlier ones only moved the sequence on.
      in_.gamepad = decoder_.frame().pad;
      in_.gamepad_message = true;
      status_.armed = true;
    }
  }
  status_.link = decoder_.stats();
  status_.link_rx_errors = hal_.link.rx_errors();
}

void Firmware::read_sensors(uint64_t now_us) {
  // Servo currents: a failed conversion keeps the last value (the protection heats with it).
  for (int ch = 0; ch < kNumServos; ++ch) {
    uint16_t code = 0;
    current_valid_[ch] = hal_.adc.read(ch, code);
    if (current_valid_[ch]) {
      current_A_[ch] = current_from_code(config_.current_sense, code);
    } else {
      ++status_.adc_errors;
    }
  }
  // IMU: accel/gyro into the attitude filter; magnetometer and barometer at the slow rate.
  const uint32_t t = status_.ticks;
  if (status_.imu.mpu && t % config_.imu_period_ticks == 0) {
    const ImuSample before = imu_sample_;
    if (imu_.read_inertial(imu_sample_)) {
      // A sample bit-identical to the previous one carries nothing new (a live MPU-9250's
      // noise changes its codes every sample): the filter holds, and the controller's
      // plausibility check sees the unchanged readings (a run of them is a frozen IMU).
      const bool repeated = attitude_.initialised && imu_sample_.accel_mps2 == before.accel_mps2 &&
                            imu_sample_.gyro_radps == before.gyro_radps;
      if (repeated) {
        ++status_.imu_repeated_samples;
      } else {
        const float dt_s = attitude_.initialised ? static_cast<float>(now_us - last_filter_us_) * 1e-6f : 0.0f;
        attitude_.update(imu_sample_, dt_s);
        last_filter_us_ = now_us;
      }
      last_imu_us_ = now_us;
      imu_fresh_ = true;
    } else {
      ++status_.i2c_errors;
    }
  }
  if (t % config_.slow_sensor_period_ticks == 1) {
    if (status_.imu.mag && !imu_.read_mag(imu_sample_)) {
      // Not ready is not an error worth a counter; a NACK shows up on the next inertial read.
    }
    if (status_.imu.baro && !imu_.read_baro(imu_sample_)) ++status_.i2c_errors;
  }
  if (imu_fresh_ && now_us - last_imu_us_ > kImuStale_us) imu_fresh_ = false;
  // Servo angles: one leg per tick in the slots the PWM refresh leaves free (its bus time and
  // the IMU burst's stay inside the tick), so each channel every pwm_refresh_ticks / 4 ticks.
  const uint32_t slot = t % config_.pwm_refresh_ticks;
  if (status_.angle_sense && slot >= static_cast<uint32_t>(kLegs)) {
    const int leg = static_cast<int>(slot % kLegs);
    const int failed = angles_.read_leg(leg);
    status_.i2c_errors += static_cast<uint32_t>(failed);
    if (failed == 0) angle_read_us_[leg] = now_us;  // the controller's odometry dates the reading
  }
  // Controller sensors: currents, IMU, and the angles the potentiometers give (the last
  // command without their ADCs).
  controller::Sensors& s = in_.sensors;
  s.servo_current_A = current_A_;
  if (status_.angle_sense) {
    for (int ch = 0; ch < kNumServos; ++ch)
      s.servo_angle_rad[ch] = angle_from_code(config_.pot_sense, config_.calibration[ch], angles_.code(ch));
    s.angle_read_us = angle_read_us_;
  } else {
    s.servo_angle_rad = out_.servo_angle_rad;
    s.angle_read_us = {};  // the commands, as of this step
  }
  s.imu.valid = imu_fresh_;
  s.imu.roll_rad = attitude_.roll_rad;
  s.imu.pitch_rad = attitude_.pitch_rad;
  s.imu.yaw_rad = attitude_.yaw_rad;
  s.imu.gyro_radps = attitude_.rate_radps;  // the gyro less the filter's bias estimate
  s.imu.accel_mps2 = imu_sample_.accel_mps2;
}

void Firmware::write_outputs(uint64_t now_us, uint16_t tripped) {
  // Retry a PCA9685 that failed at boot (or got lost): outputs stay off meanwhile.
  if (!pca_.initialised()) {
    if (status_.ticks % config_.pca_retry_ticks == 0) {
      const I2cStatus st = pca_.init(now_us);
      count_i2c(st);
      status_.pca_ok = st == I2cStatus::kOk;
    }
    status_.outputs_on = false;
    outputs_were_on_ = false;
    counts_ = {};
    return;
  }
  const uint16_t faults = protection_.cut_off();
  const bool energise = status_.armed && pca_.ready(now_us) && out_.servos_enabled;
  status_.outputs_on = energise;
  const uint32_t slot = status_.ticks % config_.pwm_refresh_ticks;
  if (!energise) {
    // Off: one ALL_LED_OFF on the transition, and again once per refresh period.
    if (outputs_were_on_ || slot == 0) count_i2c(pca_.all_off());
    outputs_were_on_ = false;
    counts_ = {};
    return;
  }
  outputs_were_on_ = true;
  // A channel that tripped now goes full-off at once, not at its next refresh slot.
  for (int ch = 0; ch < kNumServos; ++ch) {
    if (!(tripped & (1u << ch))) continue;
    const uint16_t off = 0;
    counts_[ch] = 0;
    count_i2c(pca_.write_counts(ch, 1, &off));
  }
  // Refresh one leg per tick in the first four slots of the 20 ms frame, all four from the
  // frame's one snapshot of the commands (tick()).
  if (slot >= static_cast<uint32_t>(kLegs)) return;
  const int first = 3 * static_cast<int>(slot);
  uint16_t leg_counts[3];
  for (int k = 0; k < 3; ++k) {
    const int ch = first + k;
    const uint16_t c = servo_out_.counts_for(ch, frame_angles_rad_[ch]);
    leg_counts[k] = (faults & (1u << ch)) ? 0 : c;
    counts_[ch] = leg_counts[k];
  }
  const I2cStatus st = pca_.write_counts(first, 3, leg_counts);
  count_i2c(st);
  if (st == I2cStatus::kOk) ++status_.pwm_writes;
}

void Firmware::tick() {
  const uint64_t now_us = hal_.clock.now_us();
  poll_link(now_us);
  read_sensors(now_us);
  // The controller, linked unchanged; its link failsafes see only accepted frames.
  in_.time_us = now_us;
  const uint32_t c0 = hal_.clock.cycles();
  controller::step(config_.controller, state_, in_, out_);
  const uint32_t dc = hal_.clock.cycles() - c0;
  status_.step_cycles_last = dc;
  if (dc > status_.step_cycles_max) status_.step_cycles_max = dc;
  status_.step_cycles_total += dc;
  // Servo protection on this tick's readings, then the outputs.
  const uint16_t tripped = protection_.update(config_.protection, current_A_, current_valid_, now_us);
  status_.current_faults = protection_.cut_off();
  for (int ch = 0; ch < kNumServos; ++ch) status_.servo_heat_A2[ch] = protection_.heat_A2(ch);
  // The PWM frame's commands: this tick's output at the frame's first tick (or every tick
  // without the snapshot), taken whether or not the outputs are on, so a frame that starts
  // them part-way carries the same instant.
  if (!config_.pwm_frame_snapshot || status_.ticks % config_.pwm_refresh_ticks == 0)
    frame_angles_rad_ = out_.servo_angle_rad;
  write_outputs(now_us, tripped);
  status_.rejected_commands = servo_out_.rejected();
  hal_.watchdog.refresh();
  ++status_.ticks;
}

}  // namespace hyperdog::firmware
