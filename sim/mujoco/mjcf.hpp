#pragma once
// The model file as MuJoCo's MJCF text: the same links, joints and collision shapes the twin
// builds into Bullet, with MuJoCo equivalents of the <twin> element's servos and paw springs
// (sim/mujoco/README.md: what matches, what differs and why). Text only: this file needs no
// MuJoCo header, so the writer is testable and the text inspectable with MuJoCo's own tools.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sim/model/loaded_model.hpp"

namespace hyperdog::sim {

/// The MuJoCo settings the MJCF carries (README: why each is a fair match of the twin's world).
struct MjcfOptions {
  double timestep_s = 0.001;                                    // the twin's physics step
  Eigen::Vector3d gravity_mps2 = Eigen::Vector3d(0, 0, -9.81);  // WorldParams' gravity
  double ground_friction = 1.0;                                 // the scenario's ground coefficient
  double robot_friction = 1.0;                                  // the scenario's robot coefficient
  std::string solver = "PGS";                                   // PGS, CG or Newton
  int iterations = 10;                                          // solver iterations per step, at most
  double tolerance = 1e-8;                                      // solver early exit
  std::string cone = "elliptic";                                // Bullet's implicit friction cone
  double contact_timeconst_s = 0.005;                           // dt / ERP 0.2: Bullet's correction rate
  double limit_timeconst_s = 0.002;                             // joint limits, as stiff as MuJoCo allows at 1 ms
  // The joints' and servos' Coulomb friction as MuJoCo's frictionloss (constraint rows); false:
  // none in the MJCF, the benchmark's drive applies the twin's explicit law instead.
  bool friction_loss = false;
  double servo_gain_scale = 1.0;                                // times the servos' kp and kv (0: switched off)
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();  // root body's pose in the file
  // Not empty: a keyframe "start" with base_pose and these joint positions (per ModelSpec
  // joint [rad or m]), for MuJoCo's own tools.
  std::vector<double> start_joints;
};

/// What was written.
struct Mjcf {
  std::string xml;                 // the <mujoco> document
  int moving_joints = 0;           // hinge and slide joints written (dof = 6 + this)
  int servo_actuators = 0;         // position-servo actuators written
  std::vector<std::string> notes;  // what the file leaves out (e.g. mesh collisions), one line each
};

/// Writes the model as MJCF. With a <twin> element: one position actuator per servo (the knee
/// servo on a fixed tendon upper + knee), the paw springs as joint stiffness, damping and
/// limits. Throws ModelError when the model cannot be expressed (e.g. a paw joint that is not
/// prismatic).
Mjcf write_mjcf(const LoadedModel& model, const MjcfOptions& options = {});

/// The MuJoCo name of the position actuator of a servo on `joint`.
std::string mjcf_servo_actuator_name(const std::string& joint);

}  // namespace hyperdog::sim
