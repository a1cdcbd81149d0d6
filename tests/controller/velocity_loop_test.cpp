// Velocity loop: forward kinematics against the independent Eigen chain, leg odometry
// against a known rigid body motion over fixed paws, and the stride / heading trim
// (direction, bounds, anti-windup, reset, switch).

#include "hyperdog/controller/velocity_loop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hyperdog/controller/body_planner.hpp"
#include "hyperdog/controller/ik.hpp"
#include "hyperdog/controller/servo_map.hpp"
#include "test_kinematics.hpp"
#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

TEST(VelocityLoop, ForwardKinematicsMatchesTheEigenChain) {
  const ControllerParams p = test::model_params();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (float q0 : {-0.3f, 0.0f, 0.25f})
      for (float q1 : {-0.6f, 0.1f, 0.7f})
        for (float q2 : {0.6f, 1.2f, 2.0f}) {
          const Vec3f q = {q0, q1, q2};
          const Vec3f f = leg_fk(p.leg[leg], q);
          const Eigen::Vector3d e = test::paw_fk(p.leg[leg], q);
          for (int k = 0; k < 3; ++k) EXPECT_NEAR(f[k], e[k], 1e-5) << "leg " << leg;
        }
  }
}

// Measured servo angles with every paw at `paw_m[i]` (body frame).
std::array<float, kNumJoints> servo_for(const ControllerParams& p, const std::array<Vec3f, kNumLegs>& paw_m) {
  std::array<float, kNumJoints> joint{};
  for (int i = 0; i < kNumLegs; ++i) {
    const LegIkResult ik = leg_ik(p.leg[i], &p.joint_limit[3 * i], paw_m[i]);
    for (int k = 0; k < 3; ++k) joint[3 * i + k] = ik.joint_rad[k];
  }
  return servo_from_joint(joint);
}

// Paws fixed on the ground while the body moves at (vx, vy) and turns at wz: the paws'
// body-frame positions over time; the odometry (IMU invalid, no rolling paw, unfiltered)
// recovers it.
TEST(VelocityLoop, OdometryRecoversARigidBodyMotionOverFixedPaws) {
  ControllerParams p = test::model_params();
  p.velocity.paw_radius_m = 0.0f;
  p.velocity.odom_filter_tau_s = 0.0f;
  const float vx = 0.2f, vy = -0.05f, wz = 0.3f;
  std::array<Vec3f, kNumLegs> ground{};
  for (int i = 0; i < kNumLegs; ++i) ground[i] = neutral_paw_m(p, i, 0.2f);
  VelocityState s;
  velocity_init(s);
  VelocityInput in;
  in.contact = {true, true, true, true};
  in.dt_s = 0.001f;
  GaitCommand gc;
  for (int k = 0; k <= 100; ++k) {
    const float t = 0.001f * static_cast<float>(k);
    // Body pose in the ground frame: yaw wz t, origin (vx, vy) t (small angles: exact rigid map).
    const float yaw = wz * t, c = std::cos(yaw), sn = std::sin(yaw);
    std::array<Vec3f, kNumLegs> paw{};
    for (int i = 0; i < kNumLegs; ++i) {
      const float dx = ground[i][0] - vx * t, dy = ground[i][1] - vy * t;
      paw[i] = {c * dx + sn * dy, -sn * dx + c * dy, ground[i][2]};
    }
    in.servo_measured_rad = servo_for(p, paw);
    in.time_us = static_cast<uint64_t>(k) * 1000u;
    velocity_step(p, s, in, VelocityCommand{}, gc);
  }
  // The body-frame velocity at the end (the ground-frame velocity rotated by -yaw).
  const float yaw = wz * 0.1f;
  const float bx = std::cos(yaw) * vx + std::sin(yaw) * vy, by = -std::sin(yaw) * vx + std::cos(yaw) * vy;
  EXPECT_NEAR(s.odom.yaw_rate_radps, wz, 0.02f);
  EXPECT_NEAR(s.odom.vx_mps, bx, 0.02f);
  EXPECT_NEAR(s.odom.vy_mps, by, 0.02f);
  EXPECT_NEAR(s.odom.yaw_rad, wz * 0.1f, 0.002f) << "integrated without the IMU";
}

