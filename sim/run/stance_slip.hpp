#pragma once
// Stance slip of each foot, per stance phase, and the swing paws' clearance. A stance phase is
// the controller's: from its touchdown (in_swing falls) to its lift-off (in_swing rises), so
// touchdown bounces inside it do not split it; without the controller (the hold drives) it is
// an unbroken run of contact force above 1 N. The slip of a phase is the horizontal travel of
// the paw's contact point (the lowest point of its sphere) over it: the tangential speed of
// that point integrated while the paw has contact (rolling moves the paw's centre but not its
// contact point, so only sliding counts), plus, across a bounce, the horizontal distance
// between where the paw left the ground and where it came back. The phase counts from the
// touchdown step itself: the slide of the impact is part of it; a paw still in the air then
// starts counting at its first contact. The clearance is the paw's lowest point above the
// terrain under it while the controller swings the leg, its first and last kSwingEdge_s left
// out.

#include <array>
#include <cstddef>
#include <vector>

#include "hyperdog/controller/controller.hpp"
#include "sim/expect/stance.hpp"
#include "sim/model/urdf_model.hpp"
#include "sim/physics/world.hpp"

namespace hyperdog::sim {

class ScenarioSim;

class StanceSlip {
 public:
  /// Where a phase's stance comes from.
  enum class Phases { kContactForce, kController };
  static constexpr double kContactThreshold_N = 1.0;
  // Left out at each end of a swing (clearance): longer than the gait's settle (80 ms, its
  // paw comes down to the ground then).
  static constexpr double kSwingEdge_s = 0.09;
  static constexpr int kGaitTypes = 4;  // controller::GaitType values

  /// For the feet `feet` (ModelSpec link indices) of `m`, phases from the contact force.
  StanceSlip(const ModelSpec& m, const std::vector<int>& feet, double dt_s = 0.001);
  /// For a scenario's feet: with the controller drive and the twin's paws, the controller's
  /// phases; else the contact force's.
  explicit StanceSlip(const ScenarioSim& sim);
  /// Whether StanceSlip(sim) takes the controller's phases: the controller drive runs and
  /// every foot is one of the twin's paws.
  static bool controller_phases(const ScenarioSim& sim);

  /// After each physics step. Allocates nothing.
  void update(const Robot& robot, double dt_s);
  /// After each physics step of `sim` (its controller's phases, its terrain).
  void update(const ScenarioSim& sim);

  Phases phases() const { return phases_; }
  const SlipStats& stats() const { return slips_.stats(); }  // completed stance phases
  /// The completed phases per gait type (controller phases only; index: GaitType).
  const SlipStats& gait_stats(int gait_type) const { return gait_[static_cast<size_t>(gait_type)]; }
  const SwingClearance& clearance() const { return clearance_; }
  double speed(size_t foot) const { return speed_[foot]; }    // slip speed now [m/s]
  double travel(size_t foot) const { return travel_[foot]; }  // travel this step [m]
  double height(size_t foot) const { return height_[foot]; }  // above the terrain [m]
  bool in_stance(size_t foot) const { return in_stance_[foot] != 0; }
  bool in_swing(size_t foot) const { return in_swing_[foot] != 0; }  // controller phases only
  size_t feet() const { return feet_.size(); }
  int link(size_t foot) const { return feet_[foot]; }  // ModelSpec link index

 private:
  void step(const Robot& robot, const World* world, const controller::ControllerOutput* ctl, double dt_s);

  Phases phases_ = Phases::kContactForce;
  std::vector<int> feet_;
  std::vector<int> leg_;  // per foot, the controller's leg (controller phases)
  std::vector<double> radius_;
  std::vector<uint8_t> in_stance_, in_swing_;
  std::vector<double> speed_, travel_, height_;
  std::vector<PawTravel> paw_;
  StanceAccumulator slips_;
  std::array<SlipStats, kGaitTypes> gait_{};
  SwingClearance clearance_;
  double t_s_ = 0.0;
};

}  // namespace hyperdog::sim
