// The divergence checker: non-finite values first (a NaN fails every comparison), then speeds,
// penetration and the energy balance of the step.

#include "sim/run/divergence.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/run/scenario_sim.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A number as the reason prints it: %.4g keeps 1729 and 2.1e+305 short.
std::string number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// 0 for a finite x, NaN otherwise: sums of these tell in one test whether any is non-finite.
inline double poison(double x) {
  return x * 0.0;
}

}  // namespace

std::string Divergence::reason() const {
  char t[64];
  std::snprintf(t, sizeof t, "run diverged at t = %.3f s (step %lld): ", t_s, static_cast<long long>(step));
  const std::string u = unit.empty() ? "" : " " + unit;
  if (std::isnan(limit)) return t + quantity + " = " + number(value) + " (not finite)";
  return t + quantity + " = " + number(value) + u + " > " + number(limit) + u;
}

DivergenceChecker::DivergenceChecker(const ModelSpec& model, const TwinSpec* twin, const std::vector<int>& feet,
                                     const DivergenceLimits& limits)
    : limits_(limits) {
  // Moving joints: their rated speed from the servo that drives them, else the URDF.
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const JointSpec& js = model.joints[j];
    if (js.type == JointType::kFixed) continue;
    double rated = js.velocity;
    if (twin) {
      const int servo = twin->find_servo(js.name);
      if (servo >= 0) {
        const ServoTypeSpec& type = twin->type_of(twin->servos[static_cast<size_t>(servo)]);
        if (type.no_load_speed_s_per_60deg > 0.0) rated = (kPi / 3.0) / type.no_load_speed_s_per_60deg;
      }
    }
    joints_.push_back(static_cast<int>(j));
    joint_names_.push_back(js.name);
    joint_prismatic_.push_back(js.type == JointType::kPrismatic);
    joint_limit_.push_back(rated > 0.0 ? limits_.joint_speed_factor * rated : limits_.max_unrated_joint_speed);
  }
  for (int l : feet) {
    links_.push_back(l);
    link_names_.push_back(model.links[static_cast<size_t>(l)].name);
  }
  // Bodies: the root link and each link behind a moving joint.
  for (size_t l = 0; l < model.links.size(); ++l) {
    const int pj = model.links[l].parent_joint;
    if (pj >= 0 && model.joints[static_cast<size_t>(pj)].type == JointType::kFixed) continue;
    bodies_.push_back(static_cast<int>(l));
    body_names_.push_back(model.links[l].name);
  }
  // Penetration: as given, else the deepest a paw spring travels, else the fixed default.
  penetration_limit_ = DivergenceLimits::kDefaultMaxPenetration_m;
  if (limits_.max_penetration_m) {
    penetration_limit_ = *limits_.max_penetration_m;
  } else if (twin && !twin->paws.empty()) {
    penetration_limit_ = 0.0;
    for (const PawSpec& p : twin->paws) penetration_limit_ = std::max(penetration_limit_, p.travel_m);
  }
  previous_qd_.assign(joints_.size(), 0.0);
  scratch_ = make_sample();
}

DivergenceSample DivergenceChecker::make_sample() const {
  DivergenceSample s;
  s.q.assign(joints_.size(), 0.0);
  s.qd.assign(joints_.size(), 0.0);
  s.tau.assign(joints_.size(), 0.0);
  s.link_speed_mps.assign(links_.size(), 0.0);
  s.penetration_m.assign(bodies_.size(), 0.0);
  return s;
}

