#pragma once
// Stance slip of each ground-contact link: the tangential speed of its lowest point (the
// contact point of a sphere on the ground) integrated over each stance phase. Rolling moves
// a paw's centre but not its contact point, so only true sliding counts.

#include <cstdint>
#include <vector>

#include "sim/model/urdf_model.hpp"
#include "sim/physics/world.hpp"

namespace hyperdog::sim {

class StanceSlip {
 public:
  /// `max_steps`: the run's length in physics steps; room is reserved for every stance phase
  /// that many steps can end (one per foot every two steps), so update() never allocates
  /// within them. With 0, the list of phases grows as needed.
  explicit StanceSlip(const ModelSpec& m, int64_t max_steps = 0);

  // After each physics step.
  void update(const Robot& robot, double dt_s);

  const std::vector<double>& slips() const { return slips_; }  // completed stance phases [m]
  double speed(size_t foot) const { return speed_[foot]; }     // slip speed now [m/s]
  size_t feet() const { return feet_.size(); }
  int link(size_t foot) const { return feet_[foot]; }  // ModelSpec link index
  bool in_stance(size_t foot) const { return in_stance_[foot]; }

 private:
  static constexpr double kContactThreshold_N = 1.0;
  std::vector<int> feet_;
  std::vector<double> radius_;
  std::vector<bool> in_stance_;
  std::vector<double> current_;
  std::vector<double> speed_;
  std::vector<double> slips_;
};

}  // namespace hyperdog::sim