// Sideways the paw spheres roll as the hip turns the legs about x: a stance paw's centre moves
// by -r x its hip angle's change while its contact point stays. Body at 0.15 m/s to the left over
// four such paws (the paw centres solved with the hip angles they give): the odometry reads the
// body's speed with velocity.odom_sideways_roll on; off (the fore-aft roll alone) it reads it
// about 8 % low.
float sideways_rolling_odometry(bool sideways_roll) {
  constexpr float kR = 0.02f, kVy = 0.15f;
  ControllerParams p = test::model_params();
  p.velocity.paw_radius_m = kR;
  p.velocity.odom_sideways_roll = sideways_roll;
  p.velocity.odom_filter_tau_s = 0.0f;
  std::array<Vec3f, kNumLegs> c0{};
  for (int i = 0; i < kNumLegs; ++i) c0[i] = neutral_paw_m(p, i, 0.2f);
  const std::array<float, kNumJoints> q_start = servo_for(p, c0);
  VelocityState s;
  velocity_init(s);
  VelocityInput in;
  in.contact = {true, true, true, true};
  in.dt_s = 0.001f;
  GaitCommand gc;
  std::array<float, kNumJoints> q = q_start;
  for (int k = 0; k <= 100; ++k) {
    const float t = 0.001f * static_cast<float>(k);
    std::array<Vec3f, kNumLegs> paw{};
    for (int it = 0; it < 4; ++it) {  // centre from the hip angle, the hip angle from the centre
      for (int i = 0; i < kNumLegs; ++i)
        paw[i] = {c0[i][0], c0[i][1] - kR * (q[3 * i] - q_start[3 * i]) - kVy * t, c0[i][2]};
      q = servo_for(p, paw);
    }
    in.servo_measured_rad = q;
    in.time_us = static_cast<uint64_t>(k) * 1000u;
    velocity_step(p, s, in, VelocityCommand{}, gc);
  }
  EXPECT_NEAR(s.odom.vx_mps, 0.0f, 0.002f);
  return s.odom.vy_mps;
}

TEST(VelocityLoop, OdometryCountsThePawsRollingSideways) {
  EXPECT_NEAR(sideways_rolling_odometry(true), 0.15f, 0.002f);
  EXPECT_LT(sideways_rolling_odometry(false), 0.15f * 0.95f) << "the paws' sideways roll left out";
}

// A trot of diagonal pairs (0.4 s stance, 0.4 s swing) with the body at 0.25 m/s: the stance
// paws sweep back at the body's speed, the swing paws forward at the same speed. Returns the
// odometry's mean (unfiltered) over 20 strides, with every leg read at every step, or each leg
// read as the firmware reads it (one leg per tick in ticks 4..19 of its 20 ms frame, the
// readings held in between and dated with their read times unless `dated` is false).
float trot_odometry_mean(const ControllerParams& p, bool held, bool dated = true) {
  constexpr float kV = 0.25f;
  constexpr int kHalf = 400;  // stance and swing [steps]
  std::array<Vec3f, kNumLegs> neutral{};
  for (int i = 0; i < kNumLegs; ++i) neutral[i] = neutral_paw_m(p, i, 0.2f);
  VelocityState s;
  velocity_init(s);
  VelocityInput in;
  in.imu_ok = true;
  in.dt_s = 0.001f;
  std::array<float, kNumJoints> reading{};
  GaitCommand gc;
  double sum = 0;
  int n = 0;
  for (int k = 0; k < 40 * kHalf; ++k) {
    const int phase = k % (2 * kHalf);
    std::array<Vec3f, kNumLegs> paw = neutral;
    for (int i = 0; i < kNumLegs; ++i) {
      // Legs FR and BL (0, 3) stance first, FL and BR (1, 2) swing first.
      const int own = (i == 0 || i == 3) ? phase : (phase + kHalf) % (2 * kHalf);
      const bool stance = own < kHalf;
      const float t = 0.001f * static_cast<float>(stance ? own : own - kHalf);
      paw[i][0] += stance ? 0.05f - kV * t : -0.05f + kV * t;
      in.contact[i] = stance;
      in.in_swing[i] = !stance;
    }
    const std::array<float, kNumJoints> now = servo_for(p, paw);
    const int slot = (k + 1) % 20;
    in.time_us = static_cast<uint64_t>(k + 1) * 1000u;
    for (int i = 0; i < kNumLegs; ++i)
      if (!held || k == 0 || (slot >= 4 && slot % 4 == i)) {
        for (int j = 3 * i; j < 3 * i + 3; ++j) reading[j] = now[j];
        if (held && dated) in.angle_read_us[i] = in.time_us;  // dated as the firmware dates them
      }
    in.servo_measured_rad = reading;
    velocity_step(p, s, in, VelocityCommand{}, gc);
    if (k >= 4 * kHalf) sum += s.odom.vx_mps, ++n;
  }
  return static_cast<float>(sum / n);
}

