// Expectations over a run: per step, one Observation of the simulation (the parts some
// expectation reads), then one pass over the expectations' monitors; their results at the end.

#include "sim/run/expectations.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/expect/kind.hpp"
#include "sim/run/scenario_sim.hpp"
#include "sim/run/stance_slip.hpp"
#include "sim/sensors/imu.hpp"

namespace hyperdog::sim {

struct ExpectationTracker::Impl {
  RunSetup run;  // the monitors keep a reference: Impl is never moved
  ObservationNeeds needs;
  std::vector<std::unique_ptr<ExpectationMonitor>> monitors;  // scenario file order
  std::vector<int> feet;                                      // ScenarioSim::feet() (StanceSlip's order)
  std::vector<int> pd_joints;  // PD models: the revolute joints the PD drives (against ScenarioSim::hold())
  // The Observation's buffers, sized at construction.
  std::vector<double> foot_force_z_N, tracking_error_deg, slip_speed_mps, slip_travel_m, paw_height_m, link_height_m;
  std::vector<uint8_t> in_stance, in_swing;
  double last_yaw_rad = 0.0;
  double yaw_unwrapped_rad = 0.0;
  int64_t last_step = 0;       // the last step observed
  std::vector<double> from_s;  // per monitor: its window's start [s]

  void observe(const ScenarioSim& sim, const StanceSlip* slip);
};

ExpectationTracker::ExpectationTracker(const Scenario& s, const ScenarioSim& sim) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  const ModelSpec& model = sim.model();
  const HyperdogTwin* twin = sim.twin();
  RunSetup& run = m.run;
  run.scenario_path = s.path;
  run.dt_s = s.timestep_s;
  run.duration_s = s.duration_s;
  run.twin = twin != nullptr;
  run.controller = sim.controller_output() != nullptr;
  run.controller_phases = StanceSlip::controller_phases(sim);
  run.model_name = model.name;
  for (const auto& link : model.links) run.links.push_back(link.name);
  m.feet = sim.feet().links;
  for (int l : m.feet) run.feet.push_back(model.links[l].name);
  if (twin) {
    for (int c = 0; c < kNumServos; ++c)
      run.channels.push_back("servo " + std::to_string(c) + " (" + model.joints[twin->params().servo_joint[c]].name +
                             ")");
    for (int l = 0; l < kNumLegs; ++l) run.paws.push_back(model.links[twin->params().paw_link[l]].name);
  } else {
    for (size_t j = 0; j < model.joints.size(); ++j)
      if (model.joints[j].type == JointType::kRevolute || model.joints[j].type == JointType::kContinuous) {
        m.pd_joints.push_back(static_cast<int>(j));
        run.channels.push_back("joint " + model.joints[j].name);
      }
  }

  // One monitor per expectation, each adding what it reads to the needs.
  for (const Expectation& e : s.expectations) {
    if (!e.kind || !e.params)
      throw ScenarioError(s.path + ":" + std::to_string(e.line) + ": expectation '" + e.name + "' has no kind");
    m.monitors.push_back(e.kind->start(e, run, m.needs));
    m.from_s.push_back(e.from_s);
  }
  m.foot_force_z_N.assign(m.feet.size(), 0.0);
  m.in_stance.assign(m.feet.size(), 0);
  m.slip_speed_mps.assign(m.feet.size(), 0.0);
  m.slip_travel_m.assign(m.feet.size(), 0.0);
  m.paw_height_m.assign(m.feet.size(), 0.0);
  m.in_swing.assign(m.feet.size(), 0);
  m.tracking_error_deg.assign(run.channels.size(), 0.0);
  m.link_height_m.assign(model.links.size(), 0.0);
  std::sort(m.needs.links.begin(), m.needs.links.end());
  m.needs.links.erase(std::unique(m.needs.links.begin(), m.needs.links.end()), m.needs.links.end());

  const Eigen::Matrix3d r = sim.robot().base_pose().linear();
  m.last_yaw_rad = std::atan2(r(1, 0), r(0, 0));
  m.observe(sim, nullptr);
}

ExpectationTracker::~ExpectationTracker() = default;

void ExpectationTracker::update(const ScenarioSim& sim, const StanceSlip& slip) {
  impl_->observe(sim, &slip);
}

