// Per-seed draws of a scenario's `randomize:` ranges.

#include "sim/run/randomize.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "sim/sensors/rng.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// The whole physics steps of `dt_ms` in [lo_ms, hi_ms] (the parser checked there is one).
void phase_steps(const RandomRange& r, double dt_ms, int64_t& first, int64_t& count) {
  first = static_cast<int64_t>(std::ceil(r.lo / dt_ms - 1e-9));
  const auto last = static_cast<int64_t>(std::floor(r.hi / dt_ms + 1e-9));
  count = std::max<int64_t>(1, last - first + 1);
}

}  // namespace

uint64_t randomize_stream_id(std::string_view name) {
  return component_id(std::string("randomize.").append(name));
}

double draw_range(const RandomRange& r, uint64_t seed, double timestep_s) {
  RngStream rng = make_rng_stream(seed, randomize_stream_id(r.name));
  const double u = rng_uniform(rng);  // [0, 1)
  if (r.name == "pwm_phase_ms") {
    const double dt_ms = timestep_s * 1e3;
    int64_t first = 0, count = 0;
    phase_steps(r, dt_ms, first, count);
    const int64_t k = first + std::min<int64_t>(count - 1, static_cast<int64_t>(u * static_cast<double>(count)));
    return static_cast<double>(k) * dt_ms;
  }
  return std::min(r.hi, r.lo + (r.hi - r.lo) * u);
}

Scenario resolve_randomization(const Scenario& in) {
  Scenario s = in;
  Randomization& r = s.randomize;
  if (r.ranges.empty()) return s;
  Payload payload;
  bool has_payload = false;
  ModelVariation& v = r.variation;
  for (const RandomRange& range : r.ranges) {
    const double x = draw_range(range, s.seed, s.timestep_s);
    r.draws.push_back({range.name, x, range.line});
    const std::string& n = range.name;
    if (n == "ground_friction") {
      s.ground_friction = x;
      s.terrain.ground_friction = x;
      for (TerrainBox& b : s.terrain.boxes) b.friction = x;
      for (TerrainGrid& g : s.terrain.grids) g.friction = x;
    } else if (n == "robot_friction") {
      s.robot_friction = x;
    } else if (n == "payload_mass_kg") {
      payload.mass_kg = x;
      payload.source = {"randomize.payload_mass_kg", range.line};
      has_payload = true;
      v.payload_max_kg = range.hi;
      v.payload_line = range.line;
    } else if (n == "payload_offset_m.x") {
      payload.offset_m.x() = x;
    } else if (n == "payload_offset_m.y") {
      payload.offset_m.y() = x;
    } else if (n == "payload_offset_m.z") {
      payload.offset_m.z() = x;
    } else if (n == "link_mass_scale") {
      v.link_mass_scale = x;
    } else if (n == "servo_torque_scale") {
      v.servo_torque_scale = x;
    } else if (n == "servo_deadband_deg") {
      v.servo_deadband_rad = x * kDegToRad;
      v.servo_deadband_line = range.line;
    } else if (n == "sensor_noise_scale") {
      v.sensor_noise_scale = x;
    } else if (n == "pwm_phase_ms") {
      v.pwm_phase_steps = std::llround(x * 1e-3 / s.timestep_s);
      v.pwm_phase_line = range.line;
    } else if (n == "drop_m") {
      s.drop_m = x;
    } else if (n == "yaw_deg") {
      s.base_rpy_rad.z() += x * kDegToRad;
    }
    if ((n == "servo_torque_scale" || n == "servo_deadband_deg" || n == "sensor_noise_scale" || n == "pwm_phase_ms") &&
        v.twin_key.empty()) {
      v.twin_key = n;
      v.twin_line = range.line;
    }
  }
  if (has_payload) s.disturbances.payloads.push_back(payload);
  r.ranges.clear();
  return s;
}

}  // namespace hyperdog::sim