// Held readings (the firmware's one leg per tick): the odometry extrapolates a leg's last two
// samples and reads the speed it reads from readings at every step; without that it reads low.
TEST(VelocityLoop, OdometryOnHeldReadingsReadsTheSpeedOfEveryStepReadings) {
  ControllerParams p = test::model_params();
  p.velocity.paw_radius_m = 0.0f;
  p.velocity.odom_filter_tau_s = 0.0f;
  const float every = trot_odometry_mean(p, false);
  EXPECT_NEAR(every, 0.25f, 0.0025f);
  const float held = trot_odometry_mean(p, true);
  EXPECT_NEAR(held, every, 0.001f);
  const float undated = trot_odometry_mean(p, true, false);
  EXPECT_LT(undated, every - 0.002f) << "held readings without their times are taken as read at every step";
  p.velocity.odom_sample_gap_us = 0;
  EXPECT_NEAR(trot_odometry_mean(p, false), every, 1e-6f) << "readings at every step: the same either way";
  const float raw = trot_odometry_mean(p, true);
  EXPECT_LT(raw, every - 0.002f) << "held readings taken as they are";
  std::printf("odometry mean: every step %.4f m/s, held %.4f, held raw %.4f\n", every, held, raw);
}

// A loop running on a trot with a fixed measured velocity.
struct Rig {
  ControllerParams p = test::model_params();
  VelocityState s;
  VelocityInput in;
  uint64_t t_us = 0;
  Rig() {
    p.velocity.enabled = true;
    velocity_init(s);
    in.walking = true;
    in.normal = true;
    in.gait_type = GaitType::kTrot;
    in.imu_ok = true;
    in.dt_s = 0.001f;
    in.servo_measured_rad = servo_for(p, neutral());
  }
  std::array<Vec3f, kNumLegs> neutral() const {
    std::array<Vec3f, kNumLegs> n{};
    for (int i = 0; i < kNumLegs; ++i) n[i] = neutral_paw_m(p, i, 0.2f);
    return n;
  }
  // Runs for `steps` with the odometry forced to `meas_vx`; returns the last command.
  GaitCommand run(int steps, const GaitCommand& stick, float meas_vx) {
    GaitCommand gc;
    for (int k = 0; k < steps; ++k) {
      t_us += 1000;
      in.time_us = t_us;
      gc = stick;
      VelocityCommand ref;
      ref.vx_mps = stick.step_x_m / 0.4f;
      velocity_step(p, s, in, ref, gc);
      s.odom.vx_mps = meas_vx;
    }
    return gc;
  }
};

