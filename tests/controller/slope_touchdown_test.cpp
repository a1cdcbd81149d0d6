// Climbing and descending touchdowns: each switch's hysteresis and its two slopes' check, and
// through the controller a trot on a steep slope running matched segments (linear with the
// switch off). One parameterised suite serves both directions.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>

#include "hyperdog/controller/level_reach.hpp"
#include "hyperdog/controller/param_table.hpp"
#include "test_driver.hpp"
#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

constexpr float kDeg = 0.017453292f;

// One direction's switch: its step function, its parameters and the gait that tries it.
struct SlopeSwitch {
  const char* name;
  bool (*step)(const GaitParams&, const GroundState&, bool);
  bool GaitParams::*enabled;
  float GaitParams::*on_slope_rad;
  float GaitParams::*off_slope_rad;
  const char* off_key;
  const char* on_key;
  float sign;  // ground tan_pitch per slope of this direction (a climb pitches the ground negative)
  bool ControllerState::*latched;
  int gait_button;  // the trot driven through the controller
};

const SlopeSwitch kClimb{"Climb",
                         climb_matching_step,
                         &GaitParams::climb_matching,
                         &GaitParams::climb_on_slope_rad,
                         &GaitParams::climb_off_slope_rad,
                         "gait.climb_off_slope_rad",
                         "gait.climb_on_slope_rad",
                         -1.0f,
                         &ControllerState::climbing,
                         kButtonB};
const SlopeSwitch kDescent{"Descent",
                           descent_matching_step,
                           &GaitParams::descent_matching,
                           &GaitParams::descent_on_slope_rad,
                           &GaitParams::descent_off_slope_rad,
                           "gait.descent_off_slope_rad",
                           "gait.descent_on_slope_rad",
                           1.0f,
                           &ControllerState::descending,
                           kButtonY};

// Names the direction in test listings instead of dumping the struct's bytes.
void PrintTo(const SlopeSwitch& s, std::ostream* os) {
  *os << s.name;
}

class SlopeTouchdown : public ::testing::TestWithParam<SlopeSwitch> {};

// On above the on slope, held between the two slopes, off below the off slope; never on the
// other direction's slope, without an estimate or switched off.
TEST_P(SlopeTouchdown, TurnsOnAndOffWithHysteresis) {
  const SlopeSwitch& s = GetParam();
  ControllerParams p = test::model_params();
  const float on_rad = p.gait.*s.on_slope_rad, off_rad = p.gait.*s.off_slope_rad;
  ASSERT_LT(off_rad + 2 * kDeg, on_rad) << "the test needs a band between the slopes";
  GroundState g;
  g.valid = true;
  const auto slope = [&](float rad) { g.tan_pitch = std::tan(s.sign * rad); };
  const auto step = [&](bool was_on) { return s.step(p.gait, g, was_on); };
  slope(off_rad - kDeg);
  EXPECT_FALSE(step(false));
  slope(on_rad + kDeg);
  EXPECT_TRUE(step(false));
  slope(0.5f * (on_rad + off_rad));
  EXPECT_TRUE(step(true)) << "between the slopes it stays on";
  EXPECT_FALSE(step(false)) << "between the slopes it stays off";
  slope(off_rad - kDeg);
  EXPECT_FALSE(step(true));
  slope(-(on_rad + kDeg));  // the other direction
  EXPECT_FALSE(step(true));
  slope(on_rad + kDeg);
  EXPECT_TRUE(step(false));
  g.valid = false;
  EXPECT_FALSE(step(true));
  g.valid = true;
  p.gait.*s.enabled = false;
  EXPECT_FALSE(step(true));
}

// The two slopes are checked against each other, naming both keys.
TEST_P(SlopeTouchdown, OffSlopeAboveTheOnSlopeIsRejected) {
  const SlopeSwitch& s = GetParam();
  ControllerParams p = test::model_params();
  ParamConflict c[4];
  EXPECT_EQ(check_param_relations(p, c, 4), 0);
  p.gait.*s.off_slope_rad = p.gait.*s.on_slope_rad + 0.01f;
  ASSERT_EQ(check_param_relations(p, c, 4), 1);
  EXPECT_STREQ(c[0].key->name, s.off_key);
  ASSERT_NE(c[0].other, nullptr);
  EXPECT_STREQ(c[0].other->name, s.on_key);
}

// Through the controller: a trot that has found a 20 deg slope (the estimate held while the IMU
// is unusable, as the estimate itself is) keeps the switch latched and runs matched segments on
// every leg; with the switch off the segments stay linear.
TEST_P(SlopeTouchdown, ATrotOnASteepSlopeLandsMatched) {
  const SlopeSwitch& s = GetParam();
  for (const bool enabled : {true, false}) {
    ControllerParams p = test::model_params();
    p.gait.trot_matching = false;  // the classic trot's linear touchdowns, not its default matched ones
    p.gait.*s.enabled = enabled;
    test::Driver d(p);
    d.start_walking(s.gait_button);
    d.pad.axes[kAxisRightY] = 0.4f;
    d.state.ground.valid = true;
    d.state.ground.tan_pitch = std::tan(s.sign * 20.0f * kDeg);
    d.state.*s.latched = true;
    d.echo_sensors = false;
    for (int i = 0; i < 1000; ++i) {
      d.in.sensors.servo_angle_rad = d.out.servo_angle_rad;
      d.in.sensors.imu.valid = false;
      d.step_once();
    }
    ASSERT_TRUE(d.out.walking);
    EXPECT_EQ(d.state.*s.latched, enabled);
    for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_EQ(d.state.gait.leg[leg].matched, enabled) << "leg " << leg;
  }
}

INSTANTIATE_TEST_SUITE_P(Directions, SlopeTouchdown, ::testing::Values(kClimb, kDescent),
                         [](const ::testing::TestParamInfo<SlopeSwitch>& info) { return info.param.name; });

}  // namespace
}  // namespace hyperdog::controller
