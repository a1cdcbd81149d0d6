#pragma once
// The two sensors on every servo channel: the potentiometer angle feedback and the current
// sensor. Each channel's sensor draws from its own stream,
// component_id("servo_pot" | "servo_current", channel).

#include <cstdint>

#include "sim/sensors/rng.hpp"

namespace hyperdog::sim {

struct ServoTypeSpec;
struct CurrentSensorSpec;

/// Constant potentiometer parameters (from <servo_type>).
struct PotParams {
  double resolution_rad = 0;  // quantization step, > 0 [rad]
  double noise_rad = 0;       // 1 sigma before quantization [rad]
};

/// Constant current-sensor parameters (from <current_sensor>): a bipolar ADC over
/// -range_A .. +range_A, so one count is 2 * range_A / 2^adc_bits.
struct CurrentSensorParams {
  double range_A = 0;  // full scale [A]
  int adc_bits = 0;
  double lsb_A = 0;    // one count [A]
  double noise_A = 0;  // 1 sigma before quantization [A]
};

/// Mutable state of one channel's sensor: its random stream.
struct SensorNoiseState {
  RngStream rng;
};

/// Initial states of channel `channel`'s potentiometer and current sensor in the run `seed`.
SensorNoiseState pot_initial_state(uint64_t seed, int channel);
SensorNoiseState current_sensor_initial_state(uint64_t seed, int channel);

/// Angle feedback [rad], servo space: round((angle + noise) / resolution) * resolution.
double pot_read(const PotParams& p, SensorNoiseState& s, double servo_angle_rad);

/// Current reading [A]: (current + noise) quantized to lsb_A and clamped to the ADC's codes
/// -2^(bits-1) .. 2^(bits-1) - 1.
double current_sensor_read(const CurrentSensorParams& p, SensorNoiseState& s, double current_A);

/// Builders from the model.
PotParams pot_params_from(const ServoTypeSpec& spec);
CurrentSensorParams current_sensor_params_from(const CurrentSensorSpec& spec);

}  // namespace hyperdog::sim
