#pragma once
// Plays a scenario's disturbances and faults into a running simulation: pushes, friction
// changes, servo and IMU faults at their times; payloads go into the model before it is built.

#include <cstdint>

#include "sim/model/urdf_model.hpp"
#include "sim/physics/world.hpp"
#include "sim/scenario/disturbance.hpp"

namespace hyperdog::sim {

class HyperdogTwin;

/// The model with the payloads' point masses added to its root link (mass, centre of mass
/// and inertia combined exactly).
ModelSpec with_payloads(const ModelSpec& model, const std::vector<Payload>& payloads);

class DisturbancePlayer {
 public:
  /// Throws ScenarioError (naming `scenario_path` and the line) when a disturbance cannot
  /// apply to this world: a servo or IMU fault without a twin, a friction change naming no
  /// surface.
  DisturbancePlayer(const Disturbances& d, const std::string& scenario_path, World& world, Robot& robot,
                    HyperdogTwin* twin);
  /// Before physics step `step` (time step * dt): whatever is due in it.
  void before_step(int64_t step);

 private:
  Disturbances d_;
  World& world_;
  Robot& robot_;
  HyperdogTwin* twin_;
};

}  // namespace hyperdog::sim
