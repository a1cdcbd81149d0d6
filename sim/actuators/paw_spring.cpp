#include "sim/actuators/paw_spring.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/model/twin_spec.hpp"

namespace hyperdog::sim {

PawForce paw_force(const PawParams& p, double compression_m, double compression_rate_mps) {
  PawForce f;
  const double c = compression_m;

  // Spring-damper unit: preload + k c, damper only while the unit moves inside its travel
  const bool inside = c > 0.0 && c < p.travel_m;
  const double damper_N = inside ? p.damping_Ns_per_m * compression_rate_mps : 0.0;
  f.spring_N = std::max(p.preload_N + p.stiffness_N_per_m * std::clamp(c, 0.0, p.travel_m) + damper_N, 0.0);

  // Stop penalties: beyond the preload stop push inward, beyond the hard stop push outward
  if (c < 0.0) {
    f.stop_N = std::max(-p.stop_stiffness_N_per_m * c - p.stop_damping_Ns_per_m * compression_rate_mps, 0.0);
    f.joint_force_N = f.stop_N - f.spring_N;
  } else if (c > p.travel_m) {
    const double depth_m = c - p.travel_m;
    f.stop_N = std::max(p.stop_stiffness_N_per_m * depth_m + p.stop_damping_Ns_per_m * compression_rate_mps, 0.0);
    f.joint_force_N = -f.spring_N - f.stop_N;
  } else {
    f.joint_force_N = -f.spring_N;
  }
  return f;
}

PawParams paw_params_from(const PawSpec& spec, double effective_mass_kg, double dt_s) {
  const double stiff_unit = effective_mass_kg / (dt_s * dt_s);  // K for K dt^2/m = 1 [N/m]
  const double damp_unit = effective_mass_kg / dt_s;            // D for D dt/m = 1 [N·s/m]
  PawParams p;
  p.preload_N = spec.preload_N;
  p.stiffness_N_per_m = spec.stiffness_N_per_m;
  p.travel_m = spec.travel_m;

  // Inside the travel: the spring as modelled, the damping within what is left of the budget
  const double spring_index = spec.stiffness_N_per_m / stiff_unit;
  if (spring_index >= kPawStabilityBudget) {
    const double max_dt_s = paw_max_timestep_s(spec.stiffness_N_per_m, effective_mass_kg);
    throw PawTimestepError(spec.source.prefix() + ": the physics step " + std::to_string(dt_s) +
                               " s is too long for this paw spring: stiffness_N_per_m " +
                               std::to_string(spec.stiffness_N_per_m) + " on its " + std::to_string(effective_mass_kg) +
                               " kg effective mass is stable applied explicitly " + "only for a step below " +
                               std::to_string(max_dt_s) + " s",
                           max_dt_s);
  }
  p.damping_Ns_per_m = std::min(spec.damping_Ns_per_m, 0.5 * (kPawStabilityBudget - spring_index) * damp_unit);

  // Beyond the stops: the model's stiffness up to the cap, damping from the rest of the budget
  const double stop_index = std::min(spec.stop_stiffness_N_per_m / stiff_unit, kPawMaxStopStiffness);
  p.stop_stiffness_N_per_m = stop_index * stiff_unit;
  p.stop_damping_Ns_per_m = std::min(0.5 * (kPawStabilityBudget - stop_index), kPawMaxStopDamping) * damp_unit;
  return p;
}

double paw_max_timestep_s(double stiffness_N_per_m, double effective_mass_kg) {
  return std::sqrt(kPawStabilityBudget * effective_mass_kg / stiffness_N_per_m);
}

double paw_stability_index(const PawParams& p, double mass_kg, double dt_s) {
  const auto index = [&](double k, double d) { return (k * dt_s * dt_s + 2.0 * d * dt_s) / mass_kg; };
  return std::max(index(p.stiffness_N_per_m, p.damping_Ns_per_m),
                  index(p.stop_stiffness_N_per_m, p.stop_damping_Ns_per_m));
}

}  // namespace hyperdog::sim
