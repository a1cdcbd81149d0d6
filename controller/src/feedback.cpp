// Contact detection and IMU levelling.
#include "hyperdog/controller/feedback.hpp"

#include <algorithm>
#include <cmath>

namespace hyperdog::controller {
namespace {

// Hip-axis-to-paw distance in the leg plane for knee angle q2 [m].
float leg_length_m(const LegGeometry& g, float q2_rad) {
  return std::sqrt(g.upper_m * g.upper_m + g.lower_m * g.lower_m + 2.0f * g.upper_m * g.lower_m * std::cos(q2_rad));
}

}  // namespace

bool contact_step(const ControllerParams& p, ContactState& s, const std::array<float, kNumJoints>& servo_measured_rad,
                  const std::array<float, kNumJoints>& servo_current_A,
                  const std::array<float, kNumJoints>& servo_commanded_rad) {
  const FeedbackParams& f = p.feedback;
  bool all_ok = true;
  for (int i = 0; i < kNumLegs; ++i) {
    const int c = 3 * i;
    // Reject the leg's readings if any is not finite.
    bool ok = true;
    for (int k = 1; k < 3; ++k) {
      ok = ok && std::isfinite(servo_measured_rad[c + k]) && std::isfinite(servo_current_A[c + k]);
    }
    if (!ok) {
      all_ok = false;
      continue;
    }

    // Load current of the two sagittal servos above their idle draw.
    const float load_A =
        std::fabs(servo_current_A[c + 1]) + std::fabs(servo_current_A[c + 2]) - 2.0f * f.servo_idle_current_A;
    // Leg compression: the ground pushes the paw toward the hip, the knee bends more.
    const float q2_cmd = servo_commanded_rad[c + 2] - servo_commanded_rad[c + 1];
    const float q2_meas = servo_measured_rad[c + 2] - servo_measured_rad[c + 1];
    const float compression_m = leg_length_m(p.leg[i], q2_cmd) - leg_length_m(p.leg[i], q2_meas);

    // Score with hysteresis.
    const float score =
        std::max(load_A, 0.0f) / f.contact_current_ref_A + std::max(compression_m, 0.0f) / f.contact_compression_ref_m;
    s.score[i] = score;
    if (score >= f.contact_on_score) s.contact[i] = true;
    if (score <= f.contact_off_score) s.contact[i] = false;
  }
  return all_ok;
}

void attitude_step(const FeedbackParams& p, AttitudeState& s, bool run, float imu_roll_rad, float imu_pitch_rad,
                   float target_roll_rad, float target_pitch_rad, float dt_s) {
  if (!p.attitude_enabled) {
    s = AttitudeState{};
    return;
  }
  if (!run) return;
  const float lim = p.attitude_max_correction_rad;
  const float k = p.attitude_gain_per_s * dt_s;
  const float leak = p.attitude_leak_per_s * dt_s;
  s.roll_correction_rad -= k * (imu_roll_rad - target_roll_rad) + leak * s.roll_correction_rad;
  s.pitch_correction_rad -= k * (imu_pitch_rad - target_pitch_rad) + leak * s.pitch_correction_rad;
  s.roll_correction_rad = std::min(std::max(s.roll_correction_rad, -lim), lim);
  s.pitch_correction_rad = std::min(std::max(s.pitch_correction_rad, -lim), lim);
}

void attitude_leak(AttitudeState& s, float rate_per_s, float dt_s) {
  const float keep = std::max(1.0f - rate_per_s * dt_s, 0.0f);
  s.roll_correction_rad *= keep;
  s.pitch_correction_rad *= keep;
}

}  // namespace hyperdog::controller
