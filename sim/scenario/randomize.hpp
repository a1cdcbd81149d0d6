#pragma once
// A scenario's `randomize:` section (scenarios/README.md, "randomize"): ranges of physical
// parameters, each drawn uniformly once per run from the run's seed. Plain data from the
// scenario file; sim/run/randomize.hpp draws them and writes the draws into the scenario.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hyperdog::sim {

/// One parameter's range: a uniform draw in [lo, hi] per run.
struct RandomRange {
  std::string name;  // the key, an axis after a dot: "ground_friction", "payload_offset_m.x"
  double lo = 0.0;   // in the key's unit
  double hi = 0.0;   // >= lo
  int line = 0;      // 1-based line of the key in the scenario file
};

/// One drawn value, in the key's unit (pwm_phase_ms: the whole physics steps it applies).
struct RandomDraw {
  std::string name;
  double value = 0.0;
  int line = 0;  // the range's line
};

/// What the draws change that the scenario has no key of its own for (empty: the model's own).
struct ModelVariation {
  std::optional<double> link_mass_scale;     // every link's mass and inertia times this, > 0
  std::optional<double> servo_torque_scale;  // every servo's stall torque (and stall current) times this, > 0
  std::optional<double> servo_deadband_rad;  // every servo's position-loop deadband [rad]
  std::optional<double> sensor_noise_scale;  // IMU, potentiometer and current-sensor noise sigma times this, >= 0
  std::optional<int64_t> pwm_phase_steps;    // the first PWM frame at this physics step (then every 20 ms)
  std::optional<double> payload_max_kg;      // payload_mass_kg's max: the build checks it against the cap
  // Lines of the keys, and the first key that needs the twin's models, for the build's checks.
  int payload_line = 0;
  int servo_deadband_line = 0;
  int pwm_phase_line = 0;
  std::string twin_key;
  int twin_line = 0;
};

/// The section: its ranges as parsed, then, once resolved for the run's seed, the draws.
struct Randomization {
  std::vector<RandomRange> ranges;  // in file order; empty once resolved
  std::vector<RandomDraw> draws;    // the resolved draws, in the ranges' order
  ModelVariation variation;         // set by the resolve step
  bool given = false;               // the file has a `randomize:` section
};

}  // namespace hyperdog::sim
