// The firmware's attitude estimate (AttitudeFilter) against a synthetic body whose true
// attitude, rates and accelerations are known: a trot's periodic accelerations at a fixed
// attitude (level and on a 20 deg slope), a gyro bias, an impact, a turn. The same cases run
// through the per-sample angle blend it replaced (AttitudeMode::kComplementary), which lets
// the body's accelerations into the gravity direction: those checks show what the weighted
// filter fixes.
#include <gtest/gtest.h>

#include <cmath>

#include "hyperdog/firmware/imu.hpp"

namespace hyperdog::firmware {
namespace {

constexpr float kDt_s = 0.002f;  // the firmware's 500 Hz inertial rate
constexpr float kRad = 0.017453292f;
constexpr float kPi = 3.14159265f;
constexpr float kG = kStandardGravity_mps2;

// The true motion at time t: roll, pitch (yaw 0), body rates and the base's acceleration in
// the world frame.
struct Truth {
  float roll_rad = 0, pitch_rad = 0;
  float roll_rate_radps = 0, pitch_rate_radps = 0;
  float accel_world_mps2[3] = {0, 0, 0};
};

// The IMU reading of that motion: specific force R^T (a - g) and the body rates (yaw 0, so
// R = Ry(pitch) Rx(roll); body rates from the Euler rates with yaw rate 0), plus a gyro bias.
ImuSample reading(const Truth& t, const float gyro_bias_radps[3]) {
  const float f[3] = {t.accel_world_mps2[0], t.accel_world_mps2[1], t.accel_world_mps2[2] + kG};
  const float cr = std::cos(t.roll_rad), sr = std::sin(t.roll_rad);
  const float cp = std::cos(t.pitch_rad), sp = std::sin(t.pitch_rad);
  // R^T f with R = Ry(p) Rx(r): rows of R^T = columns of R.
  ImuSample s;
  s.accel_mps2 = {cp * f[0] - sp * f[2], sr * sp * f[0] + cr * f[1] + sr * cp * f[2],
                  cr * sp * f[0] - sr * f[1] + cr * cp * f[2]};
  // Body rates of roll rate r' about x and pitch rate p' about the once-rolled y axis.
  s.gyro_radps = {t.roll_rate_radps + gyro_bias_radps[0], cr * t.pitch_rate_radps + gyro_bias_radps[1],
                  -sr * t.pitch_rate_radps + gyro_bias_radps[2]};
  return s;
}

// Runs a filter over `seconds` of the motion and returns the mean and the largest absolute
// roll and pitch error over the last `judge_s` [rad].
struct Errors {
  float mean_pitch = 0, mean_roll = 0, max_abs = 0;
};
template <typename Motion>
Errors run(AttitudeMode mode, Motion motion, float seconds, float judge_s, const float bias[3]) {
  AttitudeFilter f;
  f.params.mode = mode;
  const int n = static_cast<int>(seconds / kDt_s);
  const int judge_from = n - static_cast<int>(judge_s / kDt_s);
  Errors e;
  int judged = 0;
  for (int k = 0; k < n; ++k) {
    const Truth t = motion(static_cast<float>(k) * kDt_s);
    f.update(reading(t, bias), k == 0 ? 0.0f : kDt_s);
    if (k < judge_from) continue;
    const float ep = f.pitch_rad - t.pitch_rad, er = f.roll_rad - t.roll_rad;
    e.mean_pitch += ep;
    e.mean_roll += er;
    e.max_abs = std::fmax(e.max_abs, std::fmax(std::fabs(ep), std::fabs(er)));
    ++judged;
  }
  e.mean_pitch /= static_cast<float>(judged);
  e.mean_roll /= static_cast<float>(judged);
  return e;
}

constexpr float kNoBias[3] = {0, 0, 0};

// A trot's base acceleration at 1.25 Hz (0.8 s cycle, two stances): a vertical bump at each
// touchdown and a fore-aft push in phase with it (the stance's push comes with the load),
// plus a sideways sway at the cycle rate. Zero mean over a cycle (the robot walks at a
// constant mean speed); peaks 0.35 g vertical, 2 m/s^2 fore-aft, 0.8 m/s^2 sideways.
void trot_accel(float t, float slope_rad, float out[3]) {
  const float w = 2.0f * kPi * 2.5f;  // one stance every 0.4 s
  const float bump = std::sin(w * t) + 0.4f * std::cos(2.0f * w * t);
  const float along = 2.0f * std::sin(w * t);  // along the ground, in phase with the bump
  const float vertical = 0.35f * kG * 0.7f * bump;
  const float side = 0.8f * std::sin(0.5f * w * t);
  // The along-ground push on a slope climbing in +x.
  out[0] = along * std::cos(slope_rad);
  out[1] = side;
  out[2] = vertical + along * std::sin(slope_rad);
}

TEST(AttitudeFilter, KeepsATrotsAccelerationsOutOfTheGravityDirection) {
  auto level_trot = [](float t) {
    Truth x;
    trot_accel(t, 0.0f, x.accel_world_mps2);
    return x;
  };
  const Errors weighted = run(AttitudeMode::kGravityWeighted, level_trot, 20.0f, 10.0f, kNoBias);
  const Errors blend = run(AttitudeMode::kComplementary, level_trot, 20.0f, 10.0f, kNoBias);
  // The weighted filter: mean error under 0.2 deg, ripple under 1 deg.
  EXPECT_LT(std::fabs(weighted.mean_pitch), 0.2f * kRad) << weighted.mean_pitch / kRad << " deg";
  EXPECT_LT(std::fabs(weighted.mean_roll), 0.2f * kRad) << weighted.mean_roll / kRad << " deg";
  EXPECT_LT(weighted.max_abs, 1.0f * kRad) << weighted.max_abs / kRad << " deg";
  // The per-sample angle blend averages angles, biased by the push that comes with the load.
  EXPECT_GT(std::fabs(blend.mean_pitch), 1.0f * kRad) << blend.mean_pitch / kRad << " deg";
}

TEST(AttitudeFilter, HoldsTheBodysPitchOnASlopeWhileTrotting) {
  // Climbing a 20 deg slope with the body pitched nose-up 12 deg (levelled part of the way),
  // rocking +-2 deg in pitch at the stride rate (the gyro sees it).
  const float slope = 20.0f * kRad;
  auto slope_trot = [slope](float t) {
    Truth x;
    trot_accel(t, slope, x.accel_world_mps2);
    const float w = 2.0f * kPi * 2.5f;
    x.pitch_rad = -12.0f * kRad + 2.0f * kRad * std::sin(w * t + 0.5f);
    x.pitch_rate_radps = 2.0f * kRad * w * std::cos(w * t + 0.5f);
    return x;
  };
  const Errors weighted = run(AttitudeMode::kGravityWeighted, slope_trot, 20.0f, 10.0f, kNoBias);
  const Errors blend = run(AttitudeMode::kComplementary, slope_trot, 20.0f, 10.0f, kNoBias);
  EXPECT_LT(std::fabs(weighted.mean_pitch), 0.3f * kRad) << weighted.mean_pitch / kRad << " deg";
  EXPECT_LT(weighted.max_abs, 1.2f * kRad) << weighted.max_abs / kRad << " deg";
  EXPECT_GT(std::fabs(blend.mean_pitch), 1.0f * kRad) << blend.mean_pitch / kRad << " deg";
}

TEST(AttitudeFilter, LearnsAGyroBias) {
  // Standing still on 5 deg of roll with the gyro reading 2 deg/s in x and -1.5 deg/s in y too
  // much: the bias estimate takes it out; the blend sits tau x bias away (4 deg).
  const float bias[3] = {2.0f * kRad, -1.5f * kRad, 0.0f};
  auto still = [](float) {
    Truth x;
    x.roll_rad = 5.0f * kRad;
    return x;
  };
  const Errors weighted = run(AttitudeMode::kGravityWeighted, still, 60.0f, 10.0f, bias);
  const Errors blend = run(AttitudeMode::kComplementary, still, 60.0f, 10.0f, bias);
  EXPECT_LT(weighted.max_abs, 0.05f * kRad) << weighted.max_abs / kRad << " deg";
  EXPECT_GT(blend.max_abs, 3.0f * kRad) << blend.max_abs / kRad << " deg";
  // The estimate itself.
  AttitudeFilter f;
  for (int k = 0; k < 30000; ++k) f.update(reading(still(0.0f), bias), k == 0 ? 0.0f : kDt_s);
  EXPECT_NEAR(f.gyro_bias_radps[0], bias[0], 0.02f * kRad);
  EXPECT_NEAR(f.gyro_bias_radps[1], bias[1], 0.02f * kRad);
  // The controller gets the corrected rate.
  EXPECT_NEAR(f.rate_radps[0], 0.0f, 0.02f * kRad);
}

TEST(AttitudeFilter, DoesNotLearnAFailedGyroAsABias) {
  // A gyro reading 20 deg/s off (a failed chip, far beyond the MPU-9250's zero-rate offset):
  // the bias estimate stays within its bound (it learns only while the correction is small)
  // and the attitude error shows the fault (the controller's IMU check can find it).
  const float bias[3] = {20.0f * kRad, 0.0f, 0.0f};
  AttitudeFilter f;
  Truth still;
  for (int k = 0; k < 30000; ++k) f.update(reading(still, bias), k == 0 ? 0.0f : kDt_s);
  EXPECT_LE(std::fabs(f.gyro_bias_radps[0]), f.params.max_bias_radps);
  EXPECT_GT(std::fabs(f.roll_rad), 10.0f * kRad);
}

TEST(AttitudeFilter, AnImpactHardlyMovesIt) {
  // Level, still, then 40 ms of 5 g up and 2 g forward (a hard landing): the weight is 0
  // beyond 4 g, so the estimate stays where the gyro (zero) holds it.
  auto landing = [](float t) {
    Truth x;
    if (t >= 2.0f && t < 2.04f) {
      x.accel_world_mps2[0] = 2.0f * kG;
      x.accel_world_mps2[2] = 4.0f * kG;
    }
    return x;
  };
  AttitudeFilter weighted, blend;
  blend.params.mode = AttitudeMode::kComplementary;
  float worst_weighted = 0, worst_blend = 0;
  for (int k = 0; k < 2000; ++k) {
    const ImuSample s = reading(landing(static_cast<float>(k) * kDt_s), kNoBias);
    weighted.update(s, k == 0 ? 0.0f : kDt_s);
    blend.update(s, k == 0 ? 0.0f : kDt_s);
    worst_weighted = std::fmax(worst_weighted, std::fabs(weighted.pitch_rad));
    worst_blend = std::fmax(worst_blend, std::fabs(blend.pitch_rad));
  }
  EXPECT_LT(worst_weighted, 0.01f * kRad);
  EXPECT_GT(worst_blend, 0.2f * kRad);
}

TEST(AttitudeFilter, FollowsATiltThroughTheGyro) {
  // From level to 20 deg nose-down in 1 s (the foot of a ramp) and held: the gyro carries it,
  // the estimate lags by at most half a degree.
  auto tilt = [](float t) {
    Truth x;
    const float r = 20.0f * kRad;
    if (t >= 2.0f && t < 3.0f) {
      x.pitch_rad = r * (t - 2.0f);
      x.pitch_rate_radps = r;
    } else if (t >= 3.0f) {
      x.pitch_rad = r;
    }
    return x;
  };
  const Errors weighted = run(AttitudeMode::kGravityWeighted, tilt, 6.0f, 4.5f, kNoBias);
  EXPECT_LT(weighted.max_abs, 0.5f * kRad) << weighted.max_abs / kRad << " deg";
}

TEST(AttitudeFilter, IntegratesYawAndConvergesFromAnyStart) {
  const float g = kG;
  ImuSample t;
  t.accel_mps2 = {0, 0, g};
  t.gyro_radps = {0, 0, 0.5f};
  AttitudeFilter y;
  y.update(t, 0.0f);
  for (int k = 0; k < 1000; ++k) y.update(t, kDt_s);
  EXPECT_NEAR(y.yaw_rad, 1.0f, 1e-3f);
  // Started 60 deg off in roll: back within 0.1 deg after 20 tau (the last degrees at the
  // bias loop's pace).
  AttitudeFilter f;
  ImuSample level;
  level.accel_mps2 = {0, 0, g};
  f.update(level, 0.0f);
  f.set_attitude(60.0f * kRad, 0.0f, 0.0f);
  for (int k = 0; k < static_cast<int>(20.0f * f.params.tau_s / kDt_s); ++k) f.update(level, kDt_s);
  EXPECT_NEAR(f.roll_rad, 0.0f, 0.1f * kRad);
}

}  // namespace
}  // namespace hyperdog::firmware
