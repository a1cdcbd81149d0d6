// Servo angle feedback: each servo's potentiometer wiper (a fourth wire from the servo) on
// an 8-channel 12-bit I2C ADC, two TI ADS7828 at 0x48 (servo channels 0..7) and 0x49
// (8..11). The ADCs convert ratiometrically (reference = the potentiometers' supply), so
// a code is the wiper's position along the servo's electrical travel, which the servo's own
// loop maps to its pulse width; the channel's calibration entry turns that pulse into the
// servo-space angle. Without the ADCs (they do not answer at init) the firmware falls back to
// the last command as the angle feedback.
#pragma once

#include <array>
#include <cstdint>

#include "hyperdog/firmware/hal.hpp"
#include "hyperdog/firmware/servo_output.hpp"

namespace hyperdog::firmware {

inline constexpr uint8_t kAngleAdcAddr0 = 0x48;  // ADS7828, A1 A0 = 0 0: servo channels 0..7
inline constexpr uint8_t kAngleAdcAddr1 = 0x49;  // A1 A0 = 0 1: servo channels 8..11
inline constexpr int kAngleAdcInputs = 8;        // single-ended inputs per ADS7828

/// Wiper transfer: code 0 at the servo position of pulse low_us, full scale at high_us
/// (the servo's electrical travel; an assumption for a 500-2500 us servo of this class).
struct PotSenseParams {
  float low_us = 500.0f;    // pulse width the servo holds with its wiper at 0 V [us]
  float high_us = 2500.0f;  // pulse width with its wiper at the reference [us]
  int adc_bits = 12;        // ADS7828: 12 bits, straight binary
};

/// ADS7828 command byte: single-ended input `input` (0..7), internal reference off (the
/// reference pin is the potentiometers' supply), converter on between conversions.
uint8_t ads7828_command(int input);

/// Code -> servo-space angle [rad] through the channel's calibration (inverse of
/// ServoCalibration's angle -> pulse).
float angle_from_code(const PotSenseParams& p, const controller::ServoCalibration& cal, uint16_t code);
/// Servo-space angle -> code (the inverse, rounded and clamped; for emulated ADCs and tests).
uint16_t code_from_angle(const PotSenseParams& p, const controller::ServoCalibration& cal, float servo_rad);

/// The two ADCs: a probe at init, then three channels (one leg) per read_leg() call. A
/// failed conversion keeps the channel's previous code. Fixed size, no heap.
class AngleSense {
 public:
  explicit AngleSense(I2cBus& bus) : bus_(bus) {}

  /// Probes both chips by converting every channel once. Returns true when both answered
  /// (the readings are then valid); false leaves the sense unused.
  bool init();
  /// Converts leg `leg`'s three channels. Returns the failed conversions (0..3).
  int read_leg(int leg);

  bool present() const { return present_; }
  uint16_t code(int ch) const { return codes_[ch]; }
  uint32_t conversions() const { return conversions_; }

 private:
  bool read_channel(int ch);

  I2cBus& bus_;
  bool present_ = false;
  std::array<uint16_t, kNumServos> codes_{};
  uint32_t conversions_ = 0;
};

}  // namespace hyperdog::firmware
