#pragma once
// Per-stance slip and per-swing clearance as running statistics, shared by the run's summary
// (sim/run/stance_slip.*) and the expectation kinds (kinds/*stance_slip.cpp,
// kinds/min_swing_clearance.cpp). Both take one sample per step and allocate nothing after
// construction.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace hyperdog::sim {

/// One paw's travel over the ground in its stance phases, step by step: its contact point's
/// sliding speed while it has contact, and across a bounce (contact lost and found again in
/// the same stance) the horizontal distance from where it left the ground to where it came
/// back. Out of stance, nothing; a paw not yet on the ground in its stance starts at its first
/// contact.
struct PawTravel {
  bool had_contact = false;               // this stance has had contact
  bool off_ground = false;                // in a bounce
  double last_x_m = 0.0, last_y_m = 0.0;  // the contact point at the last step with contact [m]
  /// One step; returns the travel of this step [m].
  double step(bool stance, bool contact, double x_m, double y_m, double slide_speed_mps, double dt_s);
};

/// The slips of stance phases: count, sum, largest (with which foot and when it ended).
struct SlipStats {
  size_t phases = 0;                                          // stance phases counted
  double sum_m = 0.0;                                         // their slips added up [m]
  double max_m = 0.0;                                         // the largest [m]; 0 without phases
  int max_foot = -1;                                          // the foot of the largest, -1 without phases
  double max_t_s = std::numeric_limits<double>::quiet_NaN();  // when the largest ended [s]
  double mean_m() const { return phases > 0 ? sum_m / static_cast<double>(phases) : 0.0; }  // [m]
  void add(double slip_m, int foot, double t_s);
};

/// Per foot, the slip of the stance phase so far from per-step travel; a phase ends on the
/// first sample out of stance. A phase already under way at a foot's first sample counts only
/// with `first_phase_counts` (a phase begun before the samples is not a whole step).
class StanceAccumulator {
 public:
  StanceAccumulator(size_t feet, bool first_phase_counts)
      : first_counts_(first_phase_counts), current_m_(feet, 0.0), seen_(feet, 0), open_(feet, 0), counted_(feet, 0) {}
  /// One step of foot `i`: in stance or not, and the paw's travel over the ground this step.
  /// Returns the slip of the phase this sample closed and counted, else a negative number.
  double offer(size_t i, bool stance, double travel_m, double t_s);
  double current_m(size_t i) const { return current_m_[i]; }  // this phase so far [m]
  const SlipStats& stats() const { return stats_; }           // the closed, counted phases

 private:
  bool first_counts_;
  std::vector<double> current_m_;
  std::vector<uint8_t> seen_, open_, counted_;
  SlipStats stats_;
};

/// The lowest paw height over the swings, leaving out each swing's first and last `edge`
/// samples (lift-off and touchdown, where any paw is near the ground): a swing shorter than
/// 2 x edge + 1 samples gives nothing. A dragging paw shows as a clearance near 0.
class SwingClearance {
 public:
  SwingClearance(size_t feet, size_t edge);
  /// One step of foot `i`: swinging or not, and the paw's height above the terrain.
  void offer(size_t i, bool swing, double height_m, double t_s);
  bool any() const { return foot_ >= 0; }      // some swing sample counted
  double min_m() const { return min_m_; }      // +inf without samples [m]
  int foot() const { return foot_; }           // where the lowest was, -1 without
  double t_s() const { return t_s_; }          // when [s]
  size_t samples() const { return samples_; }  // swing samples counted

 private:
  size_t edge_;
  std::vector<double> ring_h_, ring_t_;  // per foot, the last `edge` samples (delay line)
  std::vector<size_t> count_;            // per foot, samples of this swing so far
  double min_m_ = std::numeric_limits<double>::infinity();
  int foot_ = -1;
  double t_s_ = std::numeric_limits<double>::quiet_NaN();
  size_t samples_ = 0;
};

}  // namespace hyperdog::sim