void DivergenceChecker::sample(const ScenarioSim& sim, DivergenceSample& out) const {
  const Robot& robot = sim.robot();
  const Eigen::Isometry3d pose = robot.base_pose();
  out.base_position_m = pose.translation();
  out.base_orientation = Eigen::Quaterniond(pose.linear()).coeffs();
  out.base_velocity_mps = robot.base_linear_velocity();
  out.base_angular_velocity_radps = robot.base_angular_velocity();
  const std::vector<double>& tau = sim.joint_torque();
  out.joint_past_limit = false;
  for (size_t i = 0; i < joints_.size(); ++i) {
    out.q[i] = robot.joint_position(joints_[i]);
    out.qd[i] = robot.joint_velocity(joints_[i]);
    out.tau[i] = tau[static_cast<size_t>(joints_[i])];
    const double slack =
        joint_prismatic_[i] ? DivergenceLimits::kEnergyLimitSlack_m : DivergenceLimits::kEnergyLimitSlack_rad;
    out.joint_past_limit = out.joint_past_limit || robot.joint_limit_violation(joints_[i]) > slack;
  }
  for (size_t i = 0; i < links_.size(); ++i)
    out.link_speed_mps[i] = robot.link_point_velocity(links_[i], robot.link_pose(links_[i]).translation()).norm();
  for (size_t i = 0; i < bodies_.size(); ++i) out.penetration_m[i] = robot.contact_penetration_m(bodies_[i]);
  out.energy_J = robot.kinetic_energy_J() + robot.potential_energy_J();
  out.push_work_J = sim.push_work_J();
}

bool DivergenceChecker::check(const ScenarioSim& sim) {
  if (divergence_) return false;
  sample(sim, scratch_);
  return check(scratch_, sim.world().steps(), sim.world().time_s());
}

bool DivergenceChecker::trip(int64_t step, double t_s, std::string quantity, double value, double limit,
                             std::string unit) {
  divergence_ = Divergence{step, t_s, std::move(quantity), value, limit, std::move(unit)};
  return false;
}

