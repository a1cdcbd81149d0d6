// Analytic leg IK. Derivation (models/README.md conventions, s = sign of hip_link_m, the
// upper and knee axes sigma * y with sigma = pitch_axis_sign):
//   paw - hip = Rx(q0) * (-sigma * x, s*h, z),  x = l1 sin q1 + l2 sin(q1+q2),
//                                               z = -l1 cos q1 - l2 cos(q1+q2).
// The y-z part fixes q0 (z < 0: paw below the hip link), the sagittal part (x, z) is a
// two-link arm whose knee angle follows from the cosine rule (q2 > 0: the knee on the side
// the paw swings to for negative q1: ahead of the hip for sigma = +1).
#include "hyperdog/controller/ik.hpp"

#include <cmath>

namespace hyperdog::controller {
namespace {

constexpr float kPi = 3.14159265f;

float clampf(float v, float lo, float hi, bool& clamped) {
  if (v < lo) {
    clamped = true;
    return lo;
  }
  if (v > hi) {
    clamped = true;
    return hi;
  }
  return v;
}

float wrap_pi(float a) {
  if (a > kPi) return a - 2.0f * kPi;
  if (a <= -kPi) return a + 2.0f * kPi;
  return a;
}

// Hip-axis-to-paw distance in the leg plane for knee angle q2 (cosine rule).
float leg_length(float l1, float l2, float q2) {
  return std::sqrt(l1 * l1 + l2 * l2 + 2.0f * l1 * l2 * std::cos(q2));
}

}  // namespace

LegIkResult leg_ik(const LegGeometry& geom, const JointLimits* limits, const Vec3f& p_paw_body_m) {
  LegIkResult out;
  bool clamped = false;
  const float l1 = geom.upper_m;
  const float l2 = geom.lower_m;
  const float h = geom.hip_link_m;  // signed

  // Paw relative to the hip axis point.
  const float px = p_paw_body_m[0] - geom.hip_pos_body_m[0];
  const float py = p_paw_body_m[1] - geom.hip_pos_body_m[1];
  const float pz = p_paw_body_m[2] - geom.hip_pos_body_m[2];

  // Hip angle: rotate (s*h, z) onto (py, pz), z = -sqrt(py^2 + pz^2 - h^2).
  const float r2_yz = py * py + pz * pz;
  if (r2_yz < h * h) clamped = true;
  const float z_des = -std::sqrt(std::fmax(r2_yz - h * h, 0.0f));
  float q0 = wrap_pi(std::atan2(pz, py) - std::atan2(z_des, h));
  q0 = clampf(q0, limits[0].min_rad, limits[0].max_rad, clamped);

  // Target in the leg plane after the (possibly clamped) hip rotation.
  const float x = -geom.pitch_axis_sign * px;
  const float z = -std::sin(q0) * py + std::cos(q0) * pz;

  // Knee from the cosine rule, with the distance clamped to the knee's reach.
  const float q2_lo = std::fmax(limits[2].min_rad, 0.0f);
  const float q2_hi = std::fmin(limits[2].max_rad, kPi);
  const float d_max = leg_length(l1, l2, q2_lo);
  const float d_min = leg_length(l1, l2, q2_hi);
  const float d_raw = std::sqrt(x * x + z * z);
  const float d = clampf(d_raw, d_min, d_max, clamped);
  const float cos_q2 = (d * d - l1 * l1 - l2 * l2) / (2.0f * l1 * l2);
  bool unused = false;
  float q2 = std::acos(clampf(cos_q2, -1.0f, 1.0f, unused));
  q2 = clampf(q2, q2_lo, q2_hi, unused);

  // Upper leg: direction of the paw from straight down minus the knee's offset angle.
  const float phi = d_raw > 1e-9f ? std::atan2(x, -z) : 0.0f;
  const float beta = std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
  float q1 = wrap_pi(phi - beta);
  q1 = clampf(q1, limits[1].min_rad, limits[1].max_rad, clamped);

  out.joint_rad = {q0, q1, q2};
  out.clamped = clamped;
  return out;
}

}  // namespace hyperdog::controller
