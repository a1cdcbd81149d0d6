// The twin's drive on a MuJoCo robot.

#include "sim/app/mujoco_drive.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hyperdog/controller/servo_map.hpp"
#include "sim/actuators/linkage.hpp"

namespace hyperdog::sim {
namespace {

// The joints' Coulomb friction is regularized below this speed, as sim/physics/world.cpp does.
constexpr double kJointFrictionRegularization_radps = 0.02;

}  // namespace

MujocoDrive::MujocoDrive(const ScenarioSim& twin, MujocoRobot& robot, bool explicit_friction)
    : robot_(robot),
      scenario_(twin.scenario()),
      twin_(twin.twin() ? twin.twin()->params() : throw std::invalid_argument("MuJoCo drive: the run has no twin")),
      rates_(twin.rates()),
      hold_target_(twin.hold().target),
      imu_(imu_initial_state(scenario_.seed)) {
  if (!robot_.has_servos()) throw std::invalid_argument("MuJoCo drive: the MJCF has no servo actuators");
  if (!twin.controller_params()) throw std::invalid_argument("MuJoCo drive: the run has no controller parameters");
  calibration_ = twin.controller_params()->servo;
  if (explicit_friction) {
    for (const JointSpec& j : twin.model().joints) {
      moving_.push_back(j.type != JointType::kFixed);
      joint_friction_.push_back(moving_.back() ? j.friction : 0.0);
    }
    joint_force_.assign(joint_friction_.size(), 0.0);
  }
  if (twin.controller_output()) {
    controller_ = std::make_unique<controller::ControllerParams>(*twin.controller_params());
    controller::init(*controller_, state_);
  }
  for (int c = 0; c < kNumServos; ++c) {
    pot_[c] = pot_initial_state(scenario_.seed, c);
    current_[c] = current_sensor_initial_state(scenario_.seed, c);
  }
  // The twin's initial state: base pose and every joint.
  std::vector<double> q(twin.model().joints.size());
  for (size_t j = 0; j < q.size(); ++j) q[j] = twin.robot().joint_position(static_cast<int>(j));
  robot_.set_state(twin.robot().base_pose(), q);
  robot_.set_servos_powered(false);
  last_velocity_ = robot_.base_linear_velocity_world();
  update_sensors();
}

void MujocoDrive::run_controller() {
  const double t = static_cast<double>(step_) * scenario_.timestep_s;
  input_.time_us = static_cast<uint64_t>(step_) * rates_.dt_us;
  input_.gamepad_message = step_ % rates_.message_steps == 0 && !scenario_.gamepad.link_down(t);
  if (input_.gamepad_message) input_.gamepad = scenario_.gamepad.state_at(t);
  input_.sensors = sensors_;
  controller::step(*controller_, state_, input_, output_);
}

// One PWM frame: the PCA9685's counts and each servo's calibration give its target; a servo
// without signal goes limp (MuJoCo: all actuators off while none has a signal).
void MujocoDrive::set_pulses(const std::array<float, kNumServos>& pulse_us) {
  bool any = false;
  for (int c = 0; c < kNumServos; ++c) {
    servo_set_pulse(twin_.servo[c], servo_[c], pulse_us[c]);
    if (!servo_[c].has_signal) continue;
    robot_.set_servo_target(c, servo_[c].target_rad);
    any = true;
  }
  robot_.set_servos_powered(any);
}

void MujocoDrive::step() {
  if (controller_ && step_ % rates_.control_steps == 0) run_controller();
  if (step_ >= rates_.pwm_phase_steps && (step_ - rates_.pwm_phase_steps) % rates_.pwm_steps == 0) {
    std::array<float, kNumServos> pulse{};
    if (controller_) {
      if (output_.servos_enabled) pulse = output_.pulse_us;
    } else {
      // The servo hold: joint-space targets -> servo space -> pulses, as ScenarioSim does.
      std::array<float, kNumServos> joint{};
      for (int c = 0; c < kNumServos; ++c) joint[c] = static_cast<float>(hold_target_[twin_.servo_joint[c]]);
      const std::array<float, kNumServos> servo = controller::servo_from_joint(joint);
      for (int c = 0; c < kNumServos; ++c) pulse[c] = controller::pulse_us_from_servo_angle(calibration_[c], servo[c]);
    }
    set_pulses(pulse);
  }
  if (!joint_friction_.empty()) apply_friction();
  robot_.step();
  update_sensors();
  ++step_;
}

// The twin's friction laws on MuJoCo's velocities, explicitly: each joint's regularized Coulomb
// friction (World::step) and each servo's gear friction in servo space, through the knee
// linkage (servo_step).
void MujocoDrive::apply_friction() {
  std::fill(joint_force_.begin(), joint_force_.end(), 0.0);
  for (size_t j = 0; j < joint_friction_.size(); ++j) {
    const double qd = moving_[j] ? robot_.joint_velocity(static_cast<int>(j)) : 0.0;
    joint_force_[j] = -joint_friction_[j] * std::clamp(qd / kJointFrictionRegularization_radps, -1.0, 1.0);
  }
  ServoVec12d qd{}, tau{};
  for (int c = 0; c < kNumServos; ++c) qd[c] = robot_.joint_velocity(twin_.servo_joint[c]);
  const ServoVec12d w = servo_from_joint(qd);
  for (int c = 0; c < kNumServos; ++c) {
    const ServoParams& p = twin_.servo[c];
    tau[c] = -p.gear_friction_Nm * w[c] / (std::abs(w[c]) + p.friction_smoothing_radps);
  }
  const ServoVec12d q_tau = joint_torque_from_servo(tau);
  for (int c = 0; c < kNumServos; ++c) joint_force_[twin_.servo_joint[c]] += q_tau[c];
  for (size_t j = 0; j < joint_force_.size(); ++j)
    if (moving_[j]) robot_.set_joint_force(static_cast<int>(j), joint_force_[j]);
}

// The twin's sensor models on MuJoCo's state (HyperdogTwin::update_sensors).
void MujocoDrive::update_sensors() {
  const Eigen::Isometry3d pose = robot_.base_pose();
  const Eigen::Vector3d v = robot_.base_linear_velocity_world();
  ImuTruth truth;
  truth.orientation_world_body = Eigen::Quaterniond(pose.linear());
  truth.angular_velocity_body_radps = robot_.base_angular_velocity_body();
  truth.linear_acceleration_world_mps2 = (v - last_velocity_) / twin_.dt_s;
  last_velocity_ = v;
  sensors_.imu = controller_imu(imu_step(twin_.imu, imu_, truth));

  // Potentiometers in servo space; current: idle plus the actuator torque's motor current.
  ServoVec12d q{};
  for (int c = 0; c < kNumServos; ++c) q[c] = robot_.joint_position(twin_.servo_joint[c]);
  const ServoVec12d s = servo_from_joint(q);
  for (int c = 0; c < kNumServos; ++c) {
    const ServoParams& p = twin_.servo[c];
    const double current_A = p.idle_current_A + robot_.servo_torque_Nm(c) / p.torque_constant_Nm_per_A;
    sensors_.servo_angle_rad[c] = static_cast<float>(pot_read(twin_.pot[c], pot_[c], s[c]));
    sensors_.servo_current_A[c] = static_cast<float>(current_sensor_read(twin_.current_sensor, current_[c], current_A));
  }
}

}  // namespace hyperdog::sim
