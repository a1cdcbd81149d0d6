// The headless run loop: a ScenarioSim stepped for the scenario's duration, telemetry
// streamed as it goes, the summary at the end.

#include "sim/run/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "sim/run/expectations.hpp"
#include "sim/run/stance_slip.hpp"
#include "sim/run/summary.hpp"
#include "sim/run/telemetry.hpp"

namespace hyperdog::sim {

namespace fs = std::filesystem;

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
  const char* drive = s.drive == Drive::kController ? "controller" : (sim.twin() ? "servo hold" : "PD hold");
  write_summary(res.summary_path, res, s, {drive, static_cast<bool>(options.external_controller), rate});
  return res;
}

}  // namespace hyperdog::sim
