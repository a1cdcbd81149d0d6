// An MJCF loaded into MuJoCo.

#include "sim/mujoco/mujoco_robot.hpp"

#include <cstring>
#include <memory>
#include <stdexcept>

#include "sim/mujoco/mjcf.hpp"

namespace hyperdog::sim {
namespace {

int id_of(const mjModel* m, mjtObj type, const std::string& name, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error(std::string("MJCF: no ") + what + " '" + name + "'");
  return id;
}

}  // namespace

MujocoRobot::MujocoRobot(const std::string& xml, const LoadedModel& file) {
  // The text as the one file of a virtual file system (the struct is ~2 MB: on the heap).
  const auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  constexpr const char* kName = "model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot make the in-memory MJCF file");
  std::memcpy(vfs->filedata[vfs->nfile - 1], xml.data(), xml.size());
  char error[1000] = "";
  m_ = mj_loadXML(kName, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m_) throw std::runtime_error(std::string("MuJoCo: ") + error);
  d_ = mj_makeData(m_);

  // Addresses per ModelSpec joint, the base's free joint, the servos' actuators.
  const ModelSpec& spec = file.spec;
  qpos_.assign(spec.joints.size(), -1);
  dof_.assign(spec.joints.size(), -1);
  try {
    const int base = id_of(m_, mjOBJ_JOINT, spec.links[0].name + "_free", "joint");
    base_qpos_ = m_->jnt_qposadr[base];
    base_dof_ = m_->jnt_dofadr[base];
    for (size_t j = 0; j < spec.joints.size(); ++j) {
      if (spec.joints[j].type == JointType::kFixed) continue;
      const int id = id_of(m_, mjOBJ_JOINT, spec.joints[j].name, "joint");
      qpos_[j] = m_->jnt_qposadr[id];
      dof_[j] = m_->jnt_dofadr[id];
    }
    has_servos_ = file.twin && m_->nu > 0;
    if (has_servos_)
      for (int c = 0; c < kNumServos; ++c)
        actuator_[c] = id_of(m_, mjOBJ_ACTUATOR, mjcf_servo_actuator_name(file.twin->servos[c].joint), "actuator");
  } catch (...) {
    mj_deleteData(d_);
    mj_deleteModel(m_);
    throw;
  }
}

MujocoRobot::~MujocoRobot() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void MujocoRobot::set_state(const Eigen::Isometry3d& base, const std::vector<double>& q) {
  mj_resetData(m_, d_);
  const Eigen::Quaterniond r(base.linear());
  const Eigen::Vector3d p = base.translation();
  mjtNum* b = d_->qpos + base_qpos_;
  b[0] = p.x(), b[1] = p.y(), b[2] = p.z();
  b[3] = r.w(), b[4] = r.x(), b[5] = r.y(), b[6] = r.z();
  for (size_t j = 0; j < q.size() && j < qpos_.size(); ++j)
    if (qpos_[j] >= 0) d_->qpos[qpos_[j]] = q[j];
  mj_forward(m_, d_);
}

Eigen::Isometry3d MujocoRobot::base_pose() const {
  const mjtNum* b = d_->qpos + base_qpos_;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(b[3], b[4], b[5], b[6]).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(b[0], b[1], b[2]);
  return t;
}

Eigen::Vector3d MujocoRobot::base_linear_velocity_world() const {
  const mjtNum* v = d_->qvel + base_dof_;
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Vector3d MujocoRobot::base_angular_velocity_body() const {
  const mjtNum* v = d_->qvel + base_dof_;  // a free joint's angular velocity is in its body's frame
  return Eigen::Vector3d(v[3], v[4], v[5]);
}

}  // namespace hyperdog::sim
