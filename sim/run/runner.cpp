// The headless run loop: a ScenarioSim stepped for the scenario's duration, telemetry
// streamed as it goes, the summary at the end.

#include "sim/run/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "sim/run/expectations.hpp"
#include "sim/run/json.hpp"
#include "sim/sensors/imu.hpp"
#include "sim/run/stance_slip.hpp"
#include "sim/run/telemetry.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

// Roll, pitch, yaw (R = Rz·Ry·Rx) of a rotation: the IMU model's convention.
Eigen::Vector3d rpy_of(const Eigen::Matrix3d& r) { return roll_pitch_yaw_from(Eigen::Quaterniond(r)); }

// The telemetry row layout and how to fill it from the simulation.
class TelemetryLayout {
 public:
  explicit TelemetryLayout(const ScenarioSim& sim) {
    const ModelSpec& m = sim.model();
    columns_ = {"t_s", "base_x_m", "base_y_m", "base_z_m", "base_roll_rad", "base_pitch_rad", "base_yaw_rad",
                "base_vx_mps", "base_vy_mps", "base_vz_mps", "base_wx_radps", "base_wy_radps", "base_wz_radps"};
    for (size_t j = 0; j < m.joints.size(); ++j)
      if (m.joints[j].type != JointType::kFixed) joints_.push_back(static_cast<int>(j));
    for (int j : joints_)
      for (const char* q : {"_q", "_qd", "_tau"}) columns_.push_back(m.joints[j].name + q);
    feet_ = contact_links(m);
    for (int l : feet_)
      for (const char* f : {"_x_m", "_y_m", "_z_m", "_fx_N", "_fy_N", "_fz_N"}) columns_.push_back(m.links[l].name + f);
    if (const HyperdogTwin* twin = sim.twin()) {
      for (int c = 0; c < kNumServos; ++c) {
        const std::string n = "servo" + std::to_string(c) + "_" + m.joints[twin->params().servo_joint[c]].name;
        for (const char* q : {"_pulse_us", "_target_rad", "_torque_Nm", "_current_A"}) columns_.push_back(n + q);
      }
      for (int l = 0; l < kNumLegs; ++l) columns_.push_back(m.links[twin->params().paw_link[l]].name + "_compression_m");
      for (const char* c : {"battery_V", "battery_soc", "battery_current_A", "energy_J"}) columns_.push_back(c);
    }
    if (sim.controller_output())
      for (const char* c : {"cmd_vx_mps", "cmd_vy_mps", "cmd_wz_radps", "gait", "active", "walking", "failsafe", "fallen",
                            "swing_FR", "swing_FL", "swing_BR", "swing_BL", "contact_est_FR", "contact_est_FL",
                            "contact_est_BR", "contact_est_BL", "ik_clamped"})
        columns_.push_back(c);
  }

  const std::vector<std::string>& columns() const { return columns_; }

