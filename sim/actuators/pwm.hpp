#pragma once
// The PCA9685 PWM driver between the firmware and the servos: pulse widths become 12-bit
// counts of a frame whose real period follows from the integer prescale register.

#include <cstdint>

namespace hyperdog::sim {

/// Constant PWM timing (from <pwm>). prescale = round(osc / (counts * f)) - 1 (datasheet).
struct PwmParams {
  double oscillator_Hz = 0;   // PCA9685 internal oscillator [Hz]
  int resolution_counts = 0;  // counts per frame (4096)
  int prescale = 0;           // PRE_SCALE register value
  double period_us = 0;       // real frame period from the prescale [us]
};

/// PWM timing for a requested frame rate: the prescale is rounded, the period is the real one.
PwmParams make_pwm_params(double oscillator_Hz, double frequency_Hz, int resolution_counts);

/// OFF count (ON at 0) for a pulse: round(pulse_us / period_us * counts), clamped to
/// 0 .. counts - 1; a non-finite or negative pulse gives 0 (no pulse).
int pwm_counts_from_us(const PwmParams& p, float pulse_us);

/// The pulse width the servo really sees for an OFF count [us].
float pwm_us_from_counts(const PwmParams& p, int counts);

}  // namespace hyperdog::sim
