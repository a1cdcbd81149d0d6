// hyperdog run: one scenario, headless; a progress line on stderr, SIGINT/SIGTERM/SIGHUP stop
// the run cleanly after the current step.

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "render/options.hpp"
#include "sim/app/build_info.hpp"
#include "sim/app/commands.hpp"
#include "sim/app/firmware_loop.hpp"
#include "sim/model/model_error.hpp"
#include "sim/run/runner.hpp"

namespace hyperdog::sim {

namespace {

using Clock = std::chrono::steady_clock;

// The signal that asked the run to stop; 0: none. Set by the handler, read once per step.
volatile std::sig_atomic_t g_stop_signal = 0;

void record_stop_signal(int signal) {
  g_stop_signal = signal;
}

// While it lives, SIGINT, SIGTERM and SIGHUP set g_stop_signal instead of ending the process
// (a signal found ignored, as a shell leaves it for a background job, stays ignored).
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    for (size_t i = 0; i < kCount; ++i) {
      struct sigaction sa {};
      sa.sa_handler = record_stop_signal;
      sigemptyset(&sa.sa_mask);
      sa.sa_flags = SA_RESTART;
      installed_[i] = sigaction(kSignals[i], nullptr, &old_[i]) == 0 && old_[i].sa_handler != SIG_IGN &&
                      sigaction(kSignals[i], &sa, nullptr) == 0;
    }
  }
  ~StopSignals() {
    for (size_t i = 0; i < kCount; ++i)
      if (installed_[i]) sigaction(kSignals[i], &old_[i], nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  static constexpr size_t kCount = 3;
  static constexpr int kSignals[kCount] = {SIGINT, SIGTERM, SIGHUP};
  struct sigaction old_[kCount] {};
  bool installed_[kCount] = {};
};

// The progress line on stderr: simulated time, x real time, ETA; at most every 0.25 s of wall
// time. On a terminal it rewrites one line and erases it at the end; elsewhere one line each.
class ProgressLine {
 public:
  ProgressLine(std::string name, bool terminal) : name_(std::move(name)), terminal_(terminal) {}
  void operator()(int64_t steps_done, int64_t total_steps, double sim_time_s) {
    const Clock::time_point now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    const double wall_s = std::chrono::duration<double>(now - start_).count();
    const double total_s = sim_time_s * static_cast<double>(total_steps) / static_cast<double>(steps_done);
    const double rtf = wall_s > 0.0 ? sim_time_s / wall_s : 0.0;
    const double eta_s = rtf > 0.0 ? (total_s - sim_time_s) / rtf : 0.0;
    std::fprintf(stderr, "%s%s: %.1f of %.1f s simulated, %.1fx real time, ETA %.1f s%s", terminal_ ? "\r" : "",
                 name_.c_str(), sim_time_s, total_s, rtf, eta_s, terminal_ ? "\033[K" : "\n");
    std::fflush(stderr);
    printed_ = true;
  }
  /// Erases the line on a terminal.
  void finish() {
    if (terminal_ && printed_) std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  }

 private:
  std::string name_;
  bool terminal_;
  bool printed_ = false;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = start_;
};

// What a run printed: times, final pose, motion, energy, outputs and each expectation.
void print_report(const RunArgs& args, const RunResult& r, const RunRecorder* recorder,
                  const std::string& video_error) {
  const Eigen::Vector3d p = r.final_base_pose.translation();
  std::printf("%s: %.3f s simulated in %.3f s wall (%.0f steps/s, %.0fx real time)\n", r.scenario.c_str(), r.sim_time_s,
              r.wall_time_s, r.steps_per_s, r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0);
  if (!r.randomized.empty()) {
    std::printf("  randomized:");
    for (const RandomDraw& d : r.randomized) std::printf(" %s %.6g", d.name.c_str(), d.value);
    std::printf("\n");
  }
  std::printf("  final base position [m]: %.4f %.4f %.4f\n", p.x(), p.y(), p.z());
  if (r.stance_phases > 0)
    std::printf("  moved %.3f m; %zu stance phases, slip per stance mean %.1f mm, max %.1f mm\n", r.distance_m,
                r.stance_phases, r.mean_slip_m * 1000, r.max_slip_m * 1000);
  for (const RunResult::GaitSlip& g : r.gait_slips)
    std::printf("  %s: %zu stance phases, slip per stance mean %.1f mm, max %.1f mm\n", g.gait.c_str(), g.stance_phases,
                g.mean_slip_m * 1000, g.max_slip_m * 1000);
  if (r.swing_samples > 0) std::printf("  min swing clearance %.1f mm\n", r.min_swing_clearance_m * 1000);
  if (r.has_battery)
    std::printf(
        "  energy: %.1f J, mean %.2f W at %.3f A (electronics %.2f W, %.3f A); a full battery lasts %.0f min at "
        "this rate to its cut-off (%.0f min for the servos alone)\n",
        r.energy_J, r.mean_power_W, r.mean_current_A, r.electronics_power_W, r.electronics_current_A,
        r.projected_runtime_min, r.servos_only_runtime_min);
  std::printf("  summary:   %s\n  telemetry: %s (%zu rows)\n", r.summary_path.c_str(), r.telemetry_path.c_str(),
              r.telemetry_rows);
  if (!r.mcap_path.empty())
    std::printf("  mcap:      %s (%llu messages)\n", r.mcap_path.c_str(),
                static_cast<unsigned long long>(r.mcap_messages));
  if (recorder && video_error.empty()) {
    if (!args.video.video_path.empty())
      std::printf("  video:     %s (%lld frames)\n", args.video.video_path.c_str(),
                  static_cast<long long>(recorder->frames()));
    if (!args.video.frames_dir.empty()) std::printf("  frames:    %s/\n", args.video.frames_dir.c_str());
  }
  if (r.status != RunStatus::kCompleted)
    std::printf("  %s: %s\n", r.status == RunStatus::kDiverged ? "DIVERGED" : "INTERRUPTED", r.stop_reason.c_str());
  // The protections that acted, then each expectation.
  for (const ProtectionEvent& e : r.events) std::printf("  event: %s (%s)\n", e.message().c_str(), e.detail.c_str());
  if (r.events_dropped > 0)
    std::printf("  event: ... and %zu more (summary.json keeps the first %zu)\n", r.events_dropped,
                ProtectionEvents::kMaxEvents);
  for (const ExpectationResult& e : r.expectations)
    std::printf("  %s %-24s %s\n", e.passed ? "pass" : "FAIL", e.name.c_str(), e.reason.c_str());
}

}  // namespace

int run_command(const RunArgs& args) {
  try {
    ScenarioOverrides overrides;
    overrides.seed = args.seed;
    overrides.params_file = args.params_file;
    if (args.draw_pwm_phase && args.firmware)
      throw ScenarioError("--draw-pwm-phase: the firmware in the loop sets its own PWM phase: drop one of the two");
    overrides.draw_pwm_phase = args.draw_pwm_phase;
    if (!args.contact_model.empty()) {
      PawContact contact = PawContact::kSolver;
      if (!parse_paw_contact(args.contact_model, contact))
        throw ScenarioError("--contact-model '" + args.contact_model + "': must be solver or compliant");
      overrides.contact_model = contact;
    }
    const Scenario s = load_scenario(args.scenario, overrides);
    RunOptions o;
    o.out_dir = args.out_dir;
    o.telemetry_rate_Hz = args.telemetry_rate_Hz;
    if (args.firmware) o.external_controller = firmware_in_loop();
    o.provenance.git_commit = git_commit();
    o.provenance.git_tree = git_tree();
    if (args.firmware) o.provenance.firmware_sha256 = firmware_source_sha256();
    // Video and frames: set up before the run, so bad options fail before any simulation.
    std::unique_ptr<RunRecorder> recorder;
    render::validate(args.video.render);                 // a bad --camera or size is an error even without a video
    const LoadedModel model = load_model(s.model_path);  // the one read of the model file
    if (args.video.wanted()) {
      std::error_code ec;
      std::filesystem::create_directories(args.out_dir, ec);  // videos often go next to the summary
      recorder = std::make_unique<RunRecorder>(args.video, s, model.spec);
      o.observer = [&recorder](const ScenarioSim& sim, int64_t steps, const ExpectationTracker& expectations) {
        (*recorder)(sim, steps, expectations);
      };
    }
    // Progress on a terminal or on request; a stop signal ends the run after its step.
    std::unique_ptr<ProgressLine> progress;
    if (!args.quiet && (args.progress || isatty(STDERR_FILENO))) {
      progress = std::make_unique<ProgressLine>(s.name, isatty(STDERR_FILENO) != 0);
      o.progress = [&progress](int64_t k, int64_t total, double t_s) { (*progress)(k, total, t_s); };
    }
    const StopSignals stop_signals;
    o.stop_signal = &g_stop_signal;
    o.mcap_path = args.mcap_path;
    o.mcap_compression = args.mcap_compression == "none" ? mcap::Compression::kNone : mcap::Compression::kZstd;
    const RunResult r = run_scenario(s, model, o);
    if (progress) progress->finish();
    std::string video_error = r.observer_error;
    if (recorder && video_error.empty()) {
      try {
        recorder->finish();
      } catch (const std::exception& e) {
        video_error = e.what();
      }
    }
    if (!args.quiet) print_report(args, r, recorder.get(), video_error);
    if (r.status == RunStatus::kDiverged) {
      std::fprintf(stderr, "diverged: %s (summary.json and the telemetry up to that step are written)\n",
                   r.stop_reason.c_str());
      return kExitDiverged;
    }
    if (r.status == RunStatus::kInterrupted) return 128 + r.stop_signal;
    if (!video_error.empty()) {
      std::fprintf(stderr, "error: video: %s (summary and telemetry are written)\n", video_error.c_str());
      return kExitBadInput;
    }
    return r.passed ? kExitOk : kExitFailed;
  } catch (const ModelError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  } catch (const RunError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  }
  return kExitBadInput;
}

}  // namespace hyperdog::sim
