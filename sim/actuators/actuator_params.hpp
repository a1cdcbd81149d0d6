#pragma once
// Builders: the model's <twin> element (TwinSpec) -> the actuator models' SI parameters.
// Call once at load; the results are the const Params of the run.

#include <array>

#include "sim/actuators/battery.hpp"
#include "sim/actuators/paw_spring.hpp"
#include "sim/actuators/pwm.hpp"
#include "sim/actuators/servo.hpp"
#include "sim/model/twin_spec.hpp"

namespace hyperdog::sim {

/// PCA9685 timing from <pwm>.
PwmParams pwm_params_from(const PwmSpec& spec);

/// One servo from its <servo>, its <servo_type> and <pwm>: degrees -> radians, the motor
/// constants derived from stall torque and no-load speed (derive_motor_constants).
ServoParams servo_params_from(const ServoTypeSpec& type, const ServoSpec& servo, const PwmSpec& pwm);

/// All 12 servos, index = channel.
std::array<ServoParams, kNumServos> servo_params_from(const TwinSpec& spec);

/// The battery from <battery>.
BatteryParams battery_params_from(const BatterySpec& spec);

/// The electronics' loads from <electronics>.
ElectronicsParams electronics_params_from(const ElectronicsSpec& spec);

// paw_params_from(const PawSpec&, effective_mass_kg, dt_s): see sim/actuators/paw_spring.hpp.

}  // namespace hyperdog::sim
