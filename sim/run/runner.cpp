// The headless run loop.

#include "sim/run/runner.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "sim/run/json.hpp"
#include "sim/run/telemetry.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d pose_from(const Eigen::Vector3d& p, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = p;
  return t;
}

// Roll, pitch, yaw (R = Rz·Ry·Rx) of a rotation.
Eigen::Vector3d rpy_of(const Eigen::Matrix3d& r) {
  return Eigen::Vector3d(std::atan2(r(2, 1), r(2, 2)), std::asin(std::clamp(-r(2, 0), -1.0, 1.0)), std::atan2(r(1, 0), r(0, 0)));
}

bool moving(const JointSpec& j) { return j.type != JointType::kFixed; }

}  // namespace

std::vector<double> resolve_joint_values(const ModelSpec& model, const std::vector<JointValue>& rules,
                                         const std::vector<double>& fallback, const std::string& path) {
  std::vector<double> out = fallback;
  for (const JointValue& rule : rules) {
    bool any = false;
    for (size_t j = 0; j < model.joints.size(); ++j) {
      const JointSpec& js = model.joints[j];
      if (!moving(js) || !matches(rule.pattern, js.name)) continue;
      if (rule.angular == (js.type == JointType::kPrismatic))
        throw ScenarioError(path + ":" + std::to_string(rule.line) + ": joint pattern '" + rule.pattern + "' matches " +
                            to_string(js.type) + " joint '" + js.name + "': use " +
                            (rule.angular ? "a _m key for prismatic joints" : "a _deg key for revolute joints"));
      out[j] = rule.value;
      any = true;
    }
    if (!any)
      throw ScenarioError(path + ":" + std::to_string(rule.line) + ": joint pattern '" + rule.pattern +
                          "' matches no moving joint of model '" + model.name + "'");
  }
  return out;
}

void JointHold::apply(Robot& robot, std::vector<double>& torque) const {
  for (size_t j = 0; j < target.size(); ++j) {
    if (kp[j] == 0.0 && kd[j] == 0.0) {
      torque[j] = 0.0;
      continue;
    }
    const int ji = static_cast<int>(j);
    double tau = kp[j] * (target[j] - robot.joint_position(ji)) - kd[j] * robot.joint_velocity(ji);
    if (effort[j] > 0.0) tau = std::clamp(tau, -effort[j], effort[j]);
    robot.add_joint_torque(ji, tau);
    torque[j] = tau;
  }
}

ScenarioWorld build_scenario_world(const Scenario& s, const ModelSpec& model) {
  ScenarioWorld sw;
  WorldParams wp;
  wp.timestep_s = s.timestep_s;
  wp.ground_friction = s.ground_friction;
  sw.world = std::make_unique<World>(wp);
  RobotOptions ro;
  ro.base_pose = pose_from(s.base_position_m, s.base_rpy_rad);
  ro.self_collision = s.self_collision;
  ro.friction = s.robot_friction;
  sw.robot = &sw.world->add_robot(model, ro);

  // Initial joints, then targets (defaulting to the initial joints).
  const size_t nj = model.joints.size();
  const std::vector<double> q0 = resolve_joint_values(model, s.initial_joints, std::vector<double>(nj, 0.0), s.path);
  for (size_t j = 0; j < nj; ++j) sw.robot->set_joint_position(static_cast<int>(j), q0[j]);
  JointHold& h = sw.hold;
  h.target = resolve_joint_values(model, s.joint_targets, q0, s.path);
  h.kp.assign(nj, 0.0);
  h.kd.assign(nj, 0.0);
  h.effort.assign(nj, 0.0);
  for (size_t j = 0; j < nj; ++j) {
    const JointSpec& js = model.joints[j];
    if (!moving(js)) continue;
    const bool linear = js.type == JointType::kPrismatic;
    h.kp[j] = linear ? s.prismatic_kp : s.hold_kp;
    h.kd[j] = linear ? s.prismatic_kd : s.hold_kd;
    h.effort[j] = js.effort;
  }
  return sw;
}

std::vector<int> contact_links(const ModelSpec& model) {
  std::vector<int> out;
  for (size_t l = 0; l < model.links.size(); ++l)
    if (model.links[l].child_joints.empty() && !model.links[l].collisions.empty()) out.push_back(static_cast<int>(l));
  return out;
}

