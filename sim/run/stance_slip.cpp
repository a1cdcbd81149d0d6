// Stance slip per foot and phase, swing clearance.

#include "sim/run/stance_slip.hpp"

#include <algorithm>
#include <cmath>

#include "sim/run/scenario_sim.hpp"

namespace hyperdog::sim {
namespace {

size_t edge_steps(double dt_s) {
  return dt_s > 0.0 ? static_cast<size_t>(std::lround(StanceSlip::kSwingEdge_s / dt_s)) : 0;
}

}  // namespace

StanceSlip::StanceSlip(const ModelSpec& m, const std::vector<int>& feet, double dt_s)
    : feet_(feet), slips_(feet.size(), true), clearance_(feet.size(), edge_steps(dt_s)) {
  for (int l : feet_) {
    double r = 0.0;
    for (const ShapeSpec& c : m.links[l].collisions)
      if (c.type == ShapeType::kSphere) r = std::max(r, c.radius_m);
    radius_.push_back(r);
  }
  leg_.assign(feet_.size(), -1);
  in_stance_.assign(feet_.size(), 0);
  in_swing_.assign(feet_.size(), 0);
  speed_.assign(feet_.size(), 0.0);
  travel_.assign(feet_.size(), 0.0);
  height_.assign(feet_.size(), 0.0);
  paw_.assign(feet_.size(), PawTravel{});
}

StanceSlip::StanceSlip(const ScenarioSim& sim) : StanceSlip(sim.model(), sim.feet().links, sim.scenario().timestep_s) {
  if (!controller_phases(sim)) return;
  const HyperdogTwin& twin = *sim.twin();
  for (size_t i = 0; i < feet_.size(); ++i)
    for (int l = 0; l < kNumLegs; ++l)
      if (twin.params().paw_link[l] == feet_[i]) leg_[i] = l;
  phases_ = Phases::kController;
  slips_ = StanceAccumulator(feet_.size(), false);  // the stand before the first lift-off is no step
}

bool StanceSlip::controller_phases(const ScenarioSim& sim) {
  const HyperdogTwin* twin = sim.twin();
  if (!twin || !sim.controller_output() || sim.feet().links.empty()) return false;
  for (int foot : sim.feet().links) {
    const auto& paws = twin->params().paw_link;
    if (std::find(paws.begin(), paws.end(), foot) == paws.end()) return false;
  }
  return true;
}

void StanceSlip::update(const Robot& robot, double dt_s) {
  step(robot, nullptr, nullptr, dt_s);
}

void StanceSlip::update(const ScenarioSim& sim) {
  step(sim.robot(), &sim.world(), phases_ == Phases::kController ? sim.controller_output() : nullptr,
       sim.scenario().timestep_s);
}

void StanceSlip::step(const Robot& robot, const World* world, const controller::ControllerOutput* ctl, double dt_s) {
  t_s_ += dt_s;
  for (size_t i = 0; i < feet_.size(); ++i) {
    const bool contact = robot.contact_force(feet_[i]).z() > kContactThreshold_N;
    const Eigen::Vector3d p = robot.link_pose(feet_[i]).translation() - radius_[i] * Eigen::Vector3d::UnitZ();
    const bool by_controller = ctl != nullptr;
    const bool swing = by_controller && ctl->in_swing[static_cast<size_t>(leg_[i])];
    const bool stance = by_controller ? !swing : contact;

    // Travel over the ground this step: sliding in contact, and the gap of a bounce.
    speed_[i] = stance && contact ? robot.link_point_velocity(feet_[i], p).head<2>().norm() : 0.0;
    const double travel_m = paw_[i].step(stance, contact, p.x(), p.y(), speed_[i], dt_s);
    travel_[i] = travel_m;

    // A phase that ends goes into the statistics (per gait type too).
    const double slip_m = slips_.offer(i, stance, travel_m, t_s_);
    if (slip_m >= 0.0 && by_controller) {
      const auto g = static_cast<size_t>(ctl->gait_type);
      if (g < gait_.size()) gait_[g].add(slip_m, static_cast<int>(i), t_s_);
    }
    in_stance_[i] = stance;
    in_swing_[i] = swing;

    // Clearance of a swinging paw.
    if (world) {
      const double ground = world->terrain_height(p.x(), p.y());
      height_[i] = p.z() - (std::isfinite(ground) ? ground : 0.0);
    } else {
      height_[i] = p.z();
    }
    clearance_.offer(i, swing, height_[i], t_s_);
  }
}

}  // namespace hyperdog::sim
