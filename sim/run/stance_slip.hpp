#pragma once
// Stance slip of each foot: the tangential speed of its lowest point (the contact point of a
// sphere on the ground) integrated over each stance phase. Rolling moves
// a paw's centre but not its contact point, so only true sliding counts.

#include <cstddef>
#include <vector>

#include "sim/model/urdf_model.hpp"
#include "sim/physics/world.hpp"

namespace hyperdog::sim {

/// The completed stance phases of all feet together, as running statistics: the
/// same size for a run of any length.
struct SlipStats {
  size_t phases = 0;   // completed stance phases
  double sum_m = 0.0;  // their slips added up [m]
  double max_m = 0.0;  // the largest [m]; 0 without phases
  double mean_m() const { return phases > 0 ? sum_m / static_cast<double>(phases) : 0.0; }  // [m]
};

class StanceSlip {
 public:
  /// For the feet `feet` (ModelSpec link indices: ScenarioSim::feet().links) of `m`.
  StanceSlip(const ModelSpec& m, const std::vector<int>& feet);

  /// After each physics step. Allocates nothing.
  void update(const Robot& robot, double dt_s);

  const SlipStats& stats() const { return stats_; }         // completed stance phases
  double speed(size_t foot) const { return speed_[foot]; }  // slip speed now [m/s]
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
  SlipStats stats_;
};

}  // namespace hyperdog::sim
