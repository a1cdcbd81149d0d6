#include "sim/sensors/servo_feedback.hpp"

#include <algorithm>
#include <cmath>

#include "sim/model/twin_spec.hpp"

namespace hyperdog::sim {

SensorNoiseState pot_initial_state(uint64_t seed, int channel) {
  return {make_rng_stream(seed, component_id("servo_pot", static_cast<uint64_t>(channel)))};
}

SensorNoiseState current_sensor_initial_state(uint64_t seed, int channel) {
  return {make_rng_stream(seed, component_id("servo_current", static_cast<uint64_t>(channel)))};
}

double pot_read(const PotParams& p, SensorNoiseState& s, double servo_angle_rad) {
  const double noisy_rad = servo_angle_rad + p.noise_rad * rng_normal(s.rng);
  return std::round(noisy_rad / p.resolution_rad) * p.resolution_rad;
}

double current_sensor_read(const CurrentSensorParams& p, SensorNoiseState& s, double current_A) {
  const double half_codes = std::ldexp(1.0, p.adc_bits - 1);
  const double code = std::round((current_A + p.noise_A * rng_normal(s.rng)) / p.lsb_A);
  return std::clamp(code, -half_codes, half_codes - 1.0) * p.lsb_A;
}

PotParams pot_params_from(const ServoTypeSpec& spec) {
  return {spec.pot_resolution_deg * kRadPerDeg, spec.pot_noise_deg * kRadPerDeg};
}

CurrentSensorParams current_sensor_params_from(const CurrentSensorSpec& spec) {
  CurrentSensorParams p;
  p.range_A = spec.range_A;
  p.adc_bits = spec.adc_bits;
  p.lsb_A = 2.0 * spec.range_A / std::ldexp(1.0, spec.adc_bits);
  p.noise_A = spec.noise_A;
  return p;
}

}  // namespace hyperdog::sim