  void write(const ScenarioSim& sim, CsvWriter& csv) const {
    const Robot& robot = sim.robot();
    const Eigen::Isometry3d pose = robot.base_pose();
    const Eigen::Vector3d rpy = rpy_of(pose.linear()), v = robot.base_linear_velocity(), w = robot.base_angular_velocity();
    csv.add(sim.world().time_s());
    for (int i = 0; i < 3; ++i) csv.add(pose.translation()[i]);
    for (int i = 0; i < 3; ++i) csv.add(rpy[i]);
    for (int i = 0; i < 3; ++i) csv.add(v[i]);
    for (int i = 0; i < 3; ++i) csv.add(w[i]);
    for (int j : joints_) {
      csv.add(robot.joint_position(j));
      csv.add(robot.joint_velocity(j));
      csv.add(sim.joint_torque()[j]);
    }
    for (int l : feet_) {
      const Eigen::Vector3d p = robot.link_pose(l).translation(), f = robot.contact_force(l);
      for (int i = 0; i < 3; ++i) csv.add(p[i]);
      for (int i = 0; i < 3; ++i) csv.add(f[i]);
    }
    if (const HyperdogTwin* twin = sim.twin()) {
      const TwinReadout& r = twin->readout();
      for (int c = 0; c < kNumServos; ++c) {
        csv.add(r.pulse_us[c]);
        csv.add(r.target_rad[c]);
        csv.add(r.torque_Nm[c]);
        csv.add(r.current_A[c]);
      }
      for (int l = 0; l < kNumLegs; ++l) csv.add(r.paw_compression_m[l]);
      csv.add(r.battery_V);
      csv.add(r.battery_soc);
      csv.add(r.battery_current_A);
      csv.add(r.energy_J);
    }
    if (const controller::ControllerOutput* o = sim.controller_output()) {
      csv.add(o->vx_mps);
      csv.add(o->vy_mps);
      csv.add(o->yaw_rate_radps);
      csv.add(static_cast<int>(o->gait_type));
      csv.add(o->active);
      csv.add(o->walking);
      csv.add(static_cast<int>(o->failsafe));
      csv.add(o->fall_detected);
      for (bool b : o->in_swing) csv.add(b);
      for (bool b : o->contact) csv.add(b);
      csv.add(std::count(o->ik_clamped.begin(), o->ik_clamped.end(), true));
    }
    csv.end_row();
  }

 private:
  std::vector<std::string> columns_;
  std::vector<int> joints_;
  std::vector<int> feet_;
};

}  // namespace

