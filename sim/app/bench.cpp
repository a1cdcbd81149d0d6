// hyperdog bench: steps per second on one core for fixed workloads, and what the twin's
// actuator and sensor models cost inside a step. `--soak` is bench_soak.cpp.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "sim/app/bench_pipeline.hpp"
#include "sim/app/bench_workloads.hpp"
#include "sim/app/commands.hpp"
#include "sim/model/model_error.hpp"
#include "sim/run/expectations.hpp"
#include "sim/run/scenario_sim.hpp"
#include "sim/run/stance_slip.hpp"

namespace hyperdog::sim {
namespace {

// A trot with a link loss and ten expectations, one of each kind a run can measure.
std::string expectations_yaml(const std::string& model_path) {
  return "model: " + model_path +
         "\n"
         "duration_s: 5.5\n"
         "initial: {drop_m: 0.002}\n"
         "gamepad:\n"
         "  events:\n"
         "    - {t: 0.5, tap: start}\n"
         "    - {t: 1.0, tap: y}\n"
         "    - {t: 1.5, tap: back}\n"
         "    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}\n"
         "  link_loss:\n"
         "    - {from_s: 4.0, to_s: 5.5}\n"
         "expect:\n"
         "  - no_fall: {}\n"
         "  - distance: {min_m: 0.1, direction_deg: 0, from_s: 2}\n"
         "  - heading_change: {min_deg: -30, max_deg: 30}\n"
         "  - height: {min_m: 0.15, max_m: 0.35}\n"
         "  - max_tilt: {max_deg: 10}\n"
         "  - max_stance_slip: {max_m: 0.02}\n"
         "  - max_tracking_error: {max_deg: 20}\n"
         "  - max_servo_current: {max_A: 5}\n"
         "  - event: {event: stopped, within_s: 1.2, after: link_loss}\n"
         "  - signal: {signal: roll_deg, stat: max, max: 10}\n";
}

constexpr int kUpdateRepeats = 10;  // calls per step when a per-step update is timed alone

}  // namespace

int bench_command(const BenchArgs& args) {
  if (args.vs_mujoco) return bench_vs_mujoco_command(args);
  if (!args.soak_scenario.empty()) return bench_soak_command(args);
  if (args.memory) return bench_memory_command(args);
  LoadedModel file;
  try {
    file = load_model(args.model);
  } catch (const ModelError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }

  const ModelSpec& model = file.spec;
  // --params: the controller workloads (and the servo holds' calibration) use these values.
  ParamSettings params;
  try {
    if (!args.params_file.empty()) params = load_params_file(args.params_file);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }

  const bool twin = file.twin.has_value();
  std::vector<BenchWorkload> workloads = bench_workloads(file, args.model, params);
  PawContact contact{};
  if (!args.contact_model.empty()) {
    if (!parse_paw_contact(args.contact_model, contact)) {
      std::fprintf(stderr, "error: --contact-model '%s': must be 'solver' or 'compliant'\n",
                   args.contact_model.c_str());
      return kExitBadInput;
    }
    for (BenchWorkload& wl : workloads) wl.scenario.contact_model = contact;
  }
  std::printf("hyperdog bench: %s, %.0f Hz physics, %.1f s simulated x %d repeats, one core (medians)\n",
              model.name.c_str(), 1000.0, args.seconds, args.repeat);
  if (!args.params_file.empty()) std::printf("  controller parameters: %s\n", args.params_file.c_str());
  if (!args.contact_model.empty()) std::printf("  paw contact: %s\n", args.contact_model.c_str());
  for (BenchWorkload& wl : workloads) {
    std::vector<double> rates;
    double final_z = 0.0;
    try {
      for (int r = 0; r < args.repeat; ++r) {
        ScenarioSim sim(wl.scenario, file);
        // Settle for 1 s untimed, then time the workload.
        for (int k = 0; k < kBenchSettleSteps; ++k) sim.step();
        const auto steps = static_cast<int64_t>(std::llround(args.seconds / wl.scenario.timestep_s));
        const auto t0 = std::chrono::steady_clock::now();
        for (int64_t k = 0; k < steps; ++k) {
          if (wl.targets) wl.targets(sim.world().time_s(), sim.hold().target);
          sim.step();
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        rates.push_back(static_cast<double>(steps) / wall);
        final_z = sim.robot().base_pose().translation().z();
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return kExitBadInput;
    }
    std::printf("  %-42s %8.0f steps/s  %6.1f us/step  (min %.0f, max %.0f; base z %.3f m)\n", wl.name.c_str(),
                bench_median(rates), 1e6 / bench_median(rates), *std::min_element(rates.begin(), rates.end()),
                *std::max_element(rates.begin(), rates.end()), final_z);
  }

  // The twin's own cost: servo, paw, battery and sensor models alone, per step, against a
  // standing robot (the same calls ScenarioSim makes around each physics step).
  if (twin) {
    const auto stand =
        std::find_if(workloads.begin(), workloads.end(), [](const BenchWorkload& w) { return w.key == "stand"; });
    ScenarioSim sim(stand->scenario, file);
    for (int k = 0; k < 1000; ++k) sim.step();
    HyperdogTwin models(sim.twin()->params(), sim.robot(), 1);
    std::vector<double> per_step_us;
    for (int r = 0; r < args.repeat; ++r) {
      constexpr int kCalls = 200000;
      const auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < kCalls; ++k) {
        models.apply_actuators();
        models.update_sensors();
      }
      per_step_us.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / kCalls *
                            1e6);
    }
    std::printf("  %-42s %8.2f us/step (median; the robot is not stepped here)\n",
                "twin models alone (servos+paws+battery+sensors)", bench_median(per_step_us));
  }

  // The runner's per-step work besides the step, on the ten-expectation trot: the stance slip
  // update, then the expectation tracker's update, each timed over kUpdateRepeats calls per step.
  if (twin) {
    std::vector<double> slip_us, tracker_us;
    try {
      Scenario s = parse_scenario(expectations_yaml(args.model), "(bench)");
      s.controller_params = params;
      const auto steps = static_cast<int64_t>(std::llround(s.duration_s / s.timestep_s));
      for (int r = 0; r < args.repeat; ++r) {
        ScenarioSim sim(s, file);
        StanceSlip slip(sim.model(), sim.feet().links);
        ExpectationTracker tracker(s, sim);
        double slip_s = 0.0, tracker_s = 0.0;
        for (int64_t k = 0; k < steps; ++k) {
          sim.step();
          const auto t0 = std::chrono::steady_clock::now();
          for (int i = 0; i < kUpdateRepeats; ++i) slip.update(sim.robot(), s.timestep_s);
          const auto t1 = std::chrono::steady_clock::now();
          for (int i = 0; i < kUpdateRepeats; ++i) tracker.update(sim, slip);
          const auto t2 = std::chrono::steady_clock::now();
          slip_s += std::chrono::duration<double>(t1 - t0).count();
          tracker_s += std::chrono::duration<double>(t2 - t1).count();
        }
        slip_us.push_back(slip_s / static_cast<double>(steps * kUpdateRepeats) * 1e6);
        tracker_us.push_back(tracker_s / static_cast<double>(steps * kUpdateRepeats) * 1e6);
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return kExitBadInput;
    }
    std::printf("  %-42s %8.3f us/step (median)\n", "stance slip update (4 paws)", bench_median(slip_us));
    std::printf("  %-42s %8.3f us/step (median)\n", "expectation tracker update (10 expectations)",
                bench_median(tracker_us));
  }
  if (twin) return bench_pipeline(args, file, workloads.back().scenario);  // the last workload: the trot
  return kExitOk;
}

}  // namespace hyperdog::sim
