#pragma once
// The twin's drive on a MuJoCo robot, for the side-by-side benchmark: what ScenarioSim::step
// does around its Bullet step, with MuJoCo's position actuators in place of the servo models.
// Per step: the controller (every control period) from the gamepad script and the sensors,
// or the hold's targets; the PWM frame (every 20 ms) through the PCA9685 and the servos'
// calibration into servo-space targets (the actuators' ctrl); mj_step; then the same IMU,
// potentiometer and current-sensor models on MuJoCo's state.

#include <array>
#include <memory>
#include <vector>

#include "hyperdog/controller/controller.hpp"
#include "sim/mujoco/mujoco_robot.hpp"
#include "sim/run/scenario_sim.hpp"

namespace hyperdog::sim {

class MujocoDrive {
 public:
  /// The drive of the twin `twin` (just built, at its initial state: its parameters, rates,
  /// gamepad script, hold targets) on `robot`, which it sets to the twin's initial state.
  /// `explicit_friction`: the twin's Coulomb friction laws (joints, servo gears) applied as
  /// forces every step, for an MJCF written without frictionloss.
  MujocoDrive(const ScenarioSim& twin, MujocoRobot& robot, bool explicit_friction = true);

  /// One physics step with everything that is due in it.
  void step();
  /// The hold's joint-space targets per ModelSpec joint (a servo hold; the controller ignores them).
  std::vector<double>& hold_target() { return hold_target_; }
  /// The controller's last output; null for a hold.
  const controller::ControllerOutput* controller_output() const { return controller_ ? &output_ : nullptr; }

 private:
  void run_controller();
  void set_pulses(const std::array<float, kNumServos>& pulse_us);
  void update_sensors();
  void apply_friction();

  MujocoRobot& robot_;
  const Scenario& scenario_;
  const TwinParams twin_;
  TickRates rates_;
  std::array<controller::ServoCalibration, kNumServos> calibration_{};
  std::vector<double> hold_target_;
  // Explicit friction (empty: none applied), per ModelSpec joint.
  std::vector<double> joint_friction_;  // the URDF's Coulomb friction [N·m or N]
  std::vector<bool> moving_;            // not a fixed joint
  std::vector<double> joint_force_;     // this step's friction force [N·m or N]
  // The controller (controller drive only).
  std::unique_ptr<controller::ControllerParams> controller_;
  controller::ControllerState state_{};
  controller::ControllerInput input_{};
  controller::ControllerOutput output_{};
  // Servo command path and sensors.
  std::array<ServoState, kNumServos> servo_{};
  ImuState imu_;
  std::array<SensorNoiseState, kNumServos> pot_{}, current_{};
  Eigen::Vector3d last_velocity_ = Eigen::Vector3d::Zero();
  controller::Sensors sensors_{};
  int64_t step_ = 0;
};

}  // namespace hyperdog::sim
