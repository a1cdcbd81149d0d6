// The bundled suite (scenarios/): every file loads, states what it expects, and the
// expectations test the behaviour they are about: switching a controller feature off makes
// the scenarios that depend on it fail, on the expectation that watches it.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "sim/run/runner.hpp"
#include "tests/common/scenario_variant.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;
using test::failed;
using test::run_bundled_with;

std::vector<std::string> bundled() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(HYPERDOG_SCENARIO_DIR))
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(BundledScenarios, AtLeastFifteenEachLoadsAndExpectsSomething) {
  const std::vector<std::string> files = bundled();
  EXPECT_GE(files.size(), 15u);
  std::set<std::string> names;
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    const Scenario s = load_scenario(f);
    EXPECT_TRUE(names.insert(s.name).second) << "duplicate scenario name " << s.name;
    EXPECT_FALSE(s.description.empty());
    EXPECT_GE(s.expectations.size(), 3u);
    const bool no_fall = std::any_of(s.expectations.begin(), s.expectations.end(),
                                     [](const Expectation& e) { return e.kind_name() == "no_fall"; });
    EXPECT_TRUE(no_fall) << "every bundled scenario checks that the robot does not fall";
  }
}

TEST(BundledScenarios, WithoutTheAttitudeFeedbackTheSlopesFail) {
  const RunResult up = run_bundled_with("slope_10_up", {{"attitude_feedback", "false"}}, "no_levelling");
  EXPECT_FALSE(up.passed);
  EXPECT_TRUE(failed(up, "body_kept_level"));
  // With linear landings (the descending touchdowns off): matched, the descent passes without
  // levelling too.
  const RunResult down = run_bundled_with(
      "slope_20_down", {{"attitude_feedback", "false"}, {"params.gait.descent_matching", "false"}}, "no_levelling");
  EXPECT_FALSE(down.passed);
  // Without levelling the descent fails: the robot pitches over, stalls short of the bottom,
  // or the FR knee stalls under the load, the servo fault monitor takes it for stuck and the
  // robot sits down short of the bottom (which one depends on small differences).
  EXPECT_TRUE(failed(down, "no_fall") || failed(down, "distance") || failed(down, "reached_the_bottom"))
      << "without levelling the descent fails";
}

TEST(BundledScenarios, WithoutTheBodyLeanTheWalkFails) {
  const RunResult r = run_bundled_with("walk_forward", {{"body_lean", "false"}}, "no_lean");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "max_tilt"));
  EXPECT_TRUE(failed(r, "max_stance_slip"));
}

// Touchdown matching: the slip scenarios (their controller section switches it on; the classic
// trot's lands matched at its stride by default, gait.trot_matching) pass with it and their slip
// bounds fail without it (linear swings that land moving forward, stances not tied to the body
// command).
TEST(BundledScenarios, WithoutTouchdownMatchingThePawsSlip) {
  for (const char* name :
       {"slip_short_trot_forward", "slip_trot_backward", "slip_walk_forward", "slip_trot_classic_forward"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_bundled_with(
        name,
        {{"params.gait.touchdown_matching", "false"}, test::kLinearClassicTrot, {"params.gait.walk_matching", "false"}},
        "no_matching");
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(failed(r, "mean_stance_slip"));
  }
}

// Trot balance shift: the two short-swing trot slip scenarios pass with it and their slip
// bounds fail without it (the centre of mass ahead of the stance diagonal tips the body
// toward the swinging front paw, which lands early and is dragged). The classic trot holds
// its own share of the shift while it lands matched (gait.trot_matching_balance_shift), at
// the controller's defaults.
TEST(BundledScenarios, WithoutTheTrotBalanceShiftTheTrotsSlip) {
  for (const char* name : {"slip_short_trot_forward", "slip_trot_backward", "slip_trot_classic_forward"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_bundled_with(
        name, {{"params.gait.trot_balance_shift", "0.0"}, {"params.gait.trot_matching_balance_shift", "0.0"}},
        "no_trot_shift");
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(failed(r, "mean_stance_slip"));
    EXPECT_TRUE(failed(r, "max_stance_slip"));
  }
}

// The matched classic trot's swing cap (gait.trot_matching_swing_height_m, 30 mm): the classic
// trot's slip scenario runs at the controller's defaults and passes; lifting its swings to the
// command's 50 mm fails its slip bounds (the body tips further about the stance diagonal over
// the higher swings, the rear swing paws touch down early and are dragged).
TEST(BundledScenarios, WithoutTheClassicTrotSwingCapThePawsSlip) {
  const RunResult r = run_bundled_with("slip_trot_classic_forward",
                                       {{"params.gait.trot_matching_swing_height_m", "0.0"}}, "no_swing_cap");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "mean_stance_slip"));
  EXPECT_TRUE(failed(r, "max_stance_slip"));
}

