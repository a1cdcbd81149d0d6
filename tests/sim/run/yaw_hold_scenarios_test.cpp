// The bundled yaw hold scenarios: with the yaw hold on (their own `controller: params:`) the
// classic trot keeps its heading; switched off (`yaw_hold.enabled: false`) the same runs lose
// it. The classic trot with its default matched touchdowns (gait.trot_matching) holds its
// heading at 40 % stick by itself (yaw_hold_trot_classic: 2.6 deg with the hold off), so there
// the hold is shown on the trot with linear touchdowns (gait.trot_matching off:
// scenarios/yaw_hold_trot_classic.yaml 22 deg off against 5.5 deg on). speed_trot_classic_mu05.yaml,
// velocity loop on, friction 0.5, needs the hold with the matched touchdowns too (6.0 deg off,
// bound 5). With the velocity loop on friction 1.0 (speed_trot_sideways and speed_trot_backward,
// the short-swing trot, and speed_trot_classic with linear touchdowns: the hold with its
// integral at 5/s and gyro damping) the same holds: at the files' seeds 10.7, 7.7 and 10.7 deg
// off against 4.2, 4.4 and 4.1 deg on (bounds 8, 7 and 5 deg). At full stick
// (speed_trot_full_stick.yaml, the classic trot as it runs by default) the hold keeps the heading
// within 5 deg and the trot out of its slow mode: seeds 1-20, 2.4-3.7 deg on against 5.7-15.7
// off, and off two seeds roll into the slow mode (speed ratio 0.45 at seed 3, 0.50 at seed 10).

#include <gtest/gtest.h>

#include <vector>

#include "sim/run/runner.hpp"
#include "tests/common/scenario_variant.hpp"

namespace hyperdog::sim {
namespace {

using test::ControllerSetting;
using test::failed;
using test::run_bundled_with;

// The touchdowns each case runs with: the file's (the defaults) or the classic trot's linear ones.
struct HoldCase {
  const char* name;
  bool linear_touchdowns;
};

std::vector<ControllerSetting> hold_settings(const HoldCase& c, bool hold) {
  std::vector<ControllerSetting> s = {{"params.yaw_hold.enabled", hold ? "true" : "false"}};
  if (c.linear_touchdowns) s.push_back(test::kLinearClassicTrot);
  return s;
}

TEST(YawHoldScenarios, WithTheHoldOnTheClassicTrotKeepsItsHeading) {
  for (const HoldCase c : {HoldCase{"yaw_hold_trot_classic", true}, HoldCase{"trot_classic_forward", false},
                           HoldCase{"speed_trot_classic_mu05", false}}) {
    SCOPED_TRACE(c.name);
    const RunResult r = run_bundled_with(c.name, hold_settings(c, true), "on");
    EXPECT_TRUE(r.passed);
  }
}

// On its linear touchdowns the classic trot yaws away without the hold. Its default matched
// touchdowns hold the heading at 40 % stick without it (friction 0.5, speed_trot_classic_mu05:
// 3.0-3.8 deg over seeds 1..20 against the 5 deg bound; at 60 %, the test below, they do not).
TEST(YawHoldScenarios, WithoutTheHoldTheClassicTrotYawsAway) {
  const HoldCase c{"yaw_hold_trot_classic", true};
  const RunResult r = run_bundled_with(c.name, hold_settings(c, false), "off");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "heading_drift"));
}

// The short-swing speed files (sideways, backward) land matched and keep their heading within
// 3.3-4.2 deg without the hold too (seeds 1..20; with it 1.4-1.9); on their linear touchdowns
// they lose it (SpeedScenarios.WithoutShortSwingTrotMatchingTheShortTrotsLoseHeadingOrSpeed).
TEST(YawHoldScenarios, WithTheVelocityLoopOnFriction1TheHoldKeepsTheHeading) {
  for (const HoldCase c : {HoldCase{"speed_trot_classic", true}}) {
    SCOPED_TRACE(c.name);
    const RunResult on = run_bundled_with(c.name, hold_settings(c, true), "speed_on");
    EXPECT_TRUE(on.passed);
    const RunResult off = run_bundled_with(c.name, hold_settings(c, false), "speed_off");
    EXPECT_FALSE(off.passed);
    EXPECT_TRUE(failed(off, "heading_drift"));
  }
}

// At full stick (linear touchdowns once the stick's ramp is past) the trot yaws 8.1-12.3 deg
// without the hold over seeds 1..20 (the heading bound 5 deg; with it 3.0-4.1).
TEST(YawHoldScenarios, AtFullStickWithoutTheHoldTheTrotYawsAway) {
  const HoldCase c{"speed_trot_full_stick", false};
  const RunResult on = run_bundled_with(c.name, hold_settings(c, true), "full_on");
  EXPECT_TRUE(on.passed);
  const RunResult off = run_bundled_with(c.name, hold_settings(c, false), "full_off");
  EXPECT_FALSE(off.passed);
  EXPECT_TRUE(failed(off, "heading_drift"));
}

// The hold is on by default in the classic trot (`yaw_hold.all_gaits` off): the 60 % trot with
// the controller's defaults (speed_trot_classic_60.yaml, heading bound 4 deg; seeds 1-20 2.3-3.4
// deg, in the loop 2.3-3.1) drifts 3.4-5.4 deg with it off (15 of 20 over the bound; 5.4 at seed 15).
TEST(YawHoldScenarios, ByDefaultTheClassicTrotHoldsItsHeadingAndWithTheHoldOffItYawsAway) {
  const RunResult on = run_bundled_with("speed_trot_classic_60", {}, "default_on", 15);
  EXPECT_TRUE(on.passed);
  const RunResult off = run_bundled_with("speed_trot_classic_60",
                                         hold_settings({"speed_trot_classic_60", false}, false), "default_off", 15);
  EXPECT_FALSE(off.passed);
  EXPECT_TRUE(failed(off, "heading_drift"));
}

// The classic trot's own touchdowns hold its heading at 40 % stick without the hold.
TEST(YawHoldScenarios, WithMatchedTouchdownsTheClassicTrotHoldsItsHeadingWithoutTheHold) {
  const RunResult r = run_bundled_with("yaw_hold_trot_classic", {{"params.yaw_hold.enabled", "false"}}, "matched");
  EXPECT_TRUE(r.passed);
}

}  // namespace
}  // namespace hyperdog::sim
