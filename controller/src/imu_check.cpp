// IMU plausibility checks.
#include "hyperdog/controller/imu_check.hpp"

#include <cmath>

#include "hyperdog/controller/controller.hpp"
#include "hyperdog/controller/scalar.hpp"
#include "hyperdog/controller/servo_map.hpp"

namespace hyperdog::controller {
namespace {

Vec3f sub(const Vec3f& a, const Vec3f& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

Vec3f cross(const Vec3f& a, const Vec3f& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// First-order low-pass step toward `x` with time constant tau_s.
float low_pass(float y, float x, float dt_s, float tau_s) {
  return y + lowpass_gain(dt_s, tau_s) * (x - y);
}

// The reading as one array: roll, pitch, yaw, gyro xyz, accel xyz.
std::array<float, 9> flatten(const Imu& imu) {
  return {imu.roll_rad,      imu.pitch_rad,     imu.yaw_rad,       imu.gyro_radps[0], imu.gyro_radps[1],
          imu.gyro_radps[2], imu.accel_mps2[0], imu.accel_mps2[1], imu.accel_mps2[2]};
}

}  // namespace

void paw_positions_from_servos(const ControllerParams& p, const std::array<float, kNumJoints>& servo_rad,
                               std::array<Vec3f, kNumLegs>& paw_body_m) {
  const std::array<float, kNumJoints> q = joint_from_servo(servo_rad);
  for (int i = 0; i < kNumLegs; ++i) {
    const LegGeometry& g = p.leg[i];
    const float q0 = q[3 * i], q1 = q[3 * i + 1], q2 = q[3 * i + 2];
    // Sagittal two-link arm, then the hip rotation about x (the inverse of leg_ik).
    const float x = g.upper_m * std::sin(q1) + g.lower_m * std::sin(q1 + q2);
    const float z = -g.upper_m * std::cos(q1) - g.lower_m * std::cos(q1 + q2);
    const float vx = -g.pitch_axis_sign * x, vy = g.hip_link_m, vz = z;
    const float c = std::cos(q0), s = std::sin(q0);
    paw_body_m[i] = {g.hip_pos_body_m[0] + vx, g.hip_pos_body_m[1] + c * vy - s * vz,
                     g.hip_pos_body_m[2] + s * vy + c * vz};
  }
}

bool stance_plane_roll_pitch(const ImuCheckLegs& legs, float& roll_rad, float& pitch_rad) {
  int idx[kNumLegs] = {};
  int n = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    if (legs.stance[i]) idx[n++] = i;
  }
  if (n < 3) return false;
  // Normal: the diagonals' cross product with four paws, two edges' with three.
  const auto& pw = legs.paw_body_m;
  Vec3f nrm = n == 4 ? cross(sub(pw[kLegFR], pw[kLegBL]), sub(pw[kLegFL], pw[kLegBR]))
                     : cross(sub(pw[idx[1]], pw[idx[0]]), sub(pw[idx[2]], pw[idx[0]]));
  if (nrm[2] < 0.0f) nrm = {-nrm[0], -nrm[1], -nrm[2]};
  const float len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
  if (!(len > 1e-9f)) return false;
  roll_rad = std::atan2(nrm[1], nrm[2]);
  pitch_rad = std::asin(std::fmax(std::fmin(-nrm[0] / len, 1.0f), -1.0f));
  return true;
}

bool imu_check_step(const ImuCheckParams& p, ImuCheckState& s, const Imu& imu, const ImuCheckLegs& legs,
                    uint32_t dt_us) {
  if (!p.enabled) {
    s = ImuCheckState{};
    return true;
  }
  const float dt_s = static_cast<float>(dt_us) * 1e-6f;
  const std::array<float, 9> now = flatten(imu);
  uint8_t failing = 0;

  // Frozen: every output bit-identical to the previous step's.
  if (s.have_prev && now == s.prev) {
    s.frozen_us += dt_us;
  } else {
    s.frozen_us = 0;
  }
  if (s.frozen_us >= p.frozen_time_us) failing |= kImuFrozen;

  // Saturated: an axis at (a fraction of) the sensor's full scale.
  bool at_scale = false;
  for (int k = 0; k < 3; ++k) {
    at_scale = at_scale || std::fabs(imu.gyro_radps[k]) >= p.saturation_fraction * p.gyro_full_scale_radps;
    at_scale = at_scale || std::fabs(imu.accel_mps2[k]) >= p.saturation_fraction * p.accel_full_scale_mps2;
  }
  s.saturated_us = at_scale ? s.saturated_us + dt_us : 0;
  if (s.saturated_us >= p.saturation_time_us) failing |= kImuSaturated;

  // Gyro: attitude change minus the Euler rates the gyro gives, a leaky sum.
  const float tau_s = static_cast<float>(p.consistency_time_us) * 1e-6f;
  if (s.have_prev) {
    const float sr = std::sin(imu.roll_rad), cr = std::cos(imu.roll_rad);
    const float tp = std::tan(std::fmax(std::fmin(imu.pitch_rad, 1.4f), -1.4f));
    const float gx = imu.gyro_radps[0], gy = imu.gyro_radps[1], gz = imu.gyro_radps[2];
    const float roll_rate = gx + (sr * gy + cr * gz) * tp;
    const float pitch_rate = cr * gy - sr * gz;
    s.gyro_err_roll_rad += wrap_pi(imu.roll_rad - s.prev[0]) - roll_rate * dt_s;
    s.gyro_err_pitch_rad += wrap_pi(imu.pitch_rad - s.prev[1]) - pitch_rate * dt_s;
    s.gyro_err_roll_rad = low_pass(s.gyro_err_roll_rad, 0.0f, dt_s, tau_s);
    s.gyro_err_pitch_rad = low_pass(s.gyro_err_pitch_rad, 0.0f, dt_s, tau_s);
  }
  if (std::fabs(s.gyro_err_roll_rad) > p.gyro_tol_rad || std::fabs(s.gyro_err_pitch_rad) > p.gyro_tol_rad)
    failing |= kImuGyroMismatch;

  // Accelerometer: gravity's direction against the attitude. The accelerometer measures specific
  // force, the body's acceleration on top of gravity; a gait's accelerations and pitching repeat
  // every cycle, so the vector (not its angle: the mean of ax / az is biased where a stance's
  // forward push comes with a high |accel|) and the attitude go through the same low-pass of
  // two stages of half the time each (the same 1 s lag as one stage, half its ripple at a 0.8 s
  // trot cycle, a quarter at twice that rate). Standing, only readings near 1 g feed it (an
  // impact says little about gravity); in a gait every reading does (dropping its high-|accel|
  // stance peaks biases it).
  const float ax = imu.accel_mps2[0], ay = imu.accel_mps2[1], az = imu.accel_mps2[2];
  const float norm = std::sqrt(ax * ax + ay * ay + az * az);
  s.accel_norm_mps2 = s.accel_norm_mps2 > 0.0f ? low_pass(s.accel_norm_mps2, norm, dt_s, tau_s) : norm;
  if (!legs.standing || std::fabs(norm - kGravity_mps2) < p.accel_norm_tol * kGravity_mps2) {
    const std::array<float, 5> x = {ax, ay, az, imu.roll_rad, imu.pitch_rad};
    if (!s.gravity_started) {
      s.gravity_lp1 = x;
      s.gravity_lp2 = x;
      s.gravity_started = true;
    }
    const float a = dt_s >= 0.5f * tau_s ? 1.0f : dt_s / (0.5f * tau_s);
    for (int k = 0; k < 5; ++k) {
      s.gravity_lp1[k] += a * (k == 3 ? wrap_pi(x[k] - s.gravity_lp1[k]) : x[k] - s.gravity_lp1[k]);
      s.gravity_lp2[k] +=
          a * (k == 3 ? wrap_pi(s.gravity_lp1[k] - s.gravity_lp2[k]) : s.gravity_lp1[k] - s.gravity_lp2[k]);
    }
    s.gravity_lp1[3] = wrap_pi(s.gravity_lp1[3]);
    s.gravity_lp2[3] = wrap_pi(s.gravity_lp2[3]);
    const std::array<float, 5>& f = s.gravity_lp2;
    const float f_norm = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    if (f_norm > (1.0f - p.accel_norm_tol) * kGravity_mps2) {  // an average short of g has no direction
      const float acc_roll = std::atan2(f[1], f[2]);
      const float acc_pitch = std::atan2(-f[0], std::sqrt(f[1] * f[1] + f[2] * f[2]));
      s.accel_err_roll_rad = wrap_pi(acc_roll - f[3]);
      s.accel_err_pitch_rad = acc_pitch - f[4];
    }
  }
  if (std::fabs(s.accel_err_roll_rad) > p.accel_tol_rad || std::fabs(s.accel_err_pitch_rad) > p.accel_tol_rad)
    failing |= kImuAccelMismatch;
  if (legs.standing && std::fabs(s.accel_norm_mps2 - kGravity_mps2) > p.accel_norm_tol * kGravity_mps2)
    failing |= kImuAccelMismatch;

  // Kinematics: the body's tilt over the stance paws can differ from its tilt to gravity only
  // by the ground's slope.
  float kr = 0, kp = 0;
  s.kinematic_valid = legs.standing && stance_plane_roll_pitch(legs, kr, kp);
  if (s.kinematic_valid) {
    s.kinematic_rp_rad = {kr, kp};
    if (std::fabs(wrap_pi(imu.roll_rad - kr)) > p.kinematic_tol_rad ||
        std::fabs(imu.pitch_rad - kp) > p.kinematic_tol_rad)
      failing |= kImuKinematicMismatch;
  }

  // Report: a failed check stays reported until every check has passed for recover_time_us.
  s.prev = now;
  s.have_prev = true;
  s.failing = failing;
  if (failing != 0) {
    s.faults |= failing;
    s.good_us = 0;
  } else if (s.faults != 0) {
    s.good_us += dt_us;
    if (s.good_us >= p.recover_time_us) s.faults = 0;
  }
  return s.faults == 0;
}

}  // namespace hyperdog::controller