TEST(VelocityLoop, TooSlowLengthensTheStrideWithinItsBoundsAndWithoutWindup) {
  Rig r;
  GaitCommand stick;
  stick.step_x_m = 0.1f;  // 0.25 m/s over the trot's 0.4 s stance
  const GaitCommand first = r.run(10, stick, 0.15f);
  EXPECT_FLOAT_EQ(first.step_x_m, 0.1f) << "no trim before the gait has settled";
  const GaitCommand later = r.run(3000, stick, 0.15f);
  EXPECT_GT(later.step_x_m, 0.11f);
  const float max_m = (0.25f * (1.0f + r.p.velocity.max_trim_ratio) + r.p.velocity.max_trim_mps) * 0.4f;
  EXPECT_LE(later.step_x_m, max_m + 1e-5f);
  // Far too slow for a long time: the stride stays at the reach limit, the integral bounded,
  // and it comes back as soon as the speed is right.
  stick.step_x_m = 0.25f;
  const GaitCommand sat = r.run(20000, stick, 0.0f);
  EXPECT_FLOAT_EQ(sat.step_x_m, r.p.velocity.max_step_x_m);
  const GaitCommand back = r.run(1500, stick, 1.2f);
  EXPECT_LT(back.step_x_m, 0.25f) << "the integral did not wind up while saturated";
}

TEST(VelocityLoop, TooFastShortensAndZeroCommandStopsCreep) {
  Rig r;
  GaitCommand stick;
  stick.step_x_m = 0.1f;
  EXPECT_LT(r.run(4000, stick, 0.35f).step_x_m, 0.1f);
  Rig z;
  GaitCommand still;
  const GaitCommand c = z.run(4000, still, 0.02f);  // creeping forward at 2 cm/s
  EXPECT_LT(c.step_x_m, 0.0f);
  EXPECT_GE(c.step_x_m, -z.p.velocity.max_trim_mps * 0.4f - 1e-6f);
}

// The stick ramps to full speed after the loop has settled; the body follows the command
// exactly and the odometry reads it through its low-pass. Against the command low-passed
// the same way the error stays near 0 and the stride is the stick's; against the command
// itself the odometry's lag reads as too slow and the stride overshoots toward its bound.
float largest_ramp_overshoot_m(bool ref_filtered) {
  Rig r;
  r.p.velocity.speed_ref_filtered = ref_filtered;
  const float tau_s = r.p.velocity.odom_filter_tau_s, stance_s = 0.4f;
  float body_mps = 0.0f, odom_mps = 0.0f, worst_m = 0.0f;
  for (int k = 0; k < 4000; ++k) {
    const float t_s = 0.001f * static_cast<float>(k);
    GaitCommand gc;
    gc.step_x_m = 0.25f * std::min(std::max((t_s - 1.0f) / 0.5f, 0.0f), 1.0f);  // ramp over [1, 1.5] s
    const float stick_m = gc.step_x_m;
    VelocityCommand ref;
    ref.vx_mps = stick_m / stance_s;
    r.t_us += 1000;
    r.in.time_us = r.t_us;
    velocity_step(r.p, r.s, r.in, ref, gc);
    body_mps = ref.vx_mps;
    odom_mps += r.in.dt_s / tau_s * (body_mps - odom_mps);
    r.s.odom.vx_mps = odom_mps;
    worst_m = std::max(worst_m, gc.step_x_m - stick_m);
  }
  return worst_m;
}

TEST(VelocityLoop, ARampDoesNotWindTheTrimUp) {
  EXPECT_LT(largest_ramp_overshoot_m(true), 0.005f);
  EXPECT_GT(largest_ramp_overshoot_m(false), 0.02f) << "without the filtered reference the ramp winds the trim up";
}

TEST(VelocityLoop, HoldsTheHeadingWhenNoTurnIsCommanded) {
  Rig r;
  r.in.imu_yaw_rad = 0.5f;
  GaitCommand stick;
  r.run(10, stick, 0.0f);   // heading 0.5 rad latched
  r.in.imu_yaw_rad = 0.4f;  // turned right by 0.1 rad: turn left to hold
  EXPECT_GT(r.run(10, stick, 0.0f).turn_rad, 0.0f);
  r.in.imu_yaw_rad = 0.6f;
  EXPECT_LT(r.run(10, stick, 0.0f).turn_rad, 0.0f);
}

