#pragma once
// One RC servo (RDS5160 class): PWM pulse in, torque at the output shaft out.
//
// Command path (servo_set_pulse, at the 50 Hz frame rate): pulse width -> PCA9685 counts ->
// the pulse the servo really sees -> clamp to min_us..max_us -> calibration -> target angle.
// Power path (servo_step, every physics step): position error -> deadband and proportional
// drive saturating at the supply voltage (drive-brake H-bridge: zero drive shorts the motor)
// -> DC motor line behind the gearbox (kt = ke at the output shaft, winding resistance) ->
// optional current limit -> gear friction -> torque. Everything in servo space: the knee
// servo's angle is upper + knee (sim/actuators/linkage.hpp maps it to joint torques).
// Numbers and their derivation: sim/actuators/README.md.

#include <numbers>

#include "sim/actuators/pwm.hpp"

namespace hyperdog::sim {

/// Speed over which the gear's Coulomb friction ramps up: a numerical regularisation, not a
/// datasheet value (slope f / this = 0.5 N·m·s/rad at 0.05 N·m, half the back-EMF damping).
inline constexpr double kFrictionSmoothing_radps = 0.1;

/// Motor constants at the output shaft, derived from the rating (README: derivation).
struct MotorConstants {
  double torque_constant_Nm_per_A = 0;  // kt = ke [N·m/A] = [V·s/rad]
  double winding_resistance_ohm = 0;    // R [ohm]
};

/// kt = ke = V / w0, R = V^2 / (stall torque * w0), so that the motor stalls at
/// `stall_torque_Nm` and runs free at `no_load_speed_radps`, both at `voltage_V`.
MotorConstants derive_motor_constants(double stall_torque_Nm, double no_load_speed_radps, double voltage_V);

/// Constant parameters of one servo channel (built from the model by servo_params_from).
struct ServoParams {
  // Command path
  PwmParams pwm;          // PCA9685 timing
  double center_us = 0;   // pulse at center_rad [us]
  double us_per_rad = 0;  // calibration slope, > 0 [us/rad]
  double center_rad = 0;  // servo angle at center_us [rad]
  int direction = 1;      // +1 / -1: pulse increase turns the servo angle up / down
  double min_us = 0;      // accepted pulse range [us]; outside it the servo clamps
  double max_us = 0;
  // Position loop
  double deadband_rad = 0;          // no drive for |error| <= deadband [rad]
  double full_drive_error_rad = 0;  // full drive for |error| >= this [rad]
  // Motor at the output shaft
  double nominal_voltage_V = 0;         // rating voltage [V]
  double stall_torque_Nm = 0;           // at nominal_voltage_V [N·m]
  double no_load_speed_radps = 0;       // at nominal_voltage_V [rad/s]
  double torque_constant_Nm_per_A = 0;  // kt = ke, derived [N·m/A]
  double winding_resistance_ohm = 0;    // derived [ohm]
  // Current
  double idle_current_A = 0;           // electronics, whenever powered [A]
  bool current_limit_enabled = false;  // clamp |motor current| to current_limit_A
  double current_limit_A = 0;          // [A]
  // Friction at the output: Coulomb, smoothed over friction_smoothing_radps
  double gear_friction_Nm = 0;                                 // [N·m]
  double friction_smoothing_radps = kFrictionSmoothing_radps;  // friction = -f * w / (|w| + this) [rad/s]
};

/// A jammed gear train (ServoFaultMode::kStuck) holds the output at the jam angle like a stiff
/// spring: this deflection under the stall torque (4x the position loop's stiffness, 108
/// N·m/rad, so explicit integration at 1 ms stays stable on the knee's ~1.6 g·m²) ...
inline constexpr double kStuckDeflectionAtStall_rad = 1.0 * std::numbers::pi / 180.0;
/// ... up to this multiple of the stall torque (beyond it the horn spline or a tooth gives way).
inline constexpr double kStuckTorqueLimitStalls = 3.0;

/// Servo faults (scenario `servo_fault`). kNone is the healthy servo, bit-identical to one
/// that never had a fault.
enum class ServoFaultMode {
  kNone,
  kDead,   // unpowered (a broken supply wire or burnt driver): no drive, no current, the gear
           // train's friction stays; pulses are ignored
  kStuck,  // the gear train jammed at its angle at fault time: a bounded stiff hold; the motor,
           // stalled behind the jam, still draws the current its position loop asks for
  kWeak,   // winding path resistance R / torque_scale (a burnt winding, worn brushes, a bad
           // connector): stall torque and stall current scale by torque_scale, no-load speed stays
};

/// Mutable state of one servo.
struct ServoState {
  bool has_signal = false;  // false before the first pulse or after a 0 pulse: motor off, coasting
  int pulse_counts = 0;     // PCA9685 OFF count of the last frame
  float pulse_us = 0;       // pulse width the servo saw in the last frame [us]
  double target_rad = 0;    // servo-space target from the last pulse [rad]
  double energy_J = 0;      // electrical energy drawn since the start [J]
  ServoFaultMode fault = ServoFaultMode::kNone;
  double fault_torque_scale = 1.0;  // kWeak: fraction of the stall torque left, (0, 1)
  double stuck_angle_rad = 0;       // kStuck: servo-space angle of the jam [rad]
};

/// What one physics step of a servo produces.
struct ServoOutput {
  double torque_Nm = 0;            // at the output shaft, servo space, + raises the servo angle
  double current_A = 0;            // drawn from the supply: idle + motor share (< 0 regenerating)
  double motor_current_A = 0;      // through the winding [A]
  double target_rad = 0;           // servo-space target [rad]
  double drive = 0;                // duty -1..1 (position loop output)
  double damping_Nms_per_rad = 0;  // -d torque / d velocity at this point (for implicit use)
};

/// Applies one PWM frame (call at the frame rate, 50 Hz). A pulse that quantizes to 0
/// counts, is negative or non-finite means no signal: the servo stops driving.
void servo_set_pulse(const ServoParams& p, ServoState& s, float pulse_us);

/// Puts the servo into a fault mode (kNone: healthy again). `angle_rad` is the servo's
/// angle now (the jam angle for kStuck); `torque_scale` in (0, 1] is used by kWeak.
void servo_set_fault(ServoState& s, ServoFaultMode mode, double angle_rad, double torque_scale = 1.0);

/// One physics step: the servo's torque for the current servo angle and velocity and the
/// supply voltage at its terminals. Allocates nothing.
ServoOutput servo_step(const ServoParams& p, ServoState& s, double angle_rad, double velocity_radps, double supply_V,
                       double dt_s);

}  // namespace hyperdog::sim
