// hyperdog bench: physics steps per second on one core, for fixed workloads.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "sim/app/commands.hpp"
#include "sim/model/model_error.hpp"
#include "sim/run/runner.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The standing pose of the bench: knees bent 90 deg, paws just above the ground.
Scenario stand_scenario(const std::string& model_path, const ModelSpec& model) {
  Scenario s;
  s.path = "(bench)";
  s.model_path = model_path;
  s.duration_s = 1.0;
  s.initial_joints = {{"*_upper_joint", -45 * kDeg, true, 0}, {"*_lower_joint", 90 * kDeg, true, 0}};
  // Lowest paw point at the standing pose sets the start height (5 mm drop).
  std::vector<double> q = resolve_joint_values(model, s.initial_joints, std::vector<double>(model.joints.size(), 0.0), s.path);
  double lowest = 0.0;
  for (int l : contact_links(model))
    for (const ShapeSpec& c : model.links[l].collisions)
      lowest = std::min(lowest, (model.link_pose_in_root(l, &q) * c.origin).translation().z() - c.radius_m);
  s.base_position_m = Eigen::Vector3d(0, 0, -lowest + 0.005);
  return s;
}

struct Workload {
  const char* name;
  std::function<void(ScenarioWorld&, double t_s)> targets;  // updates joint targets per step
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int bench_command(const BenchArgs& args) {
  ModelSpec model;
  try {
    model = load_urdf(args.model);
  } catch (const ModelError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
  const Scenario s = stand_scenario(args.model, model);

  // Open-loop stepping in place: diagonal pairs lift in turn (0.5 s cycle), knees +30 deg.
  std::vector<int> upper, lower;
  std::vector<double> phase;
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const std::string& n = model.joints[j].name;
    const bool diagonal_a = n.rfind("FR", 0) == 0 || n.rfind("BL", 0) == 0;
    if (matches("*_upper_joint", n)) upper.push_back(static_cast<int>(j)), phase.push_back(diagonal_a ? 0.0 : std::numbers::pi);
    if (matches("*_lower_joint", n)) lower.push_back(static_cast<int>(j));
  }
  const Workload workloads[] = {
      {"stand (4 paws, joints held)", [](ScenarioWorld&, double) {}},
      {"step in place (open-loop trajectory)",
       [&](ScenarioWorld& w, double t) {
         for (size_t i = 0; i < upper.size(); ++i) {
           const double lift = std::max(0.0, std::sin(2 * std::numbers::pi * t / 0.5 + phase[i]));
           w.hold.target[upper[i]] = (-45 - 15 * lift) * kDeg;
           if (i < lower.size()) w.hold.target[lower[i]] = (90 + 30 * lift) * kDeg;
         }
       }},
  };

  std::printf("hyperdog bench: %s, %.0f Hz physics, %.1f s simulated x %d repeats, one core\n", model.name.c_str(),
              1.0 / s.timestep_s, args.seconds, args.repeat);
  for (const Workload& wl : workloads) {
    std::vector<double> rates;
    double final_z = 0.0;
    for (int r = 0; r < args.repeat; ++r) {
      ScenarioWorld w = build_scenario_world(s, model);
      std::vector<double> torque(model.joints.size(), 0.0);
      // Settle for 1 s untimed, then time the workload.
      for (int k = 0; k < 1000; ++k) {
        w.hold.apply(*w.robot, torque);
        w.world->step();
      }
      const auto steps = static_cast<int64_t>(std::llround(args.seconds / s.timestep_s));
      const auto t0 = std::chrono::steady_clock::now();
      for (int64_t k = 0; k < steps; ++k) {
        wl.targets(w, w.world->time_s());
        w.hold.apply(*w.robot, torque);
        w.world->step();
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rates.push_back(static_cast<double>(steps) / wall);
      final_z = w.robot->base_pose().translation().z();
    }
    std::printf("  %-40s %10.0f steps/s (median; min %.0f, max %.0f; final base z %.3f m)\n", wl.name, median(rates),
                *std::min_element(rates.begin(), rates.end()), *std::max_element(rates.begin(), rates.end()), final_z);
  }
  return kExitOk;
}

}  // namespace hyperdog::sim
