#pragma once
// Runs one scenario headless: builds the world, steps it for the scenario's duration,
// writes telemetry.csv while it goes and summary.json at the end.

#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/model/urdf_model.hpp"
#include "sim/physics/world.hpp"
#include "sim/scenario/scenario.hpp"

namespace hyperdog::sim {

/// A run that could not start or finish (unwritable output, ...); exit code 2.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunOptions {
  std::string out_dir;              // created if missing
  double telemetry_rate_Hz = 0.0;   // 0: the scenario's rate
};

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
};

/// Per-joint PD hold: targets and gains resolved from the scenario's patterns.
struct JointHold {
  std::vector<double> target;       // per ModelSpec joint [rad or m]
  std::vector<double> kp;           // N·m/rad or N/m; 0 for fixed joints
  std::vector<double> kd;           // N·m·s/rad or N·s/m
  std::vector<double> effort;       // torque limit [N·m or N]; 0 = none

  /// Torques for the current state, clamped to the effort limits, added to the robot.
  void apply(Robot& robot, std::vector<double>& torque_out) const;
};

/// Values for every joint from `*` patterns (later rules win); joints no rule matches get
/// `fallback`. A rule that matches no joint, or a `_deg` rule on a prismatic joint, is a
/// ScenarioError naming the scenario file and line.
std::vector<double> resolve_joint_values(const ModelSpec& model, const std::vector<JointValue>& rules,
                                         const std::vector<double>& fallback, const std::string& scenario_path);

/// The world and robot of a scenario at its initial state, plus its joint hold.
struct ScenarioWorld {
  std::unique_ptr<World> world;
  Robot* robot = nullptr;
  JointHold hold;
};
ScenarioWorld build_scenario_world(const Scenario& scenario, const ModelSpec& model);

/// Runs a scenario, writing into options.out_dir. Throws ModelError, ScenarioError, RunError.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options);

/// Links that touch the ground in telemetry: leaf links with collision geometry.
std::vector<int> contact_links(const ModelSpec& model);

}  // namespace hyperdog::sim
