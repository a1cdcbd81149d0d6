// Per-stance slip and per-swing clearance statistics.

#include "sim/expect/stance.hpp"

#include <cmath>

namespace hyperdog::sim {

double PawTravel::step(bool stance, bool contact, double x_m, double y_m, double slide_speed_mps, double dt_s) {
  double travel_m = 0.0;
  if (stance && contact) {
    travel_m = slide_speed_mps * dt_s;
    if (off_ground) travel_m += std::hypot(x_m - last_x_m, y_m - last_y_m);
    off_ground = false;
    had_contact = true;
    last_x_m = x_m;
    last_y_m = y_m;
  } else if (stance && had_contact) {
    off_ground = true;
  }
  if (!stance) had_contact = off_ground = false;
  return travel_m;
}

void SlipStats::add(double slip_m, int foot, double t_s) {
  ++phases;
  sum_m += slip_m;
  if (phases == 1 || slip_m > max_m) {
    max_m = slip_m;
    max_foot = foot;
    max_t_s = t_s;
  }
}

double StanceAccumulator::offer(size_t i, bool stance, double travel_m, double t_s) {
  const bool first = !seen_[i];
  seen_[i] = 1;
  if (stance) {
    if (!open_[i]) counted_[i] = !first || first_counts_;
    open_[i] = 1;
    current_m_[i] += travel_m;
    return -1.0;
  }
  double closed_m = -1.0;
  if (open_[i] && counted_[i]) {
    closed_m = current_m_[i];
    stats_.add(closed_m, static_cast<int>(i), t_s);
  }
  current_m_[i] = 0.0;
  open_[i] = 0;
  return closed_m;
}

SwingClearance::SwingClearance(size_t feet, size_t edge)
    : edge_(edge), ring_h_(feet * edge, 0.0), ring_t_(feet * edge, 0.0), count_(feet, 0) {}

void SwingClearance::offer(size_t i, bool swing, double height_m, double t_s) {
  if (!swing) {
    count_[i] = 0;  // the last `edge` samples of the swing stay out
    return;
  }
  const size_t k = count_[i]++;
  double h = height_m, t = t_s;
  if (edge_ > 0) {
    // Sample k enters the delay line; sample k - edge leaves it, now followed by edge more.
    const size_t slot = i * edge_ + k % edge_;
    if (k < edge_) {
      ring_h_[slot] = height_m;
      ring_t_[slot] = t_s;
      return;
    }
    h = ring_h_[slot];
    t = ring_t_[slot];
    ring_h_[slot] = height_m;
    ring_t_[slot] = t_s;
    if (k - edge_ < edge_) return;  // one of the swing's first `edge` samples
  }
  ++samples_;
  if (h < min_m_) {
    min_m_ = h;
    foot_ = static_cast<int>(i);
    t_s_ = t;
  }
}

}  // namespace hyperdog::sim
