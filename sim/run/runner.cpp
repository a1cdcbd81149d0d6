// The headless run loop: a ScenarioSim stepped for the scenario's duration (or to the first
// diverged step, or a stop signal), telemetry streamed as it goes, the summary at the end.

#include "sim/run/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "sim/model/sha256.hpp"
#include "sim/run/expectations.hpp"
#include "sim/run/mcap_recording.hpp"
#include "sim/run/output_file.hpp"
#include "sim/run/stance_slip.hpp"
#include "sim/run/summary.hpp"
#include "sim/run/telemetry.hpp"

namespace hyperdog::sim {

namespace fs = std::filesystem;

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::kCompleted:
      return "completed";
    case RunStatus::kDiverged:
      return "diverged";
    case RunStatus::kInterrupted:
      return "interrupted";
  }
  return "completed";
}

namespace {

// The one line that says why a run stopped early.
std::string interrupt_reason(int signal, int64_t step, double t_s) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "run interrupted at t = %.3f s (step %lld) by signal %d (%s)", t_s,
                static_cast<long long>(step), signal, strsignal(signal));
  return buf;
}

}  // namespace

RunResult run_scenario(const Scenario& s, const LoadedModel& model, const RunOptions& options) {
  // Outputs first: an unwritable folder fails before any simulation.
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec || !fs::is_directory(options.out_dir))
    throw RunError(options.out_dir + ": cannot create the output folder" + (ec ? ": " + ec.message() : ""));
  // No stale outputs: a run that fails leaves no earlier run's summary or telemetry behind.
  for (const char* f : {"summary.json", "summary.json.partial", "telemetry.csv", "telemetry.csv.partial"}) {
    const fs::path stale = fs::path(options.out_dir) / f;
    if (fs::symlink_status(stale, ec).type() == fs::file_type::not_found) continue;
    fs::remove(stale, ec);
    if (ec) throw RunError(stale.string() + ": cannot remove the earlier run's file: " + ec.message());
  }

  ScenarioSim sim(s, model, options.external_controller);
  // Provenance: the build (from the options), the model file's hash, the drive and the seed.
  RunProvenance provenance = options.provenance;
  try {
    provenance.model_sha256 = sha256_file_hex(s.model_path);
  } catch (const std::runtime_error& e) {
    throw RunError(e.what());
  }
  provenance.drive = s.drive != Drive::kController ? (sim.twin() ? "servo hold" : "PD hold")
                     : options.external_controller ? "firmware"
                                                   : "controller";
  if (!options.external_controller) provenance.firmware_sha256.clear();
  provenance.seed = s.seed;
  provenance.contact_model = sim.world().params().contact_model == ContactModel::kCompliant ? "compliant" : "solver";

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
  try {
    csv.open(res.telemetry_path, layout.columns());
  } catch (const OutputError& e) {
    throw RunError(e.what());
  }

  // The MCAP recording: an earlier file at its path goes first; a bad path fails here.
  std::unique_ptr<McapRecording> mcap;
  if (!options.mcap_path.empty()) {
    if (fs::symlink_status(options.mcap_path, ec).type() == fs::file_type::regular) fs::remove(options.mcap_path, ec);
    try {
      mcap = std::make_unique<McapRecording>(sim, options.mcap_path, options.mcap_compression, s.model_path);
    } catch (const std::exception& e) {
      csv.discard();  // the run never started: no telemetry.csv.partial is left
      throw RunError(e.what());
    }
    res.mcap_path = options.mcap_path;
  }

  // The loop: simulated time only; the wall clock is only measured.
  StanceSlip slip(sim);
  ExpectationTracker expectations(s, sim);
  ProtectionEvents protections(sim);
  DivergenceChecker divergence(sim.model(), model.twin ? &*model.twin : nullptr, sim.feet().links, options.divergence);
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
  const auto stop_requested = [&] { return options.stop_signal != nullptr && *options.stop_signal != 0; };
  // A failed telemetry or MCAP write (a full disk, an I/O error) ends the run there: bad output.
  const auto stopped_at = [&] {
    char at[96];
    std::snprintf(at, sizeof at, "; the run stopped at t = %.3f s (step %lld)", sim.world().time_s(),
                  static_cast<long long>(sim.world().steps()));
    return std::string(at);
  };
  try {
    // The initial state is checked too: the reference of the first step's energy balance.
    if (!divergence.check(sim)) res.status = RunStatus::kDiverged;
    layout.write(sim, csv);
    if (mcap) mcap->start(sim, expectations);
    if (res.status != RunStatus::kDiverged) observe(0);
    // A stop (divergence or signal) ends the run after its step; the telemetry ends with that
    // step's row, whether or not it is a sample time.
    if (res.status == RunStatus::kCompleted && stop_requested()) {
      res.status = RunStatus::kInterrupted;
      res.stop_signal = *options.stop_signal;
    }
    for (int64_t k = 1; k <= total_steps && res.status == RunStatus::kCompleted; ++k) {
      sim.step();
      if (!divergence.check(sim)) {
        res.status = RunStatus::kDiverged;
      } else if (stop_requested()) {
        res.status = RunStatus::kInterrupted;
        res.stop_signal = *options.stop_signal;
      }
      slip.update(sim);
      protections.update(sim);
      expectations.update(sim, slip);
      const bool row = k % steps_per_sample == 0 || res.status != RunStatus::kCompleted;
      if (row) layout.write(sim, csv);
      if (mcap) {
        mcap->after_step(sim, row, protections, expectations);
        // As the telemetry: what is recorded reaches the file at a steady pace.
        if (row && csv.rows() % 256 == 0) mcap->flush();
      }
      if (res.status != RunStatus::kDiverged) observe(k);  // a renderer gets no NaN state
      if (options.progress && k % options.progress_steps == 0) options.progress(k, total_steps, sim.world().time_s());
    }
    csv.commit();
  } catch (const OutputError& e) {
    throw RunError(e.what() + stopped_at());
  } catch (const mcap::McapError& e) {
    throw RunError(e.what() + stopped_at());
  }
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.steps = sim.world().steps();
  res.sim_time_s = sim.world().time_s();
  res.steps_per_s = res.wall_time_s > 0.0 ? static_cast<double>(res.steps) / res.wall_time_s : 0.0;
  res.final_base_pose = sim.robot().base_pose();
  res.telemetry_rows = csv.rows();
  res.randomized = sim.scenario().randomize.draws;
  res.distance_m = (res.final_base_pose.translation() - start).head<2>().norm();
  res.displacement_m = res.final_base_pose.translation() - start;
  for (int l : sim.feet().links) res.feet.push_back(sim.model().links[static_cast<size_t>(l)].name);
  res.feet_rule = to_string(sim.feet().rule);
  res.stance_phases = slip.stats().phases;
  res.mean_slip_m = slip.stats().mean_m();
  res.max_slip_m = slip.stats().max_m;
  res.stance_phases_from = slip.phases() == StanceSlip::Phases::kController ? "controller" : "contact force";
  static constexpr const char* kGaitNames[StanceSlip::kGaitTypes] = {"give_hand", "trot", "walk", "short_trot"};
  for (int g = 0; g < StanceSlip::kGaitTypes; ++g) {
    const SlipStats& st = slip.gait_stats(g);
    if (st.phases > 0) res.gait_slips.push_back({kGaitNames[g], st.phases, st.mean_m(), st.max_m});
  }
  if (slip.clearance().any()) res.min_swing_clearance_m = slip.clearance().min_m();
  res.swing_samples = slip.clearance().samples();
  res.expectations = expectations.results();
  res.passed = std::all_of(res.expectations.begin(), res.expectations.end(), [](const auto& e) { return e.passed; });
  res.divergence_peaks = divergence.peaks();
  res.provenance = std::move(provenance);
  res.events = protections.events();
  res.events_dropped = protections.dropped();
  // A run that stopped early passes nothing: every expectation fails with the reason.
  if (res.status == RunStatus::kDiverged) {
    res.divergence = divergence.divergence();
    res.stop_reason = res.divergence->reason();
  } else if (res.status == RunStatus::kInterrupted) {
    res.stop_reason = interrupt_reason(res.stop_signal, res.steps, res.sim_time_s);
  }
  if (res.status != RunStatus::kCompleted) {
    for (ExpectationResult& e : res.expectations) {
      e.passed = false;
      e.value = std::nan("");
      e.at_s = std::nan("");
      e.reason = res.stop_reason;
    }
    res.passed = false;
  }
  // The MCAP file ends with the final verdicts.
  if (mcap) {
    try {
      mcap->finish(static_cast<uint64_t>(res.steps) * sim.rates().dt_us * 1000, res.expectations);
    } catch (const std::exception& e) {
      throw RunError(e.what());
    }
    res.mcap_messages = mcap->messages();
  }
  if (const HyperdogTwin* twin = sim.twin()) {
    // Energy, and the runtime a full battery gives at this run's mean current down to the
    // cut-off voltage (with and without the electronics' share).
    const TwinReadout& r = twin->readout();
    const BatteryParams& b = twin->params().battery;
    res.has_battery = true;
    res.energy_J = r.energy_J;
    res.electronics_energy_J = r.electronics_energy_J;
    const double t = res.sim_time_s > 0.0 ? res.sim_time_s : std::nan("");  // a run stopped before its first step
    res.mean_power_W = r.energy_J / t;
    res.electronics_power_W = r.electronics_energy_J / t;
    res.mean_current_A = (b.initial_soc - r.battery_soc) * b.capacity_Ah * 3600.0 / t;
    // The electronics' charge: their energy at the mean terminal voltage of the run.
    const double mean_V = res.mean_current_A > 0.0 ? res.mean_power_W / res.mean_current_A : std::nan("");
    res.electronics_current_A = res.electronics_power_W > 0.0 ? res.electronics_power_W / mean_V : 0.0;
    res.projected_runtime_min = battery_runtime_min(b, res.mean_current_A);
    res.servos_only_runtime_min = battery_runtime_min(b, res.mean_current_A - res.electronics_current_A);
  }

  // Summary.
  const char* drive = s.drive == Drive::kController ? "controller" : (sim.twin() ? "servo hold" : "PD hold");
  SummaryParameters parameters;
  if (const controller::ControllerParams* p = sim.controller_params())
    parameters = {params_sha256(*p), s.controller_params.files, param_differences(*sim.model_controller_params(), *p)};
  write_summary(res.summary_path, res, sim.scenario(), {drive, static_cast<bool>(options.external_controller), rate},
                parameters);
  return res;
}

}  // namespace hyperdog::sim
