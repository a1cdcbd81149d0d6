#include "sim/actuators/pwm.hpp"

#include <cmath>

namespace hyperdog::sim {

PwmParams make_pwm_params(double oscillator_Hz, double frequency_Hz, int resolution_counts) {
  PwmParams p;
  p.oscillator_Hz = oscillator_Hz;
  p.resolution_counts = resolution_counts;
  p.prescale = static_cast<int>(std::lround(oscillator_Hz / (resolution_counts * frequency_Hz))) - 1;
  p.period_us = 1e6 * resolution_counts * (p.prescale + 1) / oscillator_Hz;
  return p;
}

int pwm_counts_from_us(const PwmParams& p, float pulse_us) {
  if (!std::isfinite(pulse_us) || pulse_us <= 0.0f) return 0;
  const double counts = std::round(static_cast<double>(pulse_us) / p.period_us * p.resolution_counts);
  if (counts >= p.resolution_counts - 1) return p.resolution_counts - 1;
  return static_cast<int>(counts);
}

float pwm_us_from_counts(const PwmParams& p, int counts) {
  return static_cast<float>(counts * p.period_us / p.resolution_counts);
}

}  // namespace hyperdog::sim