bool DivergenceChecker::check(const DivergenceSample& s, int64_t step, double t_s) {
  if (divergence_) return false;
  const double nan = std::nan("");
  // Non-finite: one sum over everything, then (only if it is not finite) which value it was.
  double any = 0.0;
  for (int i = 0; i < 3; ++i)
    any += poison(s.base_position_m[i]) + poison(s.base_velocity_mps[i]) + poison(s.base_angular_velocity_radps[i]);
  for (int i = 0; i < 4; ++i) any += poison(s.base_orientation[i]);
  for (size_t i = 0; i < s.q.size(); ++i) any += poison(s.q[i]) + poison(s.qd[i]) + poison(s.tau[i]);
  for (double v : s.link_speed_mps) any += poison(v);
  for (double d : s.penetration_m) any += poison(d);
  any += poison(s.energy_J) + poison(s.push_work_J);
  if (any != 0.0) {
    static constexpr const char* kAxes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(s.base_position_m[i]))
        return trip(step, t_s, std::string("base_") + kAxes[i] + "_m", s.base_position_m[i], nan, "m");
    for (int i = 0; i < 4; ++i)
      if (!std::isfinite(s.base_orientation[i]))
        return trip(step, t_s, std::string("base_orientation_q") + "xyzw"[i], s.base_orientation[i], nan, "");
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(s.base_velocity_mps[i]))
        return trip(step, t_s, std::string("base_v") + kAxes[i] + "_mps", s.base_velocity_mps[i], nan, "m/s");
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(s.base_angular_velocity_radps[i]))
        return trip(step, t_s, std::string("base_w") + kAxes[i] + "_radps", s.base_angular_velocity_radps[i], nan,
                    "rad/s");
    for (size_t i = 0; i < s.q.size(); ++i) {
      const bool p = joint_prismatic_[i];
      if (!std::isfinite(s.q[i])) return trip(step, t_s, joint_names_[i] + "_q", s.q[i], nan, p ? "m" : "rad");
      if (!std::isfinite(s.qd[i])) return trip(step, t_s, joint_names_[i] + "_qd", s.qd[i], nan, p ? "m/s" : "rad/s");
      if (!std::isfinite(s.tau[i])) return trip(step, t_s, joint_names_[i] + "_tau", s.tau[i], nan, p ? "N" : "N·m");
    }
    for (size_t i = 0; i < s.link_speed_mps.size(); ++i)
      if (!std::isfinite(s.link_speed_mps[i]))
        return trip(step, t_s, link_names_[i] + "_speed_mps", s.link_speed_mps[i], nan, "m/s");
    for (size_t i = 0; i < s.penetration_m.size(); ++i)
      if (!std::isfinite(s.penetration_m[i]))
        return trip(step, t_s, body_names_[i] + "_penetration_m", s.penetration_m[i], nan, "m");
    if (!std::isfinite(s.energy_J)) return trip(step, t_s, "energy_J", s.energy_J, nan, "J");
    return trip(step, t_s, "push_work_J", s.push_work_J, nan, "J");
  }
  // Speeds, each against its limit; the peaks keep the largest fraction of the limit.
  const double v = s.base_velocity_mps.norm();
  peaks_.base_speed = std::max(peaks_.base_speed, v / limits_.max_base_speed_mps);
  if (!(v <= limits_.max_base_speed_mps))
    return trip(step, t_s, "base_speed_mps", s.base_velocity_mps.stableNorm(), limits_.max_base_speed_mps, "m/s");
  const double w = s.base_angular_velocity_radps.norm();
  peaks_.base_angular_speed = std::max(peaks_.base_angular_speed, w / limits_.max_base_angular_speed_radps);
  if (!(w <= limits_.max_base_angular_speed_radps))
    return trip(step, t_s, "base_angular_speed_radps", s.base_angular_velocity_radps.stableNorm(),
                limits_.max_base_angular_speed_radps, "rad/s");
  for (size_t i = 0; i < s.link_speed_mps.size(); ++i) {
    peaks_.link_speed = std::max(peaks_.link_speed, s.link_speed_mps[i] / limits_.max_link_speed_mps);
    if (s.link_speed_mps[i] > limits_.max_link_speed_mps)
      return trip(step, t_s, link_names_[i] + "_speed_mps", s.link_speed_mps[i], limits_.max_link_speed_mps, "m/s");
  }
  for (size_t i = 0; i < s.qd.size(); ++i) {
    const double qd = std::fabs(s.qd[i]);
    peaks_.joint_speed = std::max(peaks_.joint_speed, qd / joint_limit_[i]);
    if (qd > joint_limit_[i]) {
      const bool p = joint_prismatic_[i];
      return trip(step, t_s, joint_names_[i] + (p ? "_speed_mps" : "_speed_radps"), qd, joint_limit_[i],
                  p ? "m/s" : "rad/s");
    }
  }
  for (size_t i = 0; i < s.penetration_m.size(); ++i) {
    peaks_.penetration = std::max(peaks_.penetration, s.penetration_m[i] / penetration_limit_);
    if (s.penetration_m[i] > penetration_limit_)
      return trip(step, t_s, body_names_[i] + "_penetration_m", s.penetration_m[i], penetration_limit_, "m");
  }
  // Energy: the rise since the previous sample that the drives' and the pushes' work leave
  // unexplained (contacts, damping and friction only take energy out). A force f acting over
  // the step dt changes the kinetic energy by f dt (v_previous + v) / 2 in the semi-implicit
  // step, whatever else acts: that is its work here. A joint well past its limit is driven back
  // by the limit's position correction (ERP 0.2 of the violation per step): energy on purpose.
  if (has_previous_ && !previous_past_limit_) {
    const double dt_s = t_s - previous_t_s_;
    double work_J = s.push_work_J;
    for (size_t i = 0; i < s.qd.size(); ++i) work_J += s.tau[i] * 0.5 * (previous_qd_[i] + s.qd[i]) * dt_s;
    const double gain_J = s.energy_J - previous_energy_J_ - work_J;
    peaks_.energy_jump = std::max(peaks_.energy_jump, gain_J / limits_.max_energy_jump_J);
    if (!(gain_J <= limits_.max_energy_jump_J))
      return trip(step, t_s, "energy_jump_J", gain_J, limits_.max_energy_jump_J, "J");
  }
  has_previous_ = true;
  previous_past_limit_ = s.joint_past_limit;
  previous_t_s_ = t_s;
  previous_energy_J_ = s.energy_J;
  std::copy(s.qd.begin(), s.qd.end(), previous_qd_.begin());
  return true;
}

}  // namespace hyperdog::sim
