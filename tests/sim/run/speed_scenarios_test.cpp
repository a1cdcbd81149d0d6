// The bundled speed scenarios: on friction 0.5 (scenarios/speed_trot_*_mu05.yaml) the
// velocity loop switched off (`velocity.enabled: false`) does not hold the speed, on friction
// 1.0 the heading loop's gains at zero do not hold the heading, at full stick the raw
// command as the speed reference winds the stride up, and after trotting in place the full
// stick trot slows without the roll foot placement; trotting in place holds the body only
// when switched on; the levelled 20 deg climbs reach their speed only with the loop and
// without the slope yield uphill.

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/run/runner.hpp"
#include "tests/common/scenario_variant.hpp"

namespace hyperdog::sim {
namespace {

using test::run_bundled_with;

TEST(SpeedScenarios, WithTheLoopOnTheyPass) {
  for (const char* name : {"speed_trot_backward_mu05", "speed_trot_classic_mu05"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_bundled_with(name, {{"params.velocity.enabled", "true"}}, "on");
    EXPECT_TRUE(r.passed);
  }
}

// The trots on their linear touchdowns: with its default matched ones the classic trot holds
// its speed on friction 0.5 without the loop, and so does the short-swing trot with its own.
TEST(SpeedScenarios, WithoutTheVelocityLoopTheSpeedIsLost) {
  for (const char* name : {"speed_trot_backward_mu05", "speed_trot_classic_mu05"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_bundled_with(
        name, {{"params.velocity.enabled", "false"}, test::kLinearClassicTrot, test::kLinearShortTrot}, "off");
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(test::failed(r, "speed_ratio"));
  }
}

// Short-swing-trot touchdowns (on in the short-swing speed files): on their linear touchdowns
// the backward trots lose their heading (4.3 deg at seed 12 against a 4 deg bound, 8.0 deg on
// friction 0.5 against 5) and the sideways trot its speed (0.89 of the command: its slipping
// paws read as the body's motion in the leg odometry).
TEST(SpeedScenarios, WithoutShortSwingTrotMatchingTheShortTrotsLoseHeadingOrSpeed) {
  const std::pair<const char*, const char*> cases[] = {{"speed_trot_backward", "heading_drift"},
                                                       {"speed_trot_backward_mu05", "heading_drift"},
                                                       {"speed_trot_sideways", "speed_ratio"}};
  for (const auto& [name, metric] : cases) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(run_bundled_with(name, {}, "on").passed);
    const RunResult r = run_bundled_with(name, {test::kLinearShortTrot}, "off");
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(test::failed(r, metric));
  }
}

// On friction 1.0 the diagonal pairs yaw the body: with the heading gains at 0 (and the yaw
// hold, on in these files, off) the classic, the backward and the sideways trot lose their
// heading (31, 29 and 64 deg at their seeds; the trots on their linear touchdowns: the classic
// trot with its default matched ones and the short-swing trots with theirs, on in their files,
// hold their heading by themselves).
TEST(SpeedScenarios, WithoutTheHeadingGainsTheTrotsYawAway) {
  for (const char* name : {"speed_trot_classic", "speed_trot_backward", "speed_trot_sideways"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_bundled_with(name,
                                         {{"params.velocity.enabled", "true"},
                                          {"params.yaw_hold.enabled", "false"},
                                          {"params.velocity.heading_kp_per_stride", "0"},
                                          {"params.velocity.heading_ki_per_stride2", "0"},
                                          test::kLinearClassicTrot,
                                          test::kLinearShortTrot},
                                         "no_heading");
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(test::failed(r, "heading_drift"));
  }
}

// At full stick the stick ramps from 0 to 0.625 m/s in 0.5 s. Against the raw command the
// odometry's lag reads as "too slow", the trim winds the stride up to its reach bound and on
// some seeds the trot never recovers (seed 18: speed ratio 0.64); the filtered reference
// (`velocity.speed_ref_filtered`, on in scenarios/speed_trot_full_stick.yaml) does not wind up.
// On the classic trot's linear touchdowns (with its default ones the ramp starts matched) and
// with the yaw hold off: with the hold on, as in the file, the raw reference does not wind the
// trot into the slow mode either (seeds 1-20, in-process and in the loop), and without it the
// heading fails the file's 5 deg, so only the speed is compared.
TEST(SpeedScenarios, AtFullStickWithoutTheFilteredReferenceTheRampWindsTheStrideUp) {
  const test::ControllerSetting no_hold{"params.yaw_hold.enabled", "false"};
  const RunResult on = run_bundled_with(
      "speed_trot_full_stick", {{"params.velocity.speed_ref_filtered", "true"}, test::kLinearClassicTrot, no_hold},
      "ref_filtered", 18);
  EXPECT_FALSE(test::failed(on, "speed_ratio"));
  const RunResult off = run_bundled_with(
      "speed_trot_full_stick", {{"params.velocity.speed_ref_filtered", "false"}, test::kLinearClassicTrot, no_hold},
      "ref_raw", 18);
  EXPECT_TRUE(test::failed(off, "speed_ratio"));
}

// The full-stick trot started after 2.5 s of trotting in place
// (scenarios/speed_trot_full_stick_late.yaml): with the roll foot placement (`placement.enabled`,
// on in the file) it keeps its speed; without it the diagonal pairs rock into the slow mode at
// the file's seed (the body rolls 15-20 deg, a swing paw on the low side stays on the ground).
// On the classic trot's linear touchdowns (with its default ones the trot in place and the
// stick's ramp run matched) and with the yaw hold off (on in the file, it keeps the trot out of
// the slow mode too, YawHoldScenarios): the speed is the placement's alone; the heading, 5 deg in
// the file, needs the hold.
TEST(SpeedScenarios, AtFullStickAfterTrottingInPlaceWithoutTheRollPlacementTheTrotSlows) {
  const test::ControllerSetting no_hold{"params.yaw_hold.enabled", "false"};
  const RunResult on = run_bundled_with(
      "speed_trot_full_stick_late", {{"params.placement.enabled", "true"}, test::kLinearClassicTrot, no_hold}, "on");
  EXPECT_FALSE(test::failed(on, "speed_ratio"));
  EXPECT_FALSE(test::failed(on, "no_fall"));
  const RunResult off = run_bundled_with(
      "speed_trot_full_stick_late", {{"params.placement.enabled", "false"}, test::kLinearClassicTrot, no_hold}, "off");
  EXPECT_FALSE(off.passed);
  EXPECT_TRUE(test::failed(off, "speed_ratio"));
}

// Trotting in place (scenarios/trot_in_place_no_creep.yaml): with touchdown matching the
// body stays within 3 cm over 6 s; with the linear touchdowns the paws slide forward while
// lightly loaded after each touchdown and the body creeps (0.17 m over the same 6 s).
TEST(SpeedScenarios, InPlaceWithoutTouchdownMatchingTheBodyCreeps) {
  const RunResult on = run_bundled_with("trot_in_place_no_creep", {{"params.gait.touchdown_matching", "true"}}, "on");
  EXPECT_TRUE(on.passed);
  const RunResult off =
      run_bundled_with("trot_in_place_no_creep", {{"params.gait.touchdown_matching", "false"}}, "off");
  EXPECT_FALSE(off.passed);
  EXPECT_TRUE(test::failed(off, "creep"));
}

// The classic trot in place (scenarios/speed_trot_classic_in_place.yaml), with the velocity loop
// on (the file) and off: trotting in place (`gait.rest_touchdowns`, the slow settle and the
// whole balance shift) holds the body within 2 cm over 6 s (at the file's seed 1.2 and 0.3 cm).
// Without it the classic trot lands on its own matched touchdowns with 0.75 of the shift and
// the landings' kicks move the body 2.5 and 2.9 cm (seeds 1..20, loop on: 0.6-4.2 cm).
TEST(SpeedScenarios, InPlaceWithoutTrottingInPlaceTheClassicTrotCreeps) {
  for (const char* loop : {"true", "false"}) {
    SCOPED_TRACE(std::string("velocity loop ") + loop);
    const std::string tag = std::string("loop_") + loop;
    const RunResult on =
        run_bundled_with("speed_trot_classic_in_place",
                         {{"params.velocity.enabled", loop}, {"params.gait.rest_touchdowns", "true"}}, tag + "_on");
    EXPECT_TRUE(on.passed);
    const RunResult off =
        run_bundled_with("speed_trot_classic_in_place",
                         {{"params.velocity.enabled", loop}, {"params.gait.rest_touchdowns", "false"}}, tag + "_off");
    EXPECT_FALSE(off.passed);
    EXPECT_TRUE(test::failed(off, "creep"));
  }
}

// The classic trot at 60 % stick with the controller's defaults (scenarios/speed_trot_classic_60.yaml):
// its touchdowns matched (gait.trot_matching) it makes 1.03-1.04 of the command over seeds 1..20.
// With linear touchdowns it sways over, slows (0.63-0.88, below 0.85 on 19 of the 20) and yaws
// (2.5-6.2 deg with the yaw hold, over the 4 deg bound on 15).
TEST(SpeedScenarios, TheClassicTrotAt60PercentHoldsItsSpeedAndHeadingOnlyWithMatchedTouchdowns) {
  const RunResult on = run_bundled_with("speed_trot_classic_60", {{"params.gait.trot_matching", "true"}}, "on");
  EXPECT_TRUE(on.passed);
  const RunResult off = run_bundled_with("speed_trot_classic_60", {{"params.gait.trot_matching", "false"}}, "off");
  EXPECT_FALSE(off.passed);
  EXPECT_TRUE(test::failed(off, "speed_ratio"));
  EXPECT_TRUE(test::failed(off, "heading_drift"));
}

// The stick centred while the short-swing trot runs forward (scenarios/trot_to_rest.yaml):
// trotting in place takes over with swings in the air, which land as they began, and holds the
// body within 2 cm over 4 s. Without it the linear trot in place creeps 8-12 cm.
TEST(SpeedScenarios, TrotToRestHoldsTheBodyOnlyWithTrottingInPlace) {
  const RunResult on = run_bundled_with("trot_to_rest", {{"params.gait.rest_touchdowns", "true"}}, "on");
  EXPECT_TRUE(on.passed);
  const RunResult off = run_bundled_with("trot_to_rest", {{"params.gait.rest_touchdowns", "false"}}, "off");
  EXPECT_FALSE(off.passed);
  EXPECT_TRUE(test::failed(off, "creep"));
}

// The velocity loop in the walk (`velocity.walk_speed`, off by default): the walk renews its
// stride one leg at a time over its 2.5 s cycle and leans by design; a loop trimming it
// chases the lean with sideways strides and swings the fore-aft stride between 0 and its
// bound, and the stance paws slide (94 mm at walk_forward's seed, bound 45 mm).
TEST(SpeedScenarios, InTheWalkTheSpeedLoopChasesTheLeanAndThePawsSlide) {
  const RunResult trots_only = run_bundled_with("walk_forward",
                                                {{"params.velocity.enabled", "true"},
                                                 {"params.velocity.speed_ref_filtered", "true"},
                                                 {"params.velocity.walk_speed", "false"}},
                                                "trots_only");
  EXPECT_TRUE(trots_only.passed);
  const RunResult walk = run_bundled_with("walk_forward",
                                          {{"params.velocity.enabled", "true"},
                                           {"params.velocity.speed_ref_filtered", "true"},
                                           {"params.velocity.walk_speed", "true"}},
                                          "walk_speed");
  EXPECT_FALSE(walk.passed);
  EXPECT_TRUE(test::failed(walk, "max_stance_slip"));
}

// The stride yields to the levelling at the legs' reach (`velocity.yield_reach`): up the
// levelled 20 deg ramp with 2 kg the loop, reading slow where the ramp begins, would lengthen
// the stride, the reach-aware levelling is then cut and the body pitches with the slope
// (-22.5 deg at the file's seed, bound -20; yielding: -14). The slope yield (on the ramp
// itself) is switched off in that variant too (`velocity.slope_yield_rad` 1.57).
TEST(SpeedScenarios, OnALevelledClimbWithoutTheReachYieldTheBodyPitchesWithTheSlope) {
  const RunResult yield = run_bundled_with("slope_level_20_up_2kg",
                                           {{"params.velocity.enabled", "true"},
                                            {"params.velocity.speed_ref_filtered", "true"},
                                            {"params.velocity.yield_reach", "true"}},
                                           "yield");
  EXPECT_TRUE(yield.passed);
  const RunResult no_yield = run_bundled_with("slope_level_20_up_2kg",
                                              {{"params.velocity.enabled", "true"},
                                               {"params.velocity.speed_ref_filtered", "true"},
                                               {"params.velocity.yield_reach", "false"},
                                               {"params.velocity.slope_yield_rad", "1.57"}},
                                              "no_yield");
  EXPECT_FALSE(no_yield.passed);
  EXPECT_TRUE(test::failed(no_yield, "levelled_min"));
}

// The levelled 20 deg climbs (scenarios/slope_level_20_up[_2kg].yaml) reach 80 % of the command
// with the loop trimming the stride over the stick's where the ramp slows the body, yielding to
// the levelling's reach and not to the slope (`velocity.slope_yield_up` off in the files).
// Seeds 1-20: 0.82-0.87 and 0.83-0.91 of the command; with the slope yield uphill 0.71-0.83
// (19 of 20 below 0.8 without the payload), without the loop 0.70-0.83 and 0.75-0.80.
TEST(SpeedScenarios, OnTheLevelledSteepClimbsTheLoopReachesTheSpeedWithoutTheSlopeYieldUphill) {
  struct Case {
    const char* name;
    test::ControllerSetting off;  // the change that makes the climb slow
    std::optional<uint64_t> seed;
  };
  for (const Case& c : {Case{"slope_level_20_up", {"params.velocity.slope_yield_up", "true"}, 6},
                        Case{"slope_level_20_up", {"params.velocity.enabled", "false"}, 13},
                        Case{"slope_level_20_up_2kg", {"params.velocity.enabled", "false"}, std::nullopt}}) {
    SCOPED_TRACE(std::string(c.name) + " " + c.off.first);
    EXPECT_TRUE(run_bundled_with(c.name, {}, "climb_on", c.seed).passed);
    const RunResult off = run_bundled_with(c.name, {c.off}, "climb_off", c.seed);
    EXPECT_FALSE(off.passed);
    EXPECT_TRUE(test::failed(off, "speed"));
  }
}

// On ground sloped more than `velocity.slope_yield_rad` (4 deg) the trimmed stride is at most
// the stick's. With the loop on and that yield off (1.57 rad) the loop, reading slow on the
// ramp, lengthens the stride: down 20 deg the paws slide downhill (tilt 10.23 deg, bound 10),
// up 10 deg the body pitches at the ramp's foot (-5.27 deg, bound -5). Both with linear landings
// (`gait.descent_matching: false`, `gait.climb_ease: 0`): the descending touchdowns and the
// climbing swings keep these two within their bounds without the yield too.
TEST(SpeedScenarios, OnTheSlopesWithoutTheSlopeYieldTheLoopTiltsTheBody) {
  const std::pair<const char*, const char*> cases[] = {{"slope_20_down", "max_tilt"},
                                                       {"slope_10_up", "body_kept_level"}};
  for (const auto& [name, expectation] : cases) {
    SCOPED_TRACE(name);
    const RunResult yield = run_bundled_with(name,
                                             {{"params.velocity.enabled", "true"},
                                              {"params.velocity.speed_ref_filtered", "true"},
                                              {"params.gait.descent_matching", "false"},
                                              {"params.gait.climb_ease", "0"}},
                                             "slope_yield");
    EXPECT_TRUE(yield.passed);
    const RunResult no_yield = run_bundled_with(name,
                                                {{"params.velocity.enabled", "true"},
                                                 {"params.velocity.speed_ref_filtered", "true"},
                                                 {"params.gait.descent_matching", "false"},
                                                 {"params.gait.climb_ease", "0"},
                                                 {"params.velocity.slope_yield_rad", "1.57"}},
                                                "no_slope_yield");
    EXPECT_FALSE(no_yield.passed);
    EXPECT_TRUE(test::failed(no_yield, expectation));
  }
}

// The lowered failsafe pose levels against the tilt low-passed (`failsafe.level_tilt_tau_s`,
// 0.5 s). With the loop on the dead-hip trot's strides are longer when the fault stops it, the
// lowered stance's height search is at the legs' reach and, fed the raw IMU (tau 0), the
// rocking body moves its own height and never comes to rest.
TEST(SpeedScenarios, WithTheLoopOnTheFaultedTrotStopsOnlyWithTheFilteredLoweredTilt) {
  const RunResult filtered = run_bundled_with(
      "servo_dead_hip_trot", {{"params.velocity.enabled", "true"}, {"params.velocity.speed_ref_filtered", "true"}},
      "tilt_filtered");
  EXPECT_TRUE(filtered.passed);
  const RunResult raw = run_bundled_with("servo_dead_hip_trot",
                                         {{"params.velocity.enabled", "true"},
                                          {"params.velocity.speed_ref_filtered", "true"},
                                          {"params.failsafe.level_tilt_tau_s", "0"}},
                                         "tilt_raw");
  EXPECT_FALSE(raw.passed);
  EXPECT_TRUE(test::failed(raw, "stopped"));
}

}  // namespace
}  // namespace hyperdog::sim
