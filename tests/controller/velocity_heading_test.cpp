// Heading loop of the velocity loop: its gains are per stride, so the turn a heading error
// asks for per stride is the same for the classic trot (0.4 s stance) and the short-swing
// trot (0.6 s stance), checked against the hand computation turn = kp x error; the integral
// adds ki x error per stride walked.

#include <gtest/gtest.h>

#include "hyperdog/controller/velocity_loop.hpp"
#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

// The loop on gait `type`, heading latched at 0, then the IMU reading `yaw_rad` for
// `steps` control periods of 1 ms; returns the last command.
GaitCommand turn_after(ControllerParams p, GaitType type, float yaw_rad, int steps) {
  p.velocity.enabled = true;
  VelocityState s;
  velocity_init(s);
  VelocityInput in;
  in.walking = true;
  in.normal = true;
  in.gait_type = type;
  in.imu_ok = true;
  in.dt_s = 0.001f;
  GaitCommand gc;
  uint64_t t_us = 0;
  for (int k = 0; k < steps; ++k) {
    t_us += 1000;
    in.time_us = t_us;
    in.imu_yaw_rad = k == 0 ? 0.0f : yaw_rad;
    gc = GaitCommand{};
    velocity_step(p, s, in, VelocityCommand{}, gc);
  }
  return gc;
}

float stance_s(const ControllerParams& p, GaitType type) {
  const GaitSchedule sch = gait_schedule(p.gait, type);
  return static_cast<float>(sch.cycle_us - sch.swing_us) * 1e-6f;
}

TEST(VelocityHeading, TheProportionalTurnPerStrideIsTheSameForEveryTrot) {
  const ControllerParams p = test::model_params();
  const float e_rad = 0.05f;  // turned right by 0.05 rad: turn left by kp x 0.05 per stride
  for (GaitType type : {GaitType::kTrot, GaitType::kShortTrot}) {
    SCOPED_TRACE(static_cast<int>(type));
    // Before the integrals start (settle_us): the proportional part alone.
    const GaitCommand gc = turn_after(p, type, -e_rad, 10);
    EXPECT_NEAR(gc.turn_rad, p.velocity.heading_kp_per_stride * e_rad, 1e-5f);
  }
  // The two trots' stance times differ, so a rate gain would not give equal turns.
  EXPECT_GT(stance_s(p, GaitType::kShortTrot), 1.4f * stance_s(p, GaitType::kTrot));
}

TEST(VelocityHeading, TheIntegralAddsItsGainPerStrideWalked) {
  ControllerParams p = test::model_params();
  p.velocity.settle_us = 0;
  const float e_rad = 0.05f;
  for (GaitType type : {GaitType::kTrot, GaitType::kShortTrot}) {
    SCOPED_TRACE(static_cast<int>(type));
    const float t_s = stance_s(p, type);
    const int steps = static_cast<int>(t_s * 1000.0f);  // one stride of walking
    const GaitCommand gc = turn_after(p, type, -e_rad, steps + 1);
    const float expected_rad = (p.velocity.heading_kp_per_stride + p.velocity.heading_ki_per_stride2) * e_rad;
    EXPECT_NEAR(gc.turn_rad, expected_rad, 0.02f * expected_rad);
  }
}

TEST(VelocityHeading, NoGainNoTurn) {
  ControllerParams p = test::model_params();
  p.velocity.heading_kp_per_stride = 0.0f;
  p.velocity.heading_ki_per_stride2 = 0.0f;
  EXPECT_EQ(turn_after(p, GaitType::kTrot, -0.1f, 2000).turn_rad, 0.0f);
}

}  // namespace
}  // namespace hyperdog::controller