RunResult run_scenario(const Scenario& s, const LoadedModel& model, const RunOptions& options) {
  // Outputs first: an unwritable folder fails before any simulation.
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec || !fs::is_directory(options.out_dir))
    throw RunError(options.out_dir + ": cannot create the output folder" + (ec ? ": " + ec.message() : ""));

  ScenarioSim sim(s, model, options.external_controller);

  // Sample times are whole numbers of physics steps.
  const double rate = options.telemetry_rate_Hz > 0.0 ? options.telemetry_rate_Hz : s.telemetry_rate_Hz;
  const int64_t steps_per_sample = steps_of(1.0 / rate, s.timestep_s, s, "the telemetry rate");
  const auto total_steps = static_cast<int64_t>(std::llround(s.duration_s / s.timestep_s));

  RunResult res;
  res.scenario = s.name;
  res.telemetry_path = (fs::path(options.out_dir) / "telemetry.csv").string();
  res.summary_path = (fs::path(options.out_dir) / "summary.json").string();
  const TelemetryLayout layout(sim);
  CsvWriter csv;
  if (!csv.open(res.telemetry_path, layout.columns())) throw RunError(res.telemetry_path + ": cannot write telemetry");

  // The loop: simulated time only; the wall clock is only measured.
  StanceSlip slip(model.spec, total_steps);
  ExpectationTracker expectations(s, sim);
  const Eigen::Vector3d start = sim.robot().base_pose().translation();
  // The observer (video) must never cost the run its outputs.
  auto observe = [&](int64_t steps_done) {
    if (!options.observer || !res.observer_error.empty()) return;
    try {
      options.observer(sim, steps_done, expectations);
    } catch (const std::exception& e) {
      res.observer_error = e.what();
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  layout.write(sim, csv);
  observe(0);
  for (int64_t k = 1; k <= total_steps; ++k) {
    sim.step();
    slip.update(sim.robot(), s.timestep_s);
    expectations.update(sim, slip);
    if (k % steps_per_sample == 0) layout.write(sim, csv);
    observe(k);
  }
  csv.flush();
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.steps = sim.world().steps();
  res.sim_time_s = sim.world().time_s();
  res.steps_per_s = res.wall_time_s > 0.0 ? static_cast<double>(res.steps) / res.wall_time_s : 0.0;
  res.final_base_pose = sim.robot().base_pose();
  res.telemetry_rows = csv.rows();
  res.distance_m = (res.final_base_pose.translation() - start).head<2>().norm();
  res.displacement_m = res.final_base_pose.translation() - start;
  res.stance_phases = slip.slips().size();
  for (double d : slip.slips()) {
    res.mean_slip_m += d / static_cast<double>(res.stance_phases);
    res.max_slip_m = std::max(res.max_slip_m, d);
  }
  res.expectations = expectations.results();
  res.passed = std::all_of(res.expectations.begin(), res.expectations.end(), [](const auto& e) { return e.passed; });
  if (const HyperdogTwin* twin = sim.twin()) {
    // Energy, and the runtime a full battery gives at this run's mean current.
    const TwinReadout& r = twin->readout();
    const BatteryParams& b = twin->params().battery;
    res.has_battery = true;
    res.energy_J = r.energy_J;
    res.mean_power_W = r.energy_J / res.sim_time_s;
    res.mean_current_A = (b.initial_soc - r.battery_soc) * b.capacity_Ah * 3600.0 / res.sim_time_s;
    res.projected_runtime_min = res.mean_current_A > 0.0 ? b.capacity_Ah / res.mean_current_A * 60.0 : 0.0;
  }

  // Summary.
  std::ofstream out(res.summary_path, std::ios::binary | std::ios::trunc);
  if (!out) throw RunError(res.summary_path + ": cannot write the summary");
  const Eigen::Vector3d p = res.final_base_pose.translation(), rpy = rpy_of(res.final_base_pose.linear());
  JsonWriter j(out);
  j.begin_object();
  j.key("scenario").value(s.name).key("scenario_file").value(s.path).key("model").value(s.model_path);
  j.key("description").value(s.description);
  j.key("passed").value(res.passed);
  j.key("expectations").begin_array();
  for (const ExpectationResult& e : res.expectations) {
    j.begin_object();
    j.key("name").value(e.name).key("kind").value(e.kind).key("metric").value(e.metric);
    j.key("value").value(e.value).key("unit").value(e.unit).key("passed").value(e.passed);
    j.key("reason").value(e.reason).key("line").value(e.line);
    if (std::isfinite(e.at_s)) j.key("at_s").value(e.at_s);
    j.end_object();
  }
  j.end_array();
  j.key("drive").value(s.drive == Drive::kController ? "controller" : (sim.twin() ? "servo hold" : "PD hold"));
  j.key("firmware_in_loop").value(static_cast<bool>(options.external_controller));
  j.key("seed").value(s.seed).key("timestep_s").value(s.timestep_s);
  j.key("sim_time_s").value(res.sim_time_s).key("wall_time_s").value(res.wall_time_s);
  j.key("steps").value(res.steps).key("steps_per_second").value(res.steps_per_s);
  j.key("realtime_factor").value(res.wall_time_s > 0.0 ? res.sim_time_s / res.wall_time_s : 0.0);
  j.key("final_base_pose").begin_object();
  j.key("position_m").numbers({p.x(), p.y(), p.z()});
  j.key("rpy_rad").numbers({rpy.x(), rpy.y(), rpy.z()});
  j.end_object();
  j.key("motion").begin_object();
  j.key("displacement_m").numbers({res.displacement_m.x(), res.displacement_m.y(), res.displacement_m.z()});
  j.key("stance_phases").value(static_cast<int64_t>(res.stance_phases));
  j.key("mean_stance_slip_m").value(res.mean_slip_m).key("max_stance_slip_m").value(res.max_slip_m);
  j.end_object();
  if (res.has_battery) {
    j.key("energy").begin_object();
    j.key("energy_J").value(res.energy_J).key("mean_power_W").value(res.mean_power_W);
    j.key("mean_current_A").value(res.mean_current_A).key("projected_runtime_min").value(res.projected_runtime_min);
    j.end_object();
  }
  if (!res.observer_error.empty()) j.key("observer_error").value(res.observer_error);
  j.key("telemetry").value(res.telemetry_path).key("telemetry_rows").value(static_cast<int64_t>(res.telemetry_rows));
  j.key("telemetry_rate_Hz").value(rate);
  j.end_object();
  if (!out) throw RunError(res.summary_path + ": write failed");
  return res;
}

}  // namespace hyperdog::sim
