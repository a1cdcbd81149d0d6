#include "sim/app/tools/stand_pose.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hyperdog::sim::tools {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Leg of a joint from its name prefix (FR, FL, BR, BL), -1 if none.
int leg_of(const std::string& joint) {
  static const char* kLegs[] = {"FR_", "FL_", "BR_", "BL_"};
  for (int i = 0; i < 4; ++i) {
    if (joint.rfind(kLegs[i], 0) == 0) return i;
  }
  return -1;
}

}  // namespace

std::vector<double> stand_joints(const ModelSpec& model, double upper_rad, double lower_rad) {
  std::vector<double> q(model.joints.size(), 0.0);
  for (size_t j = 0; j < model.joints.size(); ++j) {
    if (ends_with(model.joints[j].name, "_upper_joint")) q[j] = upper_rad;
    if (ends_with(model.joints[j].name, "_lower_joint")) q[j] = lower_rad;
  }
  return q;
}

std::vector<Eigen::Isometry3d> link_poses(const ModelSpec& model, const Eigen::Isometry3d& base,
                                          const std::vector<double>& q) {
  std::vector<Eigen::Isometry3d> poses(model.links.size());
  for (size_t i = 0; i < model.links.size(); ++i) poses[i] = base * model.link_pose_in_root(static_cast<int>(i), &q);
  return poses;
}

double stand_height_m(const ModelSpec& model, const std::vector<double>& q) {
  double lowest_m = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Eigen::Isometry3d pose = model.link_pose_in_root(static_cast<int>(i), &q);
    for (const ShapeSpec& c : model.links[i].collisions) {
      if (c.type == ShapeType::kSphere) lowest_m = std::min(lowest_m, (pose * c.origin).translation().z() - c.radius_m);
    }
  }
  return std::isfinite(lowest_m) ? -lowest_m : 0.0;
}

render::FrameState stand_frame(const ModelSpec& model, double x_m) {
  const std::vector<double> q = stand_joints(model);
  render::FrameState f;
  f.base_pose.translation() = Eigen::Vector3d(x_m, 0, stand_height_m(model, q));
  f.link_poses = link_poses(model, f.base_pose, q);
  f.hud.scenario = "stand";
  f.hud.gait_name = "stand";
  f.hud.contact = {true, true, true, true};
  f.hud.status = "PASS";
  return f;
}

render::FrameState trot_frame(const ModelSpec& model, double t_s, double speed_mps) {
  // Diagonal pairs FR+BL and FL+BR in antiphase: upper joint swings, knee lifts in swing.
  constexpr double kStride_Hz = 2.0, kSwing_rad = 0.25, kLift_rad = 0.35;
  std::vector<double> q = stand_joints(model);
  const std::vector<double> q_stand = q;
  std::array<bool, 4> swing{};
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const int leg = leg_of(model.joints[j].name);
    if (leg < 0) continue;
    const double phase = 2 * M_PI * kStride_Hz * t_s + ((leg == 0 || leg == 3) ? 0.0 : M_PI);
    swing[leg] = std::sin(phase) > 0;
    if (ends_with(model.joints[j].name, "_upper_joint")) q[j] += kSwing_rad * std::cos(phase);
    if (ends_with(model.joints[j].name, "_lower_joint")) q[j] += kLift_rad * std::max(0.0, std::sin(phase));
  }
  render::FrameState f;
  f.t_s = t_s;
  f.base_pose.translation() = Eigen::Vector3d(speed_mps * t_s, 0, stand_height_m(model, q_stand));
  f.link_poses = link_poses(model, f.base_pose, q);
  f.hud.scenario = "trot_bench";
  f.hud.t_s = t_s;
  f.hud.cmd_vx = speed_mps;
  f.hud.vx = speed_mps;
  f.hud.gait = 1;
  f.hud.gait_name = "trot";
  for (int leg = 0; leg < 4; ++leg) f.hud.contact[leg] = !swing[leg];
  f.hud.status = "running";
  return f;
}

}  // namespace hyperdog::sim::tools
