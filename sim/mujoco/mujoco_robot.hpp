#pragma once
// An MJCF from write_mjcf loaded into MuJoCo (mjModel + mjData), with the model file's joint
// and servo names mapped to MuJoCo's addresses: the state read and set per ModelSpec joint,
// the servo targets set per channel.

#include <array>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Geometry>

#include "sim/model/loaded_model.hpp"

namespace hyperdog::sim {

class MujocoRobot {
 public:
  /// Loads MJCF text through MuJoCo's virtual file system (no file written); `model` is the
  /// file it was written from. Throws std::runtime_error with MuJoCo's message, or naming a
  /// joint or servo the MJCF lacks.
  MujocoRobot(const std::string& mjcf_xml, const LoadedModel& model);
  ~MujocoRobot();
  MujocoRobot(const MujocoRobot&) = delete;
  MujocoRobot& operator=(const MujocoRobot&) = delete;

  const mjModel* model() const { return m_; }
  mjData* data() { return d_; }
  const mjData* data() const { return d_; }

  /// Base pose, joint positions per ModelSpec joint (fixed joints ignored), velocities zero,
  /// time zero; then mj_forward.
  void set_state(const Eigen::Isometry3d& base_pose, const std::vector<double>& q_by_joint);
  /// One mj_step.
  void step() { mj_step(m_, d_); }

  double time_s() const { return d_->time; }
  double joint_position(int joint) const { return d_->qpos[qpos_[joint]]; }
  double joint_velocity(int joint) const { return d_->qvel[dof_[joint]]; }
  Eigen::Isometry3d base_pose() const;
  Eigen::Vector3d base_linear_velocity_world() const;  // [m/s]
  Eigen::Vector3d base_angular_velocity_body() const;  // [rad/s], in the base frame

  /// A generalized force on a joint for the next step [N·m or N] (mjData's qfrc_applied).
  void set_joint_force(int joint, double force) { d_->qfrc_applied[dof_[joint]] = force; }

  /// Whether the MJCF has a position actuator per servo of the <twin> element.
  bool has_servos() const { return has_servos_; }
  /// A servo's servo-space target [rad] (the knee servo's is upper + knee).
  void set_servo_target(int channel, double target_rad) { d_->ctrl[actuator_[channel]] = target_rad; }
  /// Every servo actuator on or off (MuJoCo's actuation flag): off, the joints move freely.
  void set_servos_powered(bool on) {
    if (on)
      m_->opt.disableflags &= ~mjDSBL_ACTUATION;
    else
      m_->opt.disableflags |= mjDSBL_ACTUATION;
  }
  /// A servo's output torque in the last step [N·m].
  double servo_torque_Nm(int channel) const { return d_->actuator_force[actuator_[channel]]; }

 private:
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  int base_qpos_ = 0, base_dof_ = 0;
  std::vector<int> qpos_, dof_;             // per ModelSpec joint; -1 for fixed joints
  std::array<int, kNumServos> actuator_{};  // per servo channel
  bool has_servos_ = false;
};

}  // namespace hyperdog::sim
