#pragma once
// The HyperDog's actuators and sensors around a Robot: twelve servo models driven by PWM
// pulses (through the knee linkage), four paw spring-dampers, the battery, the IMU, the
// servo potentiometers and current sensors. One instance per run; all parameters from the
// model file's <twin> element.
//
// Per physics step:  apply_actuators() -> World::step() -> update_sensors()
// At the PWM frame rate (50 Hz):  set_pulses()

#include <array>
#include <cstdint>

#include "hyperdog/controller/controller.hpp"
#include "sim/actuators/battery.hpp"
#include "sim/actuators/paw_spring.hpp"
#include "sim/actuators/servo.hpp"
#include "sim/model/twin_spec.hpp"
#include "sim/physics/world.hpp"
#include "sim/sensors/imu.hpp"
#include "sim/sensors/servo_feedback.hpp"

namespace hyperdog::sim {

/// Constant parameters of the twin's actuators and sensors, and where they sit in the model.
struct TwinParams {
  std::array<ServoParams, kNumServos> servo;  // per channel
  std::array<int, kNumServos> servo_joint{};  // channel -> joint space joint (ModelSpec index)
  std::array<PawParams, kNumLegs> paw;
  std::array<int, kNumLegs> paw_joint{};  // ModelSpec joint index
  std::array<int, kNumLegs> paw_link{};   // ModelSpec link index
  BatteryParams battery;
  ElectronicsParams electronics;  // the pack's load besides the servos
  ImuParams imu;
  std::array<PotParams, kNumServos> pot;
  CurrentSensorParams current_sensor;
  double dt_s = 0.001;  // physics step [s]
};

/// The IMU model's reading as the controller's input (attitude, body rates, specific force).
controller::Imu controller_imu(const ImuReading& reading);

/// Builds the parameters; throws ModelError when the <twin> element names joints or links
/// the URDF does not have.
TwinParams make_twin_params(const ModelSpec& model, const TwinSpec& twin, const WorldParams& world);

/// What the twin's parts did in the last step (telemetry, expectations, energy).
struct TwinReadout {
  std::array<double, kNumServos> pulse_us{};         // last PWM frame seen [us]
  std::array<double, kNumServos> target_rad{};       // servo-space target [rad]
  std::array<double, kNumServos> angle_rad{};        // true servo-space angle [rad]
  std::array<double, kNumServos> torque_Nm{};        // servo output torque [N·m]
  std::array<double, kNumServos> current_A{};        // supply current [A]
  std::array<double, kNumServos> joint_torque_Nm{};  // generalized force on each channel's joint [N·m]
  std::array<double, kNumLegs> paw_compression_m{};
  std::array<double, kNumLegs> paw_force_N{};        // spring unit's outward force [N]
  std::array<double, kNumLegs> paw_joint_force_N{};  // generalized force on the paw joint [N]
  std::array<double, kNumLegs> contact_force_N{};    // ground truth: normal contact force [N]
  double battery_V = 0;                              // terminal voltage [V]
  double battery_soc = 1;
  double battery_current_A = 0;      // pack current: servos + electronics [A]
  double electronics_current_A = 0;  // the electronics' share of it [A]
  double energy_J = 0;               // drawn from the battery since the start [J]
  double electronics_energy_J = 0;   // the electronics' share of it [J]
};

class HyperdogTwin {
 public:
  HyperdogTwin(const TwinParams& params, Robot& robot, uint64_t seed);

  /// Applies one PWM frame: a pulse per channel [us]; 0 or non-finite = output off.
  void set_pulses(const std::array<float, kNumServos>& pulse_us);
  /// Servo torques (at the battery's voltage) and paw spring forces for the next step.
  void apply_actuators();
  /// Battery, sensors and readout after a step.
  void update_sensors();

  /// Puts a servo channel into a fault mode from the next step on (kNone: healthy again);
  /// kStuck jams it at its present servo-space angle, kWeak keeps `torque_scale` (0, 1) of
  /// its stall torque. Throws std::out_of_range for a channel outside 0..11.
  void set_servo_fault(int channel, ServoFaultMode mode, double torque_scale = 1.0);
  /// Puts the IMU into a fault mode from its next sample on (mode kNone: healthy again).
  void set_imu_fault(const ImuFaultParams& fault);

  /// The controller's view of the sensors (noisy, quantized, sampled at their rates).
  const controller::Sensors& sensors() const { return sensors_; }
  const TwinReadout& readout() const { return readout_; }
  const TwinParams& params() const { return params_; }

 private:
  const TwinParams params_;
  Robot& robot_;
  std::array<ServoState, kNumServos> servo_{};
  BatteryState battery_;
  ImuState imu_;
  std::array<SensorNoiseState, kNumServos> pot_{};
  std::array<SensorNoiseState, kNumServos> current_{};
  Eigen::Vector3d last_velocity_ = Eigen::Vector3d::Zero();  // base, for the IMU's acceleration
  double supply_V_ = 0;                                      // terminal voltage for the next step
  controller::Sensors sensors_{};
  TwinReadout readout_{};
};

/// A paw spring on a prismatic joint of a robot: the joint's lower limit moves out of the way
/// (the spring law's own preload stop holds the paw; a rigid limit there, with the preload
/// pressing a light paw into it, makes the contact solver chatter), the URDF's upper limit
/// stays the rigid hard stop.
void release_preload_stop(Robot& robot, int paw_joint);
/// Applies the paw law for the joint's current state; returns the force it applied.
PawForce apply_paw_spring(const PawParams& p, Robot& robot, int paw_joint);

}  // namespace hyperdog::sim
