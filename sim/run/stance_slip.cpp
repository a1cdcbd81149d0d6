// Stance slip per ground-contact link.

#include "sim/run/stance_slip.hpp"

#include <algorithm>

#include "sim/run/scenario_sim.hpp"

namespace hyperdog::sim {

StanceSlip::StanceSlip(const ModelSpec& m, int64_t max_steps) : feet_(contact_links(m)) {
  for (int l : feet_) {
    double r = 0.0;
    for (const ShapeSpec& c : m.links[l].collisions)
      if (c.type == ShapeType::kSphere) r = std::max(r, c.radius_m);
    radius_.push_back(r);
  }
  in_stance_.assign(feet_.size(), false);
  current_.assign(feet_.size(), 0.0);
  speed_.assign(feet_.size(), 0.0);
  // A phase ends on a step without contact after one with it: at most every other step.
  if (max_steps > 0) slips_.reserve(feet_.size() * static_cast<size_t>(max_steps / 2 + 1));
}

void StanceSlip::update(const Robot& robot, double dt_s) {
  for (size_t i = 0; i < feet_.size(); ++i) {
    const bool contact = robot.contact_force(feet_[i]).z() > kContactThreshold_N;
    if (contact) {
      const Eigen::Vector3d p = robot.link_pose(feet_[i]).translation() - radius_[i] * Eigen::Vector3d::UnitZ();
      speed_[i] = robot.link_point_velocity(feet_[i], p).head<2>().norm();
      current_[i] += speed_[i] * dt_s;
    } else {
      speed_[i] = 0.0;
      if (in_stance_[i]) slips_.push_back(current_[i]);
      current_[i] = 0.0;
    }
    in_stance_[i] = contact;
  }
}

}  // namespace hyperdog::sim