void ExpectationTracker::Impl::observe(const ScenarioSim& sim, const StanceSlip* slip) {
  const Robot& robot = sim.robot();
  const Eigen::Isometry3d pose = robot.base_pose();
  const Eigen::Matrix3d& r = pose.linear();
  Observation o;
  o.step = sim.world().steps();
  o.t_s = static_cast<double>(o.step) * run.dt_s;
  o.initial = slip == nullptr;

  // The base, always.
  o.p_m = pose.translation();
  o.v_mps = robot.base_linear_velocity();
  o.wz_radps = robot.base_angular_velocity().z();
  o.speed_mps = o.v_mps.head<2>().norm();
  o.tilt_deg = std::acos(std::clamp(r(2, 2), -1.0, 1.0)) * kRadToDeg;

  // What some expectation reads.
  if (needs.rpy) o.rpy_rad = roll_pitch_yaw_from(Eigen::Quaterniond(r));
  if (needs.yaw) {
    const double yaw = std::atan2(r(1, 0), r(0, 0));
    yaw_unwrapped_rad += std::remainder(yaw - last_yaw_rad, 2.0 * std::numbers::pi);
    last_yaw_rad = yaw;
    o.yaw_unwrapped_rad = yaw_unwrapped_rad;
  }
  // Where there is no terrain under a point, its height is over z = 0.
  const auto above_terrain = [&](const Eigen::Vector3d& p) {
    const double ground = sim.world().terrain_height(p.x(), p.y());
    return p.z() - (std::isfinite(ground) ? ground : 0.0);
  };
  if (needs.height) o.height_m = above_terrain(o.p_m);
  if (needs.contact) o.base_contact = robot.in_contact(0);
  if (needs.foot_forces) {
    for (size_t i = 0; i < feet.size(); ++i) foot_force_z_N[i] = robot.contact_force(feet[i]).z();
    o.foot_force_z_N = foot_force_z_N;
  }
  const HyperdogTwin* twin = sim.twin();
  const TwinReadout* readout = twin ? &twin->readout() : nullptr;
  if (needs.tracking_error) {
    if (readout) {
      // Servos with a pulse only: a limp servo has no target.
      for (int ch = 0; ch < kNumServos; ++ch)
        tracking_error_deg[ch] =
            readout->pulse_us[ch] > 0.0 ? std::abs(readout->target_rad[ch] - readout->angle_rad[ch]) * kRadToDeg : kNaN;
    } else {
      const std::vector<double>& target = sim.hold().target;
      for (size_t j = 0; j < pd_joints.size(); ++j)
        tracking_error_deg[j] = std::abs(target[pd_joints[j]] - robot.joint_position(pd_joints[j])) * kRadToDeg;
    }
    o.tracking_error_deg = tracking_error_deg;
  }
  if (needs.stance && slip) {
    for (size_t i = 0; i < feet.size(); ++i) {
      in_stance[i] = slip->in_stance(i);
      slip_speed_mps[i] = slip->speed(i);
      slip_travel_m[i] = slip->travel(i);
      in_swing[i] = slip->in_swing(i);
      paw_height_m[i] = slip->height(i);
    }
    o.in_stance = in_stance;
    o.slip_speed_mps = slip_speed_mps;
    o.slip_travel_m = slip_travel_m;
    o.in_swing = in_swing;
    o.paw_height_m = paw_height_m;
  }
  if (!needs.links.empty()) {
    for (int l : needs.links) link_height_m[l] = above_terrain(robot.link_pose(l).translation());
    o.link_height_m = link_height_m;
  }
  o.controller = sim.controller_output();
  if (readout) {
    o.servo_current_A = readout->current_A;
    o.paw_compression_m = readout->paw_compression_m;
    o.battery_V = readout->battery_V;
    o.battery_soc = readout->battery_soc;
    o.battery_current_A = readout->battery_current_A;
    o.energy_J = readout->energy_J;
  }

  last_step = o.step;
  for (const auto& monitor : monitors) monitor->observe(o);
}

bool ExpectationTracker::failed_so_far() const {
  for (const auto& monitor : impl_->monitors)
    if (monitor->settled(impl_->last_step) && !monitor->result().passed) return true;
  return false;
}

std::vector<LiveExpectation> ExpectationTracker::live() const {
  const Impl& m = *impl_;
  const double t_s = static_cast<double>(m.last_step) * m.run.dt_s;
  std::vector<LiveExpectation> out;
  for (size_t i = 0; i < m.monitors.size(); ++i) {
    const ExpectationMonitor& monitor = *m.monitors[i];
    LiveExpectation& l = out.emplace_back();
    l.result = monitor.result();
    l.started = t_s + 0.5 * m.run.dt_s >= m.from_s[i];  // within half a step: the window's first step
    l.failed = monitor.settled(m.last_step) && !l.result.passed;
  }
  return out;
}

std::vector<ExpectationResult> ExpectationTracker::results() const {
  std::vector<ExpectationResult> out;
  for (const auto& monitor : impl_->monitors) out.push_back(monitor->result());
  return out;
}

}  // namespace hyperdog::sim
