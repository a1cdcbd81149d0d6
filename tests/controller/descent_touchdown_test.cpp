// Descending touchdowns: the choice's hysteresis, and through the controller a trot on a steep
// descent running matched segments (linear with the feature off).
#include "hyperdog/controller/level_reach.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hyperdog/controller/param_table.hpp"
#include "test_driver.hpp"
#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

constexpr float kDeg = 0.017453292f;

// On above the on slope, held between the two slopes, off below the off slope; never on a
// climb, without an estimate or switched off.
TEST(DescentTouchdown, TurnsOnAndOffWithHysteresis) {
  ControllerParams p = test::model_params();
  GroundState g;
  g.valid = true;
  const auto descent = [&](float deg) { g.tan_pitch = std::tan(deg * kDeg); };
  descent(10.0f);
  EXPECT_FALSE(descent_matching_step(p.gait, g, false));
  descent(13.0f);
  EXPECT_TRUE(descent_matching_step(p.gait, g, false));
  descent(6.0f);  // a ramp's foot: front paws on the flat, rear ones on the ramp
  EXPECT_TRUE(descent_matching_step(p.gait, g, true)) << "between the slopes it stays on";
  EXPECT_FALSE(descent_matching_step(p.gait, g, false)) << "between the slopes it stays off";
  descent(3.0f);
  EXPECT_FALSE(descent_matching_step(p.gait, g, true));
  descent(-20.0f);  // a climb
  EXPECT_FALSE(descent_matching_step(p.gait, g, true));
  descent(20.0f);
  g.valid = false;
  EXPECT_FALSE(descent_matching_step(p.gait, g, false));
  g.valid = true;
  p.gait.descent_matching = false;
  EXPECT_FALSE(descent_matching_step(p.gait, g, true));
}

// The two slopes are checked against each other, naming both keys.
TEST(DescentTouchdown, OffSlopeAboveTheOnSlopeIsRejected) {
  ControllerParams p = test::model_params();
  ParamConflict c[4];
  EXPECT_EQ(check_param_relations(p, c, 4), 0);
  p.gait.descent_off_slope_rad = p.gait.descent_on_slope_rad + 0.01f;
  ASSERT_EQ(check_param_relations(p, c, 4), 1);
  EXPECT_STREQ(c[0].key->name, "gait.descent_off_slope_rad");
  ASSERT_NE(c[0].other, nullptr);
  EXPECT_STREQ(c[0].other->name, "gait.descent_on_slope_rad");
}

// Through the controller: a short-swing trot that has found a 20 deg descent (the estimate held
// while the IMU is unusable) runs matched segments on every leg; with the feature off, linear.
TEST(DescentTouchdown, ATrotOnASteepDescentLandsMatched) {
  for (const bool enabled : {true, false}) {
    ControllerParams p = test::model_params();
    p.gait.descent_matching = enabled;
    test::Driver d(p);
    d.start_walking(kButtonY);
    d.pad.axes[kAxisRightY] = 0.4f;
    d.state.ground.valid = true;
    d.state.ground.tan_pitch = std::tan(20.0f * kDeg);
    d.state.descending = true;
    d.echo_sensors = false;
    for (int i = 0; i < 1000; ++i) {
      d.in.sensors.servo_angle_rad = d.out.servo_angle_rad;
      d.in.sensors.imu.valid = false;
      d.step_once();
    }
    ASSERT_TRUE(d.out.walking);
    EXPECT_EQ(d.state.descending, enabled);
    for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_EQ(d.state.gait.leg[leg].matched, enabled) << "leg " << leg;
  }
}

}  // namespace
}  // namespace hyperdog::controller
