// Yaw hold: the body's yaw over its paws against the IMU's heading error, checked against
// hand computations of its PI-D law, its bound and rate limit, and that it does nothing
// while switched off, not holding, without a usable IMU, or (by default) in a gait other than
// the classic trot. Through the whole controller step:
// the correction reaches the paw targets as a body yaw about the body origin.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hyperdog/controller/controller.hpp"
#include "hyperdog/controller/yaw_hold.hpp"
#include "test_driver.hpp"
#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

YawHoldParams on_params() {
  YawHoldParams p;
  p.enabled = true;
  p.all_gaits = true;  // the input's gait does not matter unless a test says so
  p.kp = 0.5f;
  p.ki_per_s = 10.0f;
  p.kd_s = 0.02f;
  p.max_correction_rad = 0.2f;
  p.max_rate_radps = 100.0f;  // no rate limit unless a test sets one
  return p;
}

YawHoldInput holding(float yaw_rad, float gyro_z_radps = 0.0f) {
  YawHoldInput in;
  in.hold = true;
  in.imu_usable = true;
  in.imu_yaw_rad = yaw_rad;
  in.gyro_z_radps = gyro_z_radps;
  in.dt_s = 0.001f;
  return in;
}

TEST(YawHold, TheHeadingAtTheStartIsHeldAndAnErrorIsTurnedBack) {
  const YawHoldParams p = on_params();
  YawHoldState s;
  yaw_hold_init(s);
  EXPECT_FLOAT_EQ(yaw_hold_step(p, s, holding(0.3f)), 0.0f);  // the held heading is 0.3 rad
  // Kicked 0.02 rad to the left, turning at 0.5 rad/s: one step of 1 ms.
  const float c = yaw_hold_step(p, s, holding(0.32f, 0.5f));
  const float integral = -p.ki_per_s * 0.02f * 0.001f;
  EXPECT_NEAR(c, integral - p.kp * 0.02f - p.kd_s * 0.5f, 1e-6f);
  EXPECT_LT(c, 0.0f);  // the body is yawed right, back toward the held heading
}

TEST(YawHold, TheIntegralRemovesAHeldError) {
  const YawHoldParams p = on_params();
  YawHoldState s;
  yaw_hold_init(s);
  yaw_hold_step(p, s, holding(0.0f));
  // The paws' heading turned 0.05 rad left and stays so: the body over the paws is yawed
  // by the correction, the IMU reads paws + correction; the integral drives it to zero.
  float c = 0.0f;
  for (int k = 0; k < 3000; ++k) c = yaw_hold_step(p, s, holding(0.05f + c));
  EXPECT_NEAR(c, -0.05f, 1e-3f);
}

TEST(YawHold, TheCorrectionIsBoundedAndRateLimited) {
  YawHoldParams p = on_params();
  p.max_rate_radps = 2.0f;
  YawHoldState s;
  yaw_hold_init(s);
  yaw_hold_step(p, s, holding(0.0f));
  const float c1 = yaw_hold_step(p, s, holding(0.5f));
  EXPECT_NEAR(c1, -0.002f, 1e-6f);  // 2 rad/s over 1 ms
  float c = c1;
  for (int k = 0; k < 1000; ++k) c = yaw_hold_step(p, s, holding(0.5f));
  EXPECT_FLOAT_EQ(c, -p.max_correction_rad);
  EXPECT_GE(s.integral_rad, -p.max_correction_rad);
}

