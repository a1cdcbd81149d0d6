// hyperdog bench: steps per second on one core for fixed workloads, and what the twin's
// actuator and sensor models cost inside a step. `--soak` is bench_soak.cpp.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "sim/app/commands.hpp"
#include "sim/model/model_error.hpp"
#include "sim/run/expectations.hpp"
#include "sim/run/scenario_sim.hpp"
#include "sim/run/stance_slip.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The standing pose: knees bent 90 deg, paws 5 mm above the ground.
Scenario stand_scenario(const std::string& model_path, bool actuator_models) {
  Scenario s;
  s.path = "(bench)";
  s.model_path = model_path;
  s.duration_s = 1.0;
  s.drop_m = 0.005;
  s.actuator_models = actuator_models;
  s.initial_joints = {{"*_upper_joint", -45 * kDeg, true, 0}, {"*_lower_joint", 90 * kDeg, true, 0}};
  return s;
}

// Trot forward with the controller: Start, Back (walk), right stick forward.
Scenario trot_scenario(const std::string& model_path) {
  Scenario s;
  s.path = "(bench)";
  s.model_path = model_path;
  s.duration_s = 1000.0;
  s.drive = Drive::kController;
  using K = GamepadEvent::Kind;
  s.gamepad.events = {{0.1, K::kTap, 7, 0, 0, 0}, {0.5, K::kTap, 6, 0, 0, 0}, {0.6, K::kSet, 4, 0.4, 0, 0}};
  return s;
}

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
         "  - event: {event: stopped, within_s: 1.5, after: link_loss}\n"
         "  - signal: {signal: roll_deg, stat: max, max: 10}\n";
}

constexpr int kUpdateRepeats = 10;  // calls per step when a per-step update is timed alone

struct Workload {
  const char* name;
  Scenario scenario;
  std::function<void(ScenarioSim&)> targets;  // updates the hold's joint targets per step
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int bench_command(const BenchArgs& args) {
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

  // Open-loop stepping in place: diagonal pairs lift in turn (0.5 s cycle), knees +30 deg.
  std::vector<int> upper, lower;
  std::vector<double> phase;
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const std::string& n = model.joints[j].name;
    const bool diagonal_a = n.rfind("FR", 0) == 0 || n.rfind("BL", 0) == 0;
    if (matches("*_upper_joint", n))
      upper.push_back(static_cast<int>(j)), phase.push_back(diagonal_a ? 0.0 : std::numbers::pi);
    if (matches("*_lower_joint", n)) lower.push_back(static_cast<int>(j));
  }
  const auto step_in_place = [&](ScenarioSim& sim) {
    const double t = sim.world().time_s();
    for (size_t i = 0; i < upper.size() && i < lower.size(); ++i) {
      const double lift = std::max(0.0, std::sin(2 * std::numbers::pi * t / 0.5 + phase[i]));
      sim.hold().target[upper[i]] = (-45 - 15 * lift) * kDeg;
      sim.hold().target[lower[i]] = (90 + 30 * lift) * kDeg;
    }
  };
  const auto none = [](ScenarioSim&) {};
  const bool twin = file.twin.has_value();
  std::vector<Workload> workloads = {
      {"physics: stand (PD hold)", stand_scenario(args.model, false), none},
      {"physics: step in place (PD, open loop)", stand_scenario(args.model, false), step_in_place},
  };
  if (twin) {
    workloads.push_back({"twin: stand (servo models hold)", stand_scenario(args.model, true), none});
    workloads.push_back({"twin: step in place (servos, open loop)", stand_scenario(args.model, true), step_in_place});
    workloads.push_back({"twin: trot (controller + servos)", trot_scenario(args.model), none});
  }

  for (Workload& wl : workloads) wl.scenario.controller_params = params;
  std::printf("hyperdog bench: %s, %.0f Hz physics, %.1f s simulated x %d repeats, one core (medians)\n",
              model.name.c_str(), 1000.0, args.seconds, args.repeat);
  if (!args.params_file.empty()) std::printf("  controller parameters: %s\n", args.params_file.c_str());
  for (Workload& wl : workloads) {
    std::vector<double> rates;
    double final_z = 0.0;
    try {
      for (int r = 0; r < args.repeat; ++r) {
        ScenarioSim sim(wl.scenario, file);
        // Settle for 1 s untimed, then time the workload.
        for (int k = 0; k < 1000; ++k) sim.step();
        const auto steps = static_cast<int64_t>(std::llround(args.seconds / wl.scenario.timestep_s));
        const auto t0 = std::chrono::steady_clock::now();
        for (int64_t k = 0; k < steps; ++k) {
          wl.targets(sim);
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
    std::printf("  %-42s %8.0f steps/s  %6.1f us/step  (min %.0f, max %.0f; base z %.3f m)\n", wl.name, median(rates),
                1e6 / median(rates), *std::min_element(rates.begin(), rates.end()),
                *std::max_element(rates.begin(), rates.end()), final_z);
  }

  // The twin's own cost: servo, paw, battery and sensor models alone, per step, against a
  // standing robot (the same calls ScenarioSim makes around each physics step).
  if (twin) {
    ScenarioSim sim(stand_scenario(args.model, true), file);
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
                "twin models alone (servos+paws+battery+sensors)", median(per_step_us));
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
    std::printf("  %-42s %8.3f us/step (median)\n", "stance slip update (4 paws)", median(slip_us));
    std::printf("  %-42s %8.3f us/step (median)\n", "expectation tracker update (10 expectations)", median(tracker_us));
  }
  return kExitOk;
}

}  // namespace hyperdog::sim
