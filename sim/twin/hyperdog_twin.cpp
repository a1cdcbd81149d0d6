// The HyperDog's actuators and sensors around a Robot.

#include "sim/twin/hyperdog_twin.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/actuators/actuator_params.hpp"
#include "sim/actuators/linkage.hpp"
#include "sim/model/model_error.hpp"

namespace hyperdog::sim {
namespace {

// How far beyond the preload stop the paw joint may go before a rigid limit catches it [m].
constexpr double kPawStopMargin_m = 0.02;

int joint_index(const ModelSpec& m, const std::string& name, const SpecSource& where) {
  const int j = m.find_joint(name);
  if (j < 0) throw ModelError(where.prefix() + ": joint '" + name + "' is not in the URDF");
  return j;
}

}  // namespace

controller::Imu controller_imu(const ImuReading& imu) {
  controller::Imu ci;
  ci.roll_rad = static_cast<float>(imu.roll_rad);
  ci.pitch_rad = static_cast<float>(imu.pitch_rad);
  ci.yaw_rad = static_cast<float>(imu.yaw_rad);
  for (int i = 0; i < 3; ++i) {
    ci.gyro_radps[i] = static_cast<float>(imu.gyro_body_radps[i]);
    ci.accel_mps2[i] = static_cast<float>(imu.accel_body_mps2[i]);
  }
  ci.valid = true;
  return ci;
}

TwinParams make_twin_params(const ModelSpec& m, const TwinSpec& twin, const WorldParams& world) {
  TwinParams p;
  p.dt_s = world.timestep_s;
  p.servo = servo_params_from(twin);
  for (int c = 0; c < kNumServos; ++c) {
    p.servo_joint[c] = joint_index(m, twin.servos[c].joint, twin.servos[c].source);
    p.pot[c] = pot_params_from(twin.type_of(twin.servos[c]));
  }
  for (int l = 0; l < kNumLegs; ++l) {
    const PawSpec& paw = twin.paws[l];
    p.paw_joint[l] = joint_index(m, paw.joint, paw.source);
    if (m.joints[p.paw_joint[l]].type != JointType::kPrismatic)
      throw ModelError(paw.source.prefix() + ": joint '" + paw.joint + "' must be prismatic");
    p.paw_link[l] = m.joints[p.paw_joint[l]].child_link;
    // The stop and damping caps use the paw's reduced mass against the lower leg it slides in
    // (what the joint's acceleration sees when the leg is light), not the paw's own mass.
    const double m_paw = m.links[p.paw_link[l]].mass_kg;
    const double m_leg = m.links[m.joints[p.paw_joint[l]].parent_link].mass_kg;
    p.paw[l] = paw_params_from(paw, m_paw * m_leg / (m_paw + m_leg), p.dt_s);
  }
  p.battery = battery_params_from(twin.battery);
  p.electronics = electronics_params_from(twin.electronics);
  p.imu = imu_params_from(twin.imu, p.dt_s, world.gravity_mps2);
  p.current_sensor = current_sensor_params_from(twin.current_sensor);
  return p;
}

void release_preload_stop(Robot& robot, int paw_joint) {
  const JointSpec& paw = robot.model().joints[paw_joint];
  robot.set_joint_limits(paw_joint, paw.lower - kPawStopMargin_m, paw.upper);
}

PawForce apply_paw_spring(const PawParams& p, Robot& robot, int paw_joint) {
  const PawForce f = paw_force(p, robot.joint_position(paw_joint), robot.joint_velocity(paw_joint));
  robot.add_joint_torque(paw_joint, f.joint_force_N);
  return f;
}

HyperdogTwin::HyperdogTwin(const TwinParams& params, Robot& robot, uint64_t seed)
    : params_(params), robot_(robot), battery_(battery_initial_state(params.battery)), imu_(imu_initial_state(seed)) {
  for (int c = 0; c < kNumServos; ++c) {
    pot_[c] = pot_initial_state(seed, c);
    current_[c] = current_sensor_initial_state(seed, c);
  }
  supply_V_ = battery_terminal_V(params_.battery, battery_, 0.0);
  for (int l = 0; l < kNumLegs; ++l) release_preload_stop(robot_, params_.paw_joint[l]);
  last_velocity_ = robot_.base_linear_velocity();
  update_sensors();
}

void HyperdogTwin::set_pulses(const std::array<float, kNumServos>& pulse_us) {
  for (int c = 0; c < kNumServos; ++c) servo_set_pulse(params_.servo[c], servo_[c], pulse_us[c]);
}

void HyperdogTwin::set_servo_fault(int channel, ServoFaultMode mode, double torque_scale) {
  if (channel < 0 || channel >= kNumServos) throw std::out_of_range("servo channel " + std::to_string(channel));
  // The servo-space angle now (the knee servo's is upper + knee): where a jam holds it.
  ServoVec12d q{};
  for (int c = 0; c < kNumServos; ++c) q[c] = robot_.joint_position(params_.servo_joint[c]);
  servo_set_fault(servo_[channel], mode, servo_from_joint(q)[channel], torque_scale);
}

void HyperdogTwin::set_imu_fault(const ImuFaultParams& fault) {
  imu_.fault = fault;
}

void HyperdogTwin::apply_actuators() {
  // Servo space state through the knee linkage.
  ServoVec12d q{}, qd{};
  for (int c = 0; c < kNumServos; ++c) {
    q[c] = robot_.joint_position(params_.servo_joint[c]);
    qd[c] = robot_.joint_velocity(params_.servo_joint[c]);
  }
  const ServoVec12d s = servo_from_joint(q), sd = servo_from_joint(qd);

  // Servo torques at the battery's terminal voltage, back to joint space by virtual work.
  ServoVec12d tau{};
  double total_current_A = 0.0;
  for (int c = 0; c < kNumServos; ++c) {
    const ServoOutput o = servo_step(params_.servo[c], servo_[c], s[c], sd[c], supply_V_, params_.dt_s);
    tau[c] = o.torque_Nm;
    total_current_A += o.current_A;
    readout_.target_rad[c] = o.target_rad;
    readout_.torque_Nm[c] = o.torque_Nm;
    readout_.current_A[c] = o.current_A;
    readout_.angle_rad[c] = s[c];
    readout_.pulse_us[c] = servo_[c].pulse_us;
  }
  const ServoVec12d joint_tau = joint_torque_from_servo(tau);
  for (int c = 0; c < kNumServos; ++c) {
    robot_.add_joint_torque(params_.servo_joint[c], joint_tau[c]);
    readout_.joint_torque_Nm[c] = joint_tau[c];
  }

  // Paw spring-dampers: the whole force law, stops included, explicitly (paw_spring.hpp).
  for (int l = 0; l < kNumLegs; ++l) {
    const PawForce f = apply_paw_spring(params_.paw[l], robot_, params_.paw_joint[l]);
    readout_.paw_compression_m[l] = robot_.joint_position(params_.paw_joint[l]);
    readout_.paw_force_N[l] = f.spring_N;
    readout_.paw_joint_force_N[l] = f.joint_force_N;
  }

  // The battery delivers this step's current, the servos' and the electronics' (constant
  // power through the regulators at this step's voltage); its voltage feeds the next step
  // (1 ms lag).
  const double electronics_A = electronics_current_A(params_.electronics, supply_V_);
  const double pack_A = total_current_A + electronics_A;
  readout_.battery_current_A = pack_A;
  readout_.electronics_current_A = electronics_A;
  readout_.battery_V = supply_V_;
  readout_.energy_J += supply_V_ * pack_A * params_.dt_s;
  readout_.electronics_energy_J += supply_V_ * electronics_A * params_.dt_s;
  supply_V_ = battery_step(params_.battery, battery_, pack_A, params_.dt_s);
  readout_.battery_soc = battery_.soc;
}

void HyperdogTwin::update_sensors() {
  // IMU: true attitude, body rates and the base's acceleration over the last step.
  const Eigen::Isometry3d pose = robot_.base_pose();
  const Eigen::Vector3d v = robot_.base_linear_velocity();
  ImuTruth truth;
  truth.orientation_world_body = Eigen::Quaterniond(pose.linear());
  truth.angular_velocity_body_radps = pose.linear().transpose() * robot_.base_angular_velocity();
  truth.linear_acceleration_world_mps2 = (v - last_velocity_) / params_.dt_s;
  last_velocity_ = v;
  sensors_.imu = controller_imu(imu_step(params_.imu, imu_, truth));

  // Potentiometers (servo space) and current sensors.
  ServoVec12d q{};
  for (int c = 0; c < kNumServos; ++c) q[c] = robot_.joint_position(params_.servo_joint[c]);
  const ServoVec12d s = servo_from_joint(q);
  for (int c = 0; c < kNumServos; ++c) {
    sensors_.servo_angle_rad[c] = static_cast<float>(pot_read(params_.pot[c], pot_[c], s[c]));
    sensors_.servo_current_A[c] =
        static_cast<float>(current_sensor_read(params_.current_sensor, current_[c], readout_.current_A[c]));
  }
  // Ground truth contact for tests and expectations.
  for (int l = 0; l < kNumLegs; ++l) readout_.contact_force_N[l] = robot_.contact_force(params_.paw_link[l]).z();
}

}  // namespace hyperdog::sim
