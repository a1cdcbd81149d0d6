// The step benchmarks' workloads.

#include "sim/app/bench_workloads.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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

}  // namespace

std::vector<BenchWorkload> bench_workloads(const LoadedModel& file, const std::string& model_path,
                                           const ParamSettings& params) {
  // Open-loop stepping in place: diagonal pairs lift in turn (0.5 s cycle), knees +30 deg.
  std::vector<int> upper, lower;
  std::vector<double> phase;
  const ModelSpec& model = file.spec;
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const std::string& n = model.joints[j].name;
    const bool diagonal_a = n.rfind("FR", 0) == 0 || n.rfind("BL", 0) == 0;
    if (matches("*_upper_joint", n))
      upper.push_back(static_cast<int>(j)), phase.push_back(diagonal_a ? 0.0 : std::numbers::pi);
    if (matches("*_lower_joint", n)) lower.push_back(static_cast<int>(j));
  }
  const auto step_in_place = [upper, lower, phase](double t, std::vector<double>& target) {
    for (size_t i = 0; i < upper.size() && i < lower.size(); ++i) {
      const double lift = std::max(0.0, std::sin(2 * std::numbers::pi * t / 0.5 + phase[i]));
      target[upper[i]] = (-45 - 15 * lift) * kDeg;
      target[lower[i]] = (90 + 30 * lift) * kDeg;
    }
  };
  std::vector<BenchWorkload> w = {
      {"physics: stand (PD hold)", "pd_stand", false, stand_scenario(model_path, false), {}},
      {"physics: step in place (PD, open loop)", "pd_step_in_place", false, stand_scenario(model_path, false),
       step_in_place},
  };
  if (file.twin) {
    w.push_back({"twin: stand (servo models hold)", "stand", true, stand_scenario(model_path, true), {}});
    w.push_back({"twin: step in place (servos, open loop)", "step_in_place", true, stand_scenario(model_path, true),
                 step_in_place});
    w.push_back({"twin: trot (controller + servos)", "trot", true, trot_scenario(model_path), {}});
  }
  for (BenchWorkload& wl : w) wl.scenario.controller_params = params;
  return w;
}

double bench_median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace hyperdog::sim
