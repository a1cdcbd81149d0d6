#pragma once
// Runs one scenario headless: builds the world, steps it for the scenario's duration,
// writes telemetry.csv while it goes and summary.json at the end. A run stops early at the
// first diverged step (divergence.hpp) or when asked to (a signal handler's flag).

#include <Eigen/Geometry>
#include <csignal>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/mcap/mcap_writer.hpp"
#include "sim/model/loaded_model.hpp"
#include "sim/physics/world.hpp"
#include "sim/run/divergence.hpp"
#include "sim/run/expectations.hpp"
#include "sim/run/protection_events.hpp"
#include "sim/run/scenario_sim.hpp"
#include "sim/scenario/scenario.hpp"

namespace hyperdog::sim {

/// A run that could not start or finish (unwritable output, ...); exit code 2.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where a run's results come from beyond the scenario file: the build, the model file, the
/// drive and the seed (summary.json's "provenance").
struct RunProvenance {
  std::string git_commit = "unknown";  // the build's `git rev-parse HEAD`, "unknown" without git
  std::string git_tree = "unknown";    // the build's tree: "clean", "dirty", "unknown"
  std::string firmware_sha256;         // the firmware build's source hash (firmware in the loop); else empty
  // Set by run_scenario:
  std::string model_sha256;   // SHA-256 of the model file's bytes
  std::string drive;          // "controller" (in-process), "firmware", "servo hold", "PD hold"
  uint64_t seed = 0;          // the seed the run used
  std::string contact_model;  // the world's paw contact: "solver" or "compliant"
};

struct RunOptions {
  std::string out_dir;             // created if missing
  double telemetry_rate_Hz = 0.0;  // 0: the scenario's rate
  /// Runs the controller drive instead of controller::step when set: the firmware in the
  /// loop (sim/app/firmware_loop.hpp); the summary says `firmware_in_loop: true` then.
  ExternalControllerFactory external_controller;
  /// The build's part of the provenance (the CLI knows it); run_scenario adds the rest.
  RunProvenance provenance;
  /// Called with the state before the first step (0) and after every step (steps done), e.g.
  /// to render video frames. An exception from it is reported in RunResult::observer_error
  /// and the summary; the run, its telemetry and its summary go on without the observer.
  /// The tracker tells how the expectations stand so far.
  std::function<void(const ScenarioSim&, int64_t steps_done, const ExpectationTracker& expectations)> observer;
  /// Limits of the divergence check after every step.
  DivergenceLimits divergence;
  /// Read once per step: a non-zero value (a signal number, set by a signal handler) stops the
  /// run after the current step, as interrupted by that signal. Null: never.
  const volatile std::sig_atomic_t* stop_signal = nullptr;
  /// Called every progress_steps steps (and not at all when empty), e.g. for a progress line.
  std::function<void(int64_t steps_done, int64_t total_steps, double sim_time_s)> progress;
  int64_t progress_steps = 100;
  /// Records the run as an MCAP file of ROS 2 messages here (sim/run/mcap_recording.hpp):
  /// PATH.partial while it runs, renamed at the end; empty: none.
  std::string mcap_path;
  mcap::Compression mcap_compression = mcap::Compression::kZstd;
};

/// How a run ended: every step done, stopped at a diverged step, or stopped by a signal.
enum class RunStatus { kCompleted, kDiverged, kInterrupted };
const char* to_string(RunStatus s);  // "completed", "diverged", "interrupted"

struct RunResult {
  std::string scenario;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  int64_t steps = 0;
  double steps_per_s = 0.0;
  Eigen::Isometry3d final_base_pose = Eigen::Isometry3d::Identity();
  std::string summary_path;
  std::string telemetry_path;
  size_t telemetry_rows = 0;
  std::string mcap_path;  // the MCAP file written; empty: none
  uint64_t mcap_messages = 0;
  std::vector<RandomDraw> randomized;  // the scenario's `randomize:` draws for this seed (sim/run/randomize.hpp)
  // Motion: base displacement and the slip of the feet per stance phase.
  std::vector<std::string> feet;  // the run's feet (ScenarioSim::feet()), link names
  std::string feet_rule;          // why they are the feet: "named", "twin paws", ... (sim/model/feet.hpp)
  Eigen::Vector3d displacement_m = Eigen::Vector3d::Zero();
  double distance_m = 0.0;  // horizontal
  size_t stance_phases = 0;
  double mean_slip_m = 0.0;
  double max_slip_m = 0.0;
  std::string stance_phases_from;  // "controller" (touchdown to lift-off) or "contact force"
  struct GaitSlip {
    std::string gait;  // "trot", "walk", "short_trot", "give_hand"
    size_t stance_phases = 0;
    double mean_slip_m = 0.0, max_slip_m = 0.0;
  };
  std::vector<GaitSlip> gait_slips;  // controller phases: per gait type with phases
  double min_swing_clearance_m = std::numeric_limits<double>::quiet_NaN();  // NaN: no swing sample
  size_t swing_samples = 0;
  // Energy (models with a battery): drawn from the battery (servos and electronics), and the
  // runtime it projects down to the pack's cut-off voltage.
  bool has_battery = false;
  double energy_J = 0.0;
  double mean_power_W = 0.0;
  double mean_current_A = 0.0;
  double projected_runtime_min = 0.0;    // full battery at this run's mean current, down to the cut-off
  double electronics_energy_J = 0.0;     // the electronics' share of energy_J
  double electronics_power_W = 0.0;      // their mean power from the pack (regulator losses included)
  double electronics_current_A = 0.0;    // their share of mean_current_A
  double servos_only_runtime_min = 0.0;  // the projection without the electronics' current
  std::string observer_error;            // what the observer threw, empty if nothing
  // How it ended. A run that did not complete passes nothing: every expectation is failed
  // with stop_reason as its reason and no value.
  RunStatus status = RunStatus::kCompleted;
  std::optional<Divergence> divergence;       // kDiverged: what tripped
  int stop_signal = 0;                        // kInterrupted: the signal
  std::string stop_reason;                    // one line; empty when completed
  DivergenceChecker::Peaks divergence_peaks;  // how close each checked quantity came to its limit (fractions)
  RunProvenance provenance;                   // the options' build fields, the model hash, drive and seed
  // Protections that acted, in time order (the first ProtectionEvents::kMaxEvents), and how
  // many more were seen.
  std::vector<ProtectionEvent> events;
  size_t events_dropped = 0;
  // Expectations: each one's metric and verdict; passed when every one passed.
  std::vector<ExpectationResult> expectations;
  bool passed = true;
};

/// Runs a scenario on its model (load_model(scenario.model_path)), writing into
/// options.out_dir. Throws ModelError, ScenarioError, RunError.
RunResult run_scenario(const Scenario& scenario, const LoadedModel& model, const RunOptions& options);

}  // namespace hyperdog::sim
