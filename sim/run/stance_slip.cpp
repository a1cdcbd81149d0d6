// Stance slip per foot.

#include "sim/run/stance_slip.hpp"

#include <algorithm>

namespace hyperdog::sim {

StanceSlip::StanceSlip(const ModelSpec& m, const std::vector<int>& feet) : feet_(feet) {
  for (int l : feet_) {
    double r = 0.0;
    for (const ShapeSpec& c : m.links[l].collisions)
      if (c.type == ShapeType::kSphere) r = std::max(r, c.radius_m);
    radius_.push_back(r);
  }
  in_stance_.assign(feet_.size(), false);
  current_.assign(feet_.size(), 0.0);
  speed_.assign(feet_.size(), 0.0);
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
      // A phase ends on the first step without contact.
      if (in_stance_[i]) {
        ++stats_.phases;
        stats_.sum_m += current_[i];
        stats_.max_m = std::max(stats_.max_m, current_[i]);
      }
      current_[i] = 0.0;
    }
    in_stance_[i] = contact;
  }
}

}  // namespace hyperdog::sim
