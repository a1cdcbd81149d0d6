// summary.json, written with nlohmann-json in a fixed key order.

#include "sim/run/summary.hpp"

#include "sim/run/json_format.hpp"
#include "sim/run/output_file.hpp"
#include "sim/sensors/imu.hpp"

namespace hyperdog::sim {
namespace {

OrderedJson numbers(std::initializer_list<double> values) {
  OrderedJson a = OrderedJson::array();
  for (double d : values) a.push_back(json_number(d));
  return a;
}

// A number, or "nan", "inf", "-inf" (JSON has none of them).
OrderedJson non_finite_or_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return json_number(v);
}

}  // namespace

void write_summary(const std::string& path, const RunResult& res, const Scenario& s, const SummaryRunInfo& info,
                   const SummaryParameters& parameters) {
  // The scenario and its verdicts.
  OrderedJson j = OrderedJson::object();
  j["scenario"] = s.name;
  j["scenario_file"] = s.path;
  j["model"] = s.model_path;
  j["description"] = s.description;
  // How the run ended: completed, or stopped at a step (diverged, interrupted) and why.
  j["status"] = to_string(res.status);
  if (res.status == RunStatus::kDiverged && res.divergence) {
    const Divergence& d = *res.divergence;
    j["divergence"] = {{"step", d.step},
                       {"t_s", json_number(d.t_s)},
                       {"quantity", d.quantity},
                       {"value", non_finite_or_number(d.value)},
                       {"limit", json_number(d.limit)},
                       {"unit", d.unit},
                       {"reason", res.stop_reason}};
  }
  if (res.status == RunStatus::kInterrupted)
    j["interruption"] = {{"step", res.steps},
                         {"t_s", json_number(res.sim_time_s)},
                         {"signal", res.stop_signal},
                         {"reason", res.stop_reason}};
  j["passed"] = res.passed;
  OrderedJson expectations = OrderedJson::array();
  for (const ExpectationResult& e : res.expectations) {
    OrderedJson x = OrderedJson::object();
    x["name"] = e.name;
    x["kind"] = e.kind;
    x["metric"] = e.metric;
    x["value"] = json_number(e.value);
    x["unit"] = e.unit;
    x["passed"] = e.passed;
    x["reason"] = e.reason;
    x["line"] = e.line;
    if (std::isfinite(e.at_s)) x["at_s"] = json_number(e.at_s);
    expectations.push_back(std::move(x));
  }
  j["expectations"] = std::move(expectations);
  // How it ran.
  j["drive"] = info.drive;
  j["firmware_in_loop"] = info.firmware_in_loop;
  j["seed"] = s.seed;
  // The scenario's `randomize:` draws for this seed, by key (only when it has the section).
  if (s.randomize.given) {
    OrderedJson drawn = OrderedJson::object();
    for (const RandomDraw& d : s.randomize.draws) drawn[d.name] = json_number(d.value);
    j["randomized"] = std::move(drawn);
  }
  j["timestep_s"] = json_number(s.timestep_s);
  j["sim_time_s"] = json_number(res.sim_time_s);
  j["wall_time_s"] = json_number(res.wall_time_s);
  j["steps"] = res.steps;
  j["steps_per_second"] = json_number(res.steps_per_s);
  j["realtime_factor"] = json_number(res.wall_time_s > 0.0 ? res.sim_time_s / res.wall_time_s : 0.0);
  // Where it ended and how it moved.
  const Eigen::Vector3d p = res.final_base_pose.translation();
  const Eigen::Vector3d rpy = roll_pitch_yaw_from(Eigen::Quaterniond(res.final_base_pose.linear()));
  j["final_base_pose"] = {{"position_m", numbers({p.x(), p.y(), p.z()})},
                          {"rpy_rad", numbers({rpy.x(), rpy.y(), rpy.z()})}};
  const Eigen::Vector3d& d = res.displacement_m;
  j["motion"] = {{"feet", res.feet},
                 {"feet_rule", res.feet_rule},
                 {"displacement_m", numbers({d.x(), d.y(), d.z()})},
                 {"stance_phases", static_cast<int64_t>(res.stance_phases)},
                 {"mean_stance_slip_m", json_number(res.mean_slip_m)},
                 {"max_stance_slip_m", json_number(res.max_slip_m)},
                 {"stance_phases_from", res.stance_phases_from},
                 {"min_swing_clearance_m", json_number(res.min_swing_clearance_m)},
                 {"swing_samples", static_cast<int64_t>(res.swing_samples)}};
  nlohmann::json by_gait = nlohmann::json::object();
  for (const RunResult::GaitSlip& g : res.gait_slips)
    by_gait[g.gait] = {{"stance_phases", static_cast<int64_t>(g.stance_phases)},
                       {"mean_stance_slip_m", json_number(g.mean_slip_m)},
                       {"max_stance_slip_m", json_number(g.max_slip_m)}};
  j["motion"]["stance_slip_by_gait"] = by_gait;
  if (res.has_battery)
    j["energy"] = {{"energy_J", json_number(res.energy_J)},
                   {"mean_power_W", json_number(res.mean_power_W)},
                   {"mean_current_A", json_number(res.mean_current_A)},
                   {"projected_runtime_min", json_number(res.projected_runtime_min)},
                   {"electronics_energy_J", json_number(res.electronics_energy_J)},
                   {"electronics_power_W", json_number(res.electronics_power_W)},
                   {"electronics_current_A", json_number(res.electronics_current_A)},
                   {"servos_only_runtime_min", json_number(res.servos_only_runtime_min)}};
  if (!res.observer_error.empty()) j["observer_error"] = res.observer_error;
  // The outputs.
  j["telemetry"] = res.telemetry_path;
  j["telemetry_rows"] = static_cast<int64_t>(res.telemetry_rows);
  j["telemetry_rate_Hz"] = json_number(info.telemetry_rate_Hz);
  // Where the result comes from: the build, the model file, the drive, the seed, the contact.
  const RunProvenance& pv = res.provenance;
  j["provenance"] = {
      {"git_commit", pv.git_commit},
      {"git_tree", pv.git_tree},
      {"model_sha256", pv.model_sha256},
      {"drive", pv.drive},
      {"firmware_sha256", pv.firmware_sha256.empty() ? OrderedJson(nullptr) : OrderedJson(pv.firmware_sha256)},
      {"seed", pv.seed},
      {"contact_model", pv.contact_model}};
  // The protections that acted, in time order.
  OrderedJson events = OrderedJson::array();
  for (const ProtectionEvent& e : res.events) {
    OrderedJson x = OrderedJson::object();
    x["t_s"] = json_number(e.t_s);
    x["step"] = e.step;
    x["kind"] = e.kind;
    x["channel"] = e.channel.empty() ? OrderedJson(nullptr) : OrderedJson(e.channel);
    if (e.servo >= 0) x["servo"] = e.servo;
    x["detail"] = e.detail;
    x["message"] = e.message();
    events.push_back(std::move(x));
  }
  j["events"] = std::move(events);
  j["events_dropped"] = static_cast<int64_t>(res.events_dropped);
  // The controller's parameter set: its hash, the files, the values unlike the model's.
  if (!parameters.sha256.empty()) {
    OrderedJson overrides = OrderedJson::object();
    for (const auto& [name, value] : parameters.overrides) overrides[name] = OrderedJson::parse(value);
    j["parameters"] = {{"sha256", parameters.sha256}, {"files", parameters.files}, {"overrides", overrides}};
  }

  // Written whole to summary.json.partial, then renamed: a summary.json is always complete.
  try {
    write_file_atomically(path, json_text(j));
  } catch (const OutputError& e) {
    throw RunError(e.what());
  }
}

}  // namespace hyperdog::sim
