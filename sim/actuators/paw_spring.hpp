#pragma once
// The paw spring-damper on the prismatic paw joint (paper Table I).
//
// Coordinate: compression c [m], 0 = paw fully out (spring resting on its preload stop),
// travel_m = hard stop, positive toward the knee. Outward force of the spring unit on the paw:
//   F_spring = max(0, preload + k * clamp(c, 0, travel) + d * c_dot)  (damper only inside 0..travel)
// Below the preload the unit does not move: at c = 0 the preload is carried by the stop.
// Beyond either stop (c < 0 or c > travel) a stiff penalty pushes back (never pulls):
//   F_stop = max(0, k_stop * penetration + d_stop * penetration_rate).
// The joint's generalized force is Q = -F_spring + F_stop(preload stop) - F_stop(hard stop):
// positive Q pushes toward compression, so the spring's share is negative.
//
// Stability: applied explicitly at step dt on a paw of mass m, a region of stiffness K and
// damping D is stable under semi-implicit Euler iff K dt^2/m + 2 D dt/m < 4. The model's
// stop stiffness (2e6 N/m) and damping (150 N·s/m) break that for the 0.03 kg paw at 1 ms,
// so paw_params_from caps them for the given mass and step (README: the numbers). Best in
// Bullet: joint limits 0..travel on the paw joint as the stops (solved implicitly), these
// penalties then only act on the solver's small limit violations.

#include <string>

#include "sim/model/model_error.hpp"

namespace hyperdog::sim {

struct PawSpec;

/// The physics step is too long for a paw spring (a ModelError naming the <paw> element):
/// `max_dt_s` is the longest step its spring allows.
class PawTimestepError : public ModelError {
 public:
  PawTimestepError(const std::string& what, double max_dt_s) : ModelError(what), max_dt_s(max_dt_s) {}
  double max_dt_s;
};

/// Stability budget: every region of the force law keeps K dt^2/m + 2 D dt/m <= this (< 4).
inline constexpr double kPawStabilityBudget = 3.0;
/// Largest stop stiffness in units of m/dt^2 (leaves room for stop damping in the budget).
inline constexpr double kPawMaxStopStiffness = 2.0;
/// Stop damping in units of m/dt, at most (deadbeat for a free mass).
inline constexpr double kPawMaxStopDamping = 1.0;

/// Constant parameters of one paw spring (built by paw_params_from).
struct PawParams {
  double preload_N = 0;               // spring force at c = 0 [N]
  double stiffness_N_per_m = 0;       // k above the preload [N/m]
  double travel_m = 0;                // compression at the hard stop [m]
  double damping_Ns_per_m = 0;        // d inside the travel [N·s/m]
  double stop_stiffness_N_per_m = 0;  // penalty stiffness beyond either stop [N/m]
  double stop_damping_Ns_per_m = 0;   // penalty damping beyond either stop [N·s/m]
};

/// The paw force, total and by part.
struct PawForce {
  double joint_force_N = 0;  // generalized force on the paw joint, + toward compression [N]
  double spring_N = 0;       // outward force of the spring-damper unit, >= 0 [N]
  double stop_N = 0;         // penalty force of the active stop, >= 0 [N] (0 inside the travel)
};

/// The force law at compression `compression_m` and rate `compression_rate_mps`. Pure.
PawForce paw_force(const PawParams& p, double compression_m, double compression_rate_mps);

/// Parameters from the model, with the damping and the stop penalty capped so that the law is
/// stable when applied explicitly to `effective_mass_kg` (the paw link's mass) every `dt_s`.
/// Throws PawTimestepError when the step is too long even for the spring alone
/// (dt >= paw_max_timestep_s).
PawParams paw_params_from(const PawSpec& spec, double effective_mass_kg, double dt_s);

/// The step below which a spring of this stiffness on this mass is stable applied explicitly:
/// sqrt(kPawStabilityBudget m / k) [s].
double paw_max_timestep_s(double stiffness_N_per_m, double effective_mass_kg);

/// max over the force law's regions of K dt^2/m + 2 D dt/m; < 4 is stable (semi-implicit Euler).
double paw_stability_index(const PawParams& p, double mass_kg, double dt_s);

}  // namespace hyperdog::sim