// Servo compliance compensation (in the walk by default, gait.walk_compliance): the walk's slip
// scenario passes with it and its mean slip bound fails without it (the legs' deflection under
// load squeezes the stance paws).
TEST(BundledScenarios, WithoutComplianceCompensationTheWalkSlips) {
  const RunResult r = run_bundled_with(
      "slip_walk_forward",
      {{"params.planner.compliance_compensation", "false"}, {"params.gait.walk_compliance", "false"}}, "no_compliance");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "mean_stance_slip"));
}

// Walk lean rate: the walk's slip scenario limits its sideways lean to 0.15 m/s; at the
// default 0.4 m/s (the lean's cosine profile then runs unlimited, up to 0.31 m/s) the paws
// being unloaded slide under the lean's sideways acceleration and its slip bounds fail.
TEST(BundledScenarios, WithTheFastLeanTheWalkSlips) {
  const RunResult r = run_bundled_with("slip_walk_forward", {{"params.gait.walk_lean_rate_mps", "0.4"}}, "fast_lean");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failed(r, "mean_stance_slip"));
  EXPECT_TRUE(failed(r, "max_stance_slip"));
}

TEST(BundledScenarios, WithoutTheVelocityLoopSpeedAndHeadingAreLost) {
  // Full stick, the classic trot, sideways and backward: too slow without the loop; full
  // stick also yaws away (sideways too with the yaw hold off, YawHoldScenarios). The classic
  // trot's two on its linear touchdowns: with its default matched ones at 40 % stick it holds
  // 0.96-0.99 of the command without the loop (seeds 1..20), and the full stick, which starts
  // matched on the stick's ramp and holds its heading with the yaw hold, 0.91-0.92 on 18 of 20
  // seeds (0.80 and 0.64, with 8-9 deg of heading drift, on the other two). The sideways and
  // the backward trot on their linear touchdowns too: with the matched ones of their files the
  // open-loop trot keeps within 10 % of the command.
  for (const char* name :
       {"speed_trot_full_stick", "speed_trot_sideways", "speed_trot_backward", "speed_trot_classic"}) {
    SCOPED_TRACE(name);
    const std::string n = name;
    std::vector<test::ControllerSetting> off = {{"params.velocity.enabled", "false"}};
    if (n == "speed_trot_full_stick" || n == "speed_trot_classic") off.push_back(test::kLinearClassicTrot);
    if (n == "speed_trot_sideways" || n == "speed_trot_backward") off.push_back(test::kLinearShortTrot);
    const RunResult r = run_bundled_with(name, off, "no_velocity_loop");
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(failed(r, "speed_ratio"));
    if (n == "speed_trot_full_stick") {
      EXPECT_TRUE(failed(r, "heading_drift"));
    }
  }
}

TEST(BundledScenarios, WithoutTheServoFaultMonitorTheFaultsGoUnnoticed) {
  for (const char* name :
       {"servo_dead_knee_trot", "servo_dead_hip_trot", "servo_stuck_knee_trot", "servo_weak_knee_trot"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_bundled_with(name, {{"params.faults.enabled", "false"}}, "no_fault_monitor");
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(failed(r, "fault_detected"));
    EXPECT_TRUE(failed(r, "lowered"));
  }
}

TEST(BundledScenarios, WithTheStuckRulesAngleBandAloneTheLoadedDescentsSitDown) {
  // Without the flat-current test the healthy front knee, loaded near stall on the levelled
  // 2 kg descents, is taken for jammed: the robot sits down short of the commanded speed.
  for (const char* name : {"slope_level_10_down_2kg", "slope_level_15_down_2kg"}) {
    SCOPED_TRACE(name);
    // With linear landings (the descending touchdowns off); matched, the knee is not loaded so
    // near stall on 15 deg.
    const RunResult r = run_bundled_with(
        name, {{"params.faults.stuck_flat_current", "false"}, {"params.gait.descent_matching", "false"}},
        "no_flat_current");
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(failed(r, "speed"));
  }
}

}  // namespace
}  // namespace hyperdog::sim