TEST(VelocityLoop, ResetsWhenStoppedOnLinkHoldAndWhenSwitchedOff) {
  Rig r;
  GaitCommand stick;
  stick.step_x_m = 0.1f;
  r.run(3000, stick, 0.1f);
  EXPECT_NE(r.s.trim_x_mps, 0.0f);
  r.in.normal = false;  // link hold
  const GaitCommand held = r.run(1, stick, 0.1f);
  EXPECT_EQ(r.s.trim_x_mps, 0.0f);
  EXPECT_FLOAT_EQ(held.step_x_m, 0.1f);
  EXPECT_EQ(held.turn_rad, 0.0f);
  r.in.normal = true;
  r.in.walking = false;
  r.run(1, stick, 0.1f);
  EXPECT_FALSE(r.s.running);
  Rig off;
  off.p.velocity.enabled = false;
  const GaitCommand c = off.run(3000, stick, 0.0f);
  EXPECT_EQ(c.step_x_m, 0.1f);
  EXPECT_EQ(c.turn_rad, 0.0f);
}

// The levelling cut at the legs' reach: a loop that reads too
// slow lengthens no stride beyond the stick's, and may still shorten it; with `yield_reach`
// off it lengthens it as anywhere else.
TEST(VelocityLoop, AtTheLegsReachTheStrideYieldsToTheStick) {
  Rig r;
  GaitCommand stick;
  stick.step_x_m = 0.1f;
  r.p.velocity.yield_reach = true;
  r.in.reach_limited = true;
  EXPECT_LE(r.run(3000, stick, 0.1f).step_x_m, 0.1f + 1e-6f) << "too slow: held at the stick's stride";
  EXPECT_LT(r.run(3000, stick, 0.4f).step_x_m, 0.1f) << "too fast: still shortened";
  Rig off;
  off.p.velocity.yield_reach = false;
  off.in.reach_limited = true;
  EXPECT_GT(off.run(3000, stick, 0.1f).step_x_m, 0.11f);
}

// On ground sloped more than `slope_yield_rad` fore-aft, up or down (the ground estimate
// under the stance paws), a loop that reads too slow lengthens no stride beyond the stick's
// and may still shorten it; on gentler ground it lengthens it as anywhere else.
TEST(VelocityLoop, OnASlopeTheStrideYieldsToTheStick) {
  GaitCommand stick;
  stick.step_x_m = 0.1f;
  for (const float sign : {1.0f, -1.0f}) {
    Rig r;
    r.in.ground_pitch_rad = sign * 1.5f * r.p.velocity.slope_yield_rad;
    EXPECT_LE(r.run(3000, stick, 0.1f).step_x_m, 0.1f + 1e-6f) << "too slow: held at the stick's stride";
    EXPECT_LT(r.run(3000, stick, 0.4f).step_x_m, 0.1f) << "too fast: still shortened";
  }
  Rig gentle;
  gentle.in.ground_pitch_rad = 0.5f * gentle.p.velocity.slope_yield_rad;
  EXPECT_GT(gentle.run(3000, stick, 0.1f).step_x_m, 0.11f);
}

// With `slope_yield_up` off only a descent yields to the slope: the ground rising in the
// commanded direction (forward up a ramp, ground pitch negative) lets a loop that reads too
// slow lengthen the stride; forward down one, and backward with the ground rising ahead of the
// body (backing down it), the stride still yields.
TEST(VelocityLoop, WithoutTheSlopeYieldUphillOnlyDescentsYield) {
  struct Case {
    float stride_m;    // the stick's fore-aft stride
    float pitch_sign;  // of the ground pitch, -1: rising ahead of the body
    bool climbing;
  };
  for (const Case c :
       {Case{0.1f, -1.0f, true}, Case{0.1f, 1.0f, false}, Case{-0.1f, -1.0f, false}, Case{-0.1f, 1.0f, true}}) {
    SCOPED_TRACE(testing::Message() << "stride " << c.stride_m << ", pitch sign " << c.pitch_sign);
    Rig r;
    r.p.velocity.slope_yield_up = false;
    r.in.ground_pitch_rad = c.pitch_sign * 1.5f * r.p.velocity.slope_yield_rad;
    GaitCommand stick;
    stick.step_x_m = c.stride_m;
    const float slow_mps = 0.4f * c.stride_m;  // too slow, either way
    const float stride_m = std::fabs(r.run(3000, stick, slow_mps).step_x_m);
    if (c.climbing) {
      EXPECT_GT(stride_m, 0.11f) << "a climb: lengthened";
    } else {
      EXPECT_LE(stride_m, 0.1f + 1e-6f) << "a descent: held at the stick's stride";
    }
  }
}

