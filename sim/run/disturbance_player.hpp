#pragma once
// Plays a scenario's disturbances and faults into a running simulation: pushes, friction
// changes, servo and IMU faults at their physics steps; payloads go into the model before it
// is built (with_payloads).
//
// Timing: an event at t_s acts from physics step round(t_s / dt) on (the step that starts at
// that time). A force push acts for max(1, round(duration_s / dt)) steps; an impulse push is
// impulse / dt for one step. Everything is resolved to step indices at construction; a step
// with nothing due costs two comparisons and allocates nothing.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/model/urdf_model.hpp"
#include "sim/physics/world.hpp"
#include "sim/scenario/disturbance.hpp"

namespace hyperdog::sim {

class HyperdogTwin;
struct Scenario;

/// The model with the payloads' point masses added to its root link: mass summed, centre of
/// mass the mass-weighted mean, inertia about the new centre of mass by the parallel-axis
/// theorem (in the root link's axes). Throws std::invalid_argument for a non-positive mass.
ModelSpec with_payloads(const ModelSpec& model, const std::vector<Payload>& payloads);

class DisturbancePlayer {
 public:
  /// Resolves `scenario.disturbances` against this world. Throws ScenarioError naming the
  /// scenario file, the line and the key when one cannot apply: a servo or IMU fault without
  /// a twin, a servo named by a joint no servo drives, an IMU fault when the firmware is in
  /// the loop (it reads its own emulated IMU), a friction change naming no surface of
  /// `scenario.terrain`.
  DisturbancePlayer(const Scenario& scenario, World& world, Robot& robot, HyperdogTwin* twin,
                    bool firmware_in_loop = false);

  /// Before physics step `step` (time step * dt): whatever is due in it. Steps must come in
  /// increasing order. Allocates nothing.
  void before_step(int64_t step) {
    if (next_event_ < events_.size() && events_[next_event_].step <= step) play_events(step);
    pushed_ = !active_pushes_.empty();
    if (pushed_) apply_pushes();
  }
  /// After the step: the work [J] the pushes did on the robot in it, each force times the mean
  /// of its point's velocity (moving with the base) before and after the step, times the step
  /// (the kinetic energy the semi-implicit step gives a force); 0 without a push.
  double push_work_J() const;

 private:
  enum class EventType { kPushStart, kPushEnd, kFriction, kServoFault, kImuFault };
  struct Event {
    int64_t step = 0;  // physics step it acts in
    EventType type = EventType::kPushStart;
    int index = 0;  // into the matching list of d_
  };
  // One push as it is applied each step.
  struct PushForce {
    Eigen::Vector3d force_world_N = Eigen::Vector3d::Zero();
    Eigen::Vector3d point_base_m = Eigen::Vector3d::Zero();
  };

  void play_events(int64_t step);
  void apply_pushes();

  Disturbances d_;
  World& world_;
  Robot& robot_;
  HyperdogTwin* twin_;
  std::vector<PushForce> push_force_;           // per push
  std::vector<Event> events_;                   // by step, file order within a step
  size_t next_event_ = 0;                       // first event not yet played
  std::vector<int> active_pushes_;              // pushes acting now (capacity: every push)
  bool pushed_ = false;                         // pushes acted in the last step
  std::vector<Eigen::Vector3d> push_lever_m_;   // per push: its point from the base origin (world)
  std::vector<Eigen::Vector3d> push_from_mps_;  // per push: its point's velocity before the step
};

}  // namespace hyperdog::sim
