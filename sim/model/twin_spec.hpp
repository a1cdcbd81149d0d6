#pragma once
// The <twin> extension element of the model file, parsed and validated into plain structs.
//
// Schema: models/README.md ("The <twin> extension element"). A TwinSpec that exists is
// complete and consistent; every problem is a ModelError whose what() reads
// `FILE:LINE: element <servo joint="FR_hip_joint">: attribute 'us_per_deg' ...`.
// Numbers keep the file's units (degrees where the attribute says _deg); the builders in
// sim/actuators/ and sim/sensors/ convert them into the models' SI parameters.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hyperdog/controller/robot_layout.hpp"
#include "sim/model/model_error.hpp"

namespace hyperdog::sim {

// The robot's layout (hyperdog/controller/robot_layout.hpp): legs FR, FL, BR, BL; servo
// channel = 3 * leg + k, k = 0 hip, 1 upper leg, 2 knee.
using controller::kNumLegs;
inline constexpr int kServosPerLeg = controller::kJointsPerLeg;
inline constexpr int kNumServos = controller::kNumJoints;

/// The file's _deg attributes -> radians.
inline constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

/// Where an element of the <twin> came from; prefixes errors raised after parsing.
struct SpecSource {
  std::string file;     // model file path as given
  int line = 0;         // 1-based line of the element
  std::string element;  // e.g. <servo joint="FR_hip_joint">

  /// "FILE:LINE: element <...>"
  std::string prefix() const;
};

/// Throws ModelError with what() = "<source.prefix()>: <message>".
[[noreturn]] void throw_model_error(const SpecSource& source, std::string_view message);

/// <servo_type>: one RC servo model.
struct ServoTypeSpec {
  SpecSource source;
  std::string name;
  double stall_torque_Nm = 0;            // at nominal_voltage_V, output shaft
  double no_load_speed_s_per_60deg = 0;  // at nominal_voltage_V
  double nominal_voltage_V = 0;
  double idle_current_A = 0;   // electronics, drawn whenever powered
  double current_limit_A = 0;  // optional motor current clamp (paper's 2.5 A)
  bool current_limit_enabled = false;
  double deadband_deg = 0;          // no drive for |error| below it
  double full_drive_error_deg = 0;  // full drive for |error| above it
  double gear_friction_Nm = 0;      // Coulomb friction at the output
  double pot_resolution_deg = 0;    // feedback potentiometer step
  double pot_noise_deg = 0;         // optional (default 0): feedback noise, 1 sigma
  double mass_kg = 0;
};

/// <pwm>: the PWM driver between the MCU and the servos.
struct PwmSpec {
  SpecSource source;
  std::string chip;  // "PCA9685" (the only one modelled)
  double oscillator_Hz = 0;
  double frequency_Hz = 0;
  int resolution_counts = 0;  // counts per period (4096 for 12 bit)
};

/// How a servo's angle relates to its joint's angle.
enum class Linkage {
  kDirect,  // servo angle = joint angle
  kKnee,    // servo angle = upper_joint angle + joint angle
};

/// <servo>: one actuated joint's servo and its calibration, in servo space.
struct ServoSpec {
  SpecSource source;
  std::string joint;
  std::string type;     // a ServoTypeSpec::name
  int type_index = -1;  // index into TwinSpec::servo_types
  int channel = -1;     // PCA9685 channel, 0..15
  Linkage linkage = Linkage::kDirect;
  std::string upper_joint;  // kKnee only
  double center_us = 0;     // pulse at center_deg
  double us_per_deg = 0;    // > 0
  double center_deg = 0;    // servo angle at center_us
  int direction = 1;        // +1 or -1
  double min_us = 0;        // pulse clamp
  double max_us = 0;
};

/// <paw>: the spring-damper on one paw joint.
struct PawSpec {
  SpecSource source;
  std::string joint;
  double preload_N = 0;
  double stiffness_N_per_m = 0;
  double travel_m = 0;
  double damping_Ns_per_m = 0;
  double stop_stiffness_N_per_m = 0;
};

/// <battery>: the pack feeding the servos and the electronics.
struct BatterySpec {
  SpecSource source;
  double capacity_Ah = 0;
  double full_V = 0;   // open-circuit voltage at SOC 1
  double empty_V = 0;  // open-circuit voltage at SOC 0
  double internal_resistance_ohm = 0;
  double initial_soc = 0;  // 0..1
  double cutoff_V = 0;     // terminal voltage at which the pack's protection cuts off
};

/// <electronics>: the loads besides the servos, at the regulators' outputs, and the
/// regulators' efficiency.
struct ElectronicsSpec {
  SpecSource source;
  double computer_W = 0;
  double mcu_W = 0;
  double peripherals_W = 0;
  double regulator_efficiency = 0;  // (0, 1]
};

/// <imu>: the body IMU.
struct ImuSpec {
  SpecSource source;
  std::string link;
  double rate_Hz = 0;
  double accel_noise_mps2 = 0;       // 1 sigma per axis per sample
  double gyro_noise_radps = 0;       // 1 sigma per axis per sample
  double orientation_noise_rad = 0;  // 1 sigma per Euler angle per sample
};

/// <current_sensor>: one per servo, all alike.
struct CurrentSensorSpec {
  SpecSource source;
  double range_A = 0;  // bipolar full scale: -range_A .. +range_A
  int adc_bits = 0;
  double noise_A = 0;  // 1 sigma per sample
};

/// <leg>: the controller's names for one leg.
struct LegSpec {
  SpecSource source;
  std::string name;  // FR, FL, BR, BL
  std::string hip_joint;
  std::string upper_joint;
  std::string lower_joint;
  std::string paw_joint;
  std::string paw_link;
};

/// <gait>: gait geometry that is not a link length.
struct GaitSpec {
  SpecSource source;
  double neutral_x_front_m = 0;
  double neutral_x_back_m = 0;
};

/// The whole <twin> element. Servos are sorted by channel (channel = 3 * leg + k, so
/// servos[i].channel == i); legs, paws are in the order FR, FL, BR, BL.
struct TwinSpec {
  std::string file;
  int version = 0;
  std::vector<ServoTypeSpec> servo_types;
  PwmSpec pwm;
  std::vector<ServoSpec> servos;  // 12, index = channel
  std::vector<PawSpec> paws;      // 4, leg order
  BatterySpec battery;
  ElectronicsSpec electronics;
  ImuSpec imu;
  CurrentSensorSpec current_sensor;
  std::vector<LegSpec> legs;  // 4, leg order
  GaitSpec gait;

  /// The servo type of a servo.
  const ServoTypeSpec& type_of(const ServoSpec& servo) const { return servo_types[servo.type_index]; }
  /// Index of the servo on that joint, or -1.
  int find_servo(std::string_view joint) const;
};

/// Parses the <twin> element of the URDF file at `path`. Throws ModelError.
TwinSpec parse_twin_spec_file(const std::string& path);

/// Parses the <twin> element of URDF text; `file` names it in error messages.
/// Throws ModelError.
TwinSpec parse_twin_spec_string(std::string_view xml, const std::string& file);

/// The <twin> element of URDF text when the <robot> has one, else empty. Throws ModelError
/// for malformed XML and for a <twin> element that does not validate.
std::optional<TwinSpec> parse_twin_spec_if_present(std::string_view xml, const std::string& file);

}  // namespace hyperdog::sim