RunResult run_scenario(const Scenario& s, const RunOptions& options) {
  // Outputs first: an unwritable folder fails before any simulation.
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec || !fs::is_directory(options.out_dir))
    throw RunError(options.out_dir + ": cannot create the output folder" + (ec ? ": " + ec.message() : ""));

  const ModelSpec model = load_urdf(s.model_path);
  ScenarioWorld sw = build_scenario_world(s, model);
  World& world = *sw.world;
  Robot& robot = *sw.robot;

  // Sample times are whole numbers of physics steps.
  const double rate = options.telemetry_rate_Hz > 0.0 ? options.telemetry_rate_Hz : s.telemetry_rate_Hz;
  const double steps_per_sample_f = 1.0 / (rate * s.timestep_s);
  const auto steps_per_sample = static_cast<int64_t>(std::llround(steps_per_sample_f));
  if (steps_per_sample < 1 || std::abs(steps_per_sample_f - static_cast<double>(steps_per_sample)) > 1e-6)
    throw RunError(s.path + ": telemetry rate " + std::to_string(rate) + " Hz is not the physics rate divided by a whole number");
  const auto total_steps = static_cast<int64_t>(std::llround(s.duration_s / s.timestep_s));

  // Telemetry columns.
  RunResult res;
  res.scenario = s.name;
  res.telemetry_path = (fs::path(options.out_dir) / "telemetry.csv").string();
  res.summary_path = (fs::path(options.out_dir) / "summary.json").string();
  std::vector<std::string> cols = {"t_s", "base_x_m", "base_y_m", "base_z_m", "base_roll_rad", "base_pitch_rad", "base_yaw_rad",
                                   "base_vx_mps", "base_vy_mps", "base_vz_mps", "base_wx_radps", "base_wy_radps", "base_wz_radps"};
  std::vector<int> joints;
  for (size_t j = 0; j < model.joints.size(); ++j)
    if (moving(model.joints[j])) joints.push_back(static_cast<int>(j));
  for (int j : joints)
    for (const char* q : {"_q", "_qd", "_tau"}) cols.push_back(model.joints[j].name + q);
  const std::vector<int> feet = contact_links(model);
  for (int l : feet)
    for (const char* f : {"_fx_N", "_fy_N", "_fz_N"}) cols.push_back(model.links[l].name + f);
  CsvWriter csv;
  if (!csv.open(res.telemetry_path, cols)) throw RunError(res.telemetry_path + ": cannot write telemetry");

  std::vector<double> torque(model.joints.size(), 0.0);
  auto sample = [&] {
    const Eigen::Isometry3d pose = robot.base_pose();
    const Eigen::Vector3d rpy = rpy_of(pose.linear()), v = robot.base_linear_velocity(), w = robot.base_angular_velocity();
    csv.add(world.time_s());
    for (int i = 0; i < 3; ++i) csv.add(pose.translation()[i]);
    for (int i = 0; i < 3; ++i) csv.add(rpy[i]);
    for (int i = 0; i < 3; ++i) csv.add(v[i]);
    for (int i = 0; i < 3; ++i) csv.add(w[i]);
    for (int j : joints) {
      csv.add(robot.joint_position(j));
      csv.add(robot.joint_velocity(j));
      csv.add(torque[j]);
    }
    for (int l : feet) {
      const Eigen::Vector3d f = robot.contact_force(l);
      for (int i = 0; i < 3; ++i) csv.add(f[i]);
    }
    csv.end_row();
  };

  // The loop: control, physics, telemetry; simulated time only.
  const auto t0 = std::chrono::steady_clock::now();
  sample();
  for (int64_t k = 1; k <= total_steps; ++k) {
    sw.hold.apply(robot, torque);
    world.step();
    if (k % steps_per_sample == 0) sample();
  }
  csv.flush();
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.steps = world.steps();
  res.sim_time_s = world.time_s();
  res.steps_per_s = res.wall_time_s > 0.0 ? static_cast<double>(res.steps) / res.wall_time_s : 0.0;
  res.final_base_pose = robot.base_pose();
  res.telemetry_rows = csv.rows();

  // Summary.
  std::ofstream out(res.summary_path, std::ios::binary | std::ios::trunc);
  if (!out) throw RunError(res.summary_path + ": cannot write the summary");
  const Eigen::Vector3d p = res.final_base_pose.translation(), rpy = rpy_of(res.final_base_pose.linear());
  JsonWriter j(out);
  j.begin_object();
  j.key("scenario").value(s.name).key("scenario_file").value(s.path).key("model").value(s.model_path);
  j.key("seed").value(s.seed).key("timestep_s").value(s.timestep_s);
  j.key("sim_time_s").value(res.sim_time_s).key("wall_time_s").value(res.wall_time_s);
  j.key("steps").value(res.steps).key("steps_per_second").value(res.steps_per_s);
  j.key("realtime_factor").value(res.wall_time_s > 0.0 ? res.sim_time_s / res.wall_time_s : 0.0);
  j.key("final_base_pose").begin_object();
  j.key("position_m").numbers({p.x(), p.y(), p.z()});
  j.key("rpy_rad").numbers({rpy.x(), rpy.y(), rpy.z()});
  j.end_object();
  j.key("telemetry").value(res.telemetry_path).key("telemetry_rows").value(static_cast<int64_t>(res.telemetry_rows));
  j.key("telemetry_rate_Hz").value(rate);
  j.end_object();
  if (!out) throw RunError(res.summary_path + ": write failed");
  return res;
}

}  // namespace hyperdog::sim