TEST(YawHold, OffNotHoldingOrWithoutTheImuItReturnsToZero) {
  const YawHoldParams on = on_params();
  for (int which = 0; which < 3; ++which) {
    SCOPED_TRACE(which);
    YawHoldState s;
    yaw_hold_init(s);
    yaw_hold_step(on, s, holding(0.0f));
    for (int k = 0; k < 100; ++k) yaw_hold_step(on, s, holding(0.1f));
    ASSERT_LT(s.correction_rad, -0.01f);
    YawHoldParams p = on;
    YawHoldInput in = holding(0.1f);
    if (which == 0) p.enabled = false;
    if (which == 1) in.hold = false;
    if (which == 2) in.imu_usable = false;
    p.max_rate_radps = 2.0f;
    float c = 0.0f;
    for (int k = 0; k < 200; ++k) c = yaw_hold_step(p, s, in);
    EXPECT_FLOAT_EQ(c, 0.0f);
    EXPECT_FALSE(s.active);
    // Taken up again: the heading of that moment is held, no jump.
    EXPECT_FLOAT_EQ(yaw_hold_step(on, s, holding(0.4f)), 0.0f);
  }
}

TEST(YawHold, ByDefaultOnlyTheClassicTrotIsHeld) {
  const YawHoldParams p = YawHoldParams{};  // the defaults: on, the classic trot alone
  ASSERT_TRUE(p.enabled);
  ASSERT_FALSE(p.all_gaits);
  for (bool classic : {false, true}) {
    SCOPED_TRACE(classic);
    YawHoldState s;
    yaw_hold_init(s);
    YawHoldInput in = holding(0.0f);
    in.classic_trot = classic;
    yaw_hold_step(p, s, in);
    in.imu_yaw_rad = 0.1f;
    float c = 0.0f;
    for (int k = 0; k < 100; ++k) c = yaw_hold_step(p, s, in);
    EXPECT_EQ(s.active, classic);
    if (classic) {
      EXPECT_LT(c, -0.01f);
    } else {
      EXPECT_FLOAT_EQ(c, 0.0f);
    }
  }
}

// The paws' heading turned 0.05 rad left while a gait runs in place (the IMU reads the body's
// yaw over the paws plus 0.05). Where the hold acts the body pose is yawed back by 0.05 rad,
// elsewhere it carries no yaw at all: the defaults hold the classic trot (B) and not the
// short-swing trot (Y), `all_gaits` holds both, `enabled` off neither.
TEST(YawHold, TheControllerYawsTheBodyBackOverItsPaws) {
  struct Case {
    bool enabled;
    bool all_gaits;
    int button;
    bool held;
  };
  for (const Case c :
       {Case{true, false, kButtonB, true}, Case{true, false, kButtonY, false}, Case{true, true, kButtonY, true},
        Case{false, true, kButtonB, false}, Case{false, true, kButtonY, false}}) {
    SCOPED_TRACE(testing::Message() << "enabled " << c.enabled << ", all gaits " << c.all_gaits << ", button "
                                    << c.button);
    ControllerParams p = test::model_params();
    p.yaw_hold.enabled = c.enabled;
    p.yaw_hold.all_gaits = c.all_gaits;
    p.imu_check.enabled = false;  // the echoed IMU reading is constant (it would read as frozen)
    test::Driver d(p);
    d.start_walking(c.button);
    ASSERT_TRUE(d.out.walking);
    d.echo_sensors = false;
    d.in.sensors.imu.valid = true;
    float max_abs_rad = 0.0f;
    for (int k = 0; k < 3000; ++k) {
      d.in.sensors.servo_angle_rad = d.out.servo_angle_rad;
      d.in.sensors.imu.yaw_rad = d.out.body_pose.yaw_rad + 0.05f;
      d.step_once();
      max_abs_rad = std::max(max_abs_rad, std::fabs(d.out.yaw_hold_rad));
      EXPECT_FLOAT_EQ(d.out.body_pose.yaw_rad, d.state.pose.yaw_rad + d.out.yaw_hold_rad);
    }
    ASSERT_TRUE(d.out.walking);
    if (c.held) {
      EXPECT_NEAR(d.out.yaw_hold_rad, -0.05f, 0.005f);
    } else {
      EXPECT_EQ(max_abs_rad, 0.0f);
    }
  }
}

}  // namespace
}  // namespace hyperdog::controller