// The walk renews its stride one leg at a time and leans by design: the speed loop leaves
// its strides alone (a measured speed far off the command changes nothing) unless
// `walk_speed` is on; the heading part still turns it.
TEST(VelocityLoop, TheWalkKeepsTheStickStridesUnlessWalkSpeedIsOn) {
  Rig r;
  r.p.velocity.settle_us = 0;
  r.in.gait_type = GaitType::kWalk;
  GaitCommand stick;
  stick.step_x_m = 0.1f;
  stick.step_y_m = 0.02f;
  auto run_walk = [](Rig& w, const GaitCommand& c, int steps) {
    GaitCommand gc;
    for (int k = 0; k < steps; ++k) {
      w.t_us += 1000;
      w.in.time_us = w.t_us;
      gc = c;
      const std::array<std::array<float, 2>, kNumLegs> n{};
      velocity_step(w.p, w.s, w.in, commanded_velocity(w.p.gait, GaitType::kWalk, true, c, n), gc);
      w.s.odom.vx_mps = 0.0f;  // far too slow
      w.s.odom.vy_mps = 0.2f;  // leaning left fast
    }
    return gc;
  };
  const GaitCommand kept = run_walk(r, stick, 2000);
  EXPECT_EQ(kept.step_x_m, 0.1f);
  EXPECT_EQ(kept.step_y_m, 0.02f);
  EXPECT_EQ(r.s.trim_x_mps, 0.0f);
  r.in.imu_yaw_rad = 0.1f;  // turned left after the heading was latched at 0
  EXPECT_LT(run_walk(r, stick, 10).turn_rad, 0.0f) << "the heading part acts in the walk";
  Rig w;
  w.p.velocity.settle_us = 0;
  w.p.velocity.walk_speed = true;
  w.in.gait_type = GaitType::kWalk;
  const GaitCommand trimmed = run_walk(w, stick, 2000);
  EXPECT_GT(trimmed.step_x_m, 0.1f);
  EXPECT_LT(trimmed.step_y_m, 0.02f);
}

// With the filtered reference a commanded turn moves the held heading at the commanded rate
// through the odometry's low-pass: after one time constant it has turned by about
// rate x tau / e (1 - e^-1 of the way to rate x (t - tau)); with the raw command, rate x t.
float heading_ref_after_turn_s(bool ref_filtered, float t_s) {
  Rig r;
  r.p.velocity.speed_ref_filtered = ref_filtered;
  VelocityCommand ref;
  ref.yaw_rate_radps = 0.5f;
  const int steps = static_cast<int>(t_s * 1000.0f + 0.5f);
  for (int k = 0; k < steps; ++k) {
    r.t_us += 1000;
    r.in.time_us = r.t_us;
    GaitCommand gc;
    gc.side_rotation = true;
    velocity_step(r.p, r.s, r.in, ref, gc);
  }
  return r.s.heading_ref_rad;
}

TEST(VelocityLoop, TheFilteredReferenceEasesTheTurnReferenceIn) {
  const float tau_s = test::model_params().velocity.odom_filter_tau_s;
  EXPECT_NEAR(heading_ref_after_turn_s(false, tau_s), 0.5f * tau_s, 1e-3f);
  EXPECT_NEAR(heading_ref_after_turn_s(true, tau_s), 0.5f * tau_s * std::exp(-1.0f), 5e-3f);
}

}  // namespace
}  // namespace hyperdog::controller
