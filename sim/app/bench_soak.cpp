// hyperdog bench --soak: a long scenario through the run loop (telemetry, expectations, stance
// slip, as `hyperdog run`), with this process's resident memory sampled on simulated time; the
// figures as a table and the growth after the first interval against a bound.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/app/commands.hpp"
#include "sim/app/soak.hpp"
#include "sim/model/model_error.hpp"
#include "sim/run/runner.hpp"

namespace hyperdog::sim {
namespace {

using Clock = std::chrono::steady_clock;

// One memory sample, at a simulated time.
struct Sample {
  double t_s = 0.0;      // simulated [s]
  double wall_s = 0.0;   // since the run began [s]
  ProcessMemory memory;  // VmRSS, VmHWM [KiB]
};

// A number as %g prints it.
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// One table row; `first`: the first sample after t = 0, the reference for the growth column
// (null for the row of t = 0).
void print_sample(const Sample& s, const Sample* first, double sample_s) {
  std::printf("  %8g %6g %11lld %11lld", s.t_s, s.t_s / sample_s, static_cast<long long>(s.memory.rss_KiB),
              static_cast<long long>(s.memory.hwm_KiB));
  if (first)
    std::printf(" %+13lld", static_cast<long long>(s.memory.rss_KiB - first->memory.rss_KiB));
  else
    std::printf(" %13s", "-");
  std::printf(" %9.1f\n", s.wall_s);
  std::fflush(stdout);
}

}  // namespace

int bench_soak_command(const BenchArgs& args) {
  try {
    ScenarioOverrides overrides;
    overrides.params_file = args.params_file;
    const Scenario s = load_scenario(args.soak_scenario, overrides);
    const auto total_steps = static_cast<int64_t>(std::llround(s.duration_s / s.timestep_s));
    const auto sample_steps = static_cast<int64_t>(std::llround(args.soak_sample_s / s.timestep_s));
    if (sample_steps < 1 || std::abs(static_cast<double>(sample_steps) * s.timestep_s - args.soak_sample_s) > 1e-9)
      throw RunError("--sample-s " + number(args.soak_sample_s) + ": not a whole number of physics steps (" +
                     number(s.timestep_s) + " s)");
    if (total_steps < 2 * sample_steps)
      throw RunError(args.soak_scenario + ": " + number(s.duration_s) + " s simulated gives fewer than two samples " +
                     number(args.soak_sample_s) + " s apart (--sample-s): nothing to compare with the first");
    const LoadedModel model = load_model(s.model_path);

    // Samples at t = 0 (model loaded, nothing built) and every sample_steps; the list is
    // reserved here so that taking a sample allocates nothing.
    std::vector<Sample> samples;
    samples.reserve(static_cast<size_t>(total_steps / sample_steps) + 1);
    std::printf("hyperdog bench --soak: %s (%s), %g s simulated; this process's memory every %g s simulated\n",
                s.name.c_str(), args.soak_scenario.c_str(), s.duration_s, args.soak_sample_s);
    std::printf("  %8s %6s %11s %11s %13s %9s\n", "t [s]", "n", "VmRSS [KiB]", "VmHWM [KiB]", "RSS-1st [KiB]",
                "wall [s]");
    const Clock::time_point t0 = Clock::now();
    samples.push_back({0.0, 0.0, read_process_memory()});
    print_sample(samples[0], nullptr, args.soak_sample_s);

    RunOptions o;
    o.out_dir = args.soak_out;
    o.progress_steps = sample_steps;
    o.progress = [&](int64_t steps_done, int64_t, double t_s) {
      if (steps_done % sample_steps != 0) return;
      samples.push_back({t_s, std::chrono::duration<double>(Clock::now() - t0).count(), read_process_memory()});
      print_sample(samples.back(), &samples[1], args.soak_sample_s);
    };
    const RunResult r = run_scenario(s, model, o);
    if (r.status == RunStatus::kDiverged) {
      std::fprintf(stderr, "diverged: %s\n", r.stop_reason.c_str());
      return kExitDiverged;
    }
    if (samples.size() < 3 || samples[1].memory.rss_KiB < 0) {
      std::fprintf(stderr, "error: cannot read this process's memory from /proc/self/status\n");
      return kExitBadInput;
    }

    // Growth after the first interval: its samples (t = 0 and the first) against all later ones.
    std::vector<double> rss, hwm;
    for (const Sample& x : samples) {
      rss.push_back(static_cast<double>(x.memory.rss_KiB));
      hwm.push_back(static_cast<double>(x.memory.hwm_KiB));
    }
    const auto split = [](const std::vector<double>& v) {
      return growth_after(std::span(v).first(2), std::span(v).subspan(2));
    };
    const Growth rss_growth = split(rss), hwm_growth = split(hwm);
    const bool ok = rss_growth.within(args.max_rss_growth_KiB) && hwm_growth.within(args.max_rss_growth_KiB);
    std::printf(
        "VmRSS from the first sample (%g s) to the last (%g s): %+.0f KiB; largest later VmRSS %+.0f KiB, "
        "VmHWM %+.0f KiB against the first %g s; bound %.0f KiB: %s\n",
        samples[1].t_s, samples.back().t_s, rss.back() - rss[1], rss_growth.growth, hwm_growth.growth,
        args.soak_sample_s, args.max_rss_growth_KiB, ok ? "ok" : "EXCEEDED");
    std::printf("%.0f s simulated in %.1f s wall (%.1fx real time); %zu telemetry rows in %s\n", r.sim_time_s,
                r.wall_time_s, r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0, r.telemetry_rows,
                r.telemetry_path.c_str());
    for (const ExpectationResult& e : r.expectations)
      std::printf("  %s %-24s %s\n", e.passed ? "pass" : "FAIL", e.name.c_str(), e.reason.c_str());
    if (!ok) {
      std::fprintf(stderr,
                   "soak: memory grew by %.0f KiB (VmRSS) / %.0f KiB (VmHWM) after the first %g s, more "
                   "than %.0f KiB\n",
                   rss_growth.growth, hwm_growth.growth, args.soak_sample_s, args.max_rss_growth_KiB);
      return kExitFailed;
    }
    return r.passed ? kExitOk : kExitFailed;
  } catch (const ModelError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  } catch (const RunError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  }
  return kExitBadInput;
}

}  // namespace hyperdog::sim
