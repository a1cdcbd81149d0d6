// Per-stance slip and swing clearance on synthetic steps: the paw travel across touchdown
// bounces (sim/expect/stance.hpp), the phase statistics, and the kinds mean_stance_slip,
// max_stance_slip and min_swing_clearance fed hand-made observations (a stance of the
// controller split by bounces is one phase; phases cut by the window are not steps; a
// dragging swing fails; the first and last edge_s of a swing are left out).

#include "sim/expect/stance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/expect/kind.hpp"
#include "sim/expect/kinds.hpp"
#include "sim/scenario/expectation_yaml.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kDt = 0.001;

TEST(PawTravel, OneStanceSplitByBouncesIsOneTravelWithTheGaps) {
  PawTravel p;
  double sum = 0.0;
  // Late paw: in stance but not yet on the ground, then on it at x = 0.
  sum += p.step(true, false, -0.01, 0.0, 0.0, kDt);
  EXPECT_EQ(sum, 0.0);  // in the air before the first contact: no travel
  // Five bounces: 10 steps of contact sliding at 0.1 m/s, then 5 steps in the air moving 2 mm.
  double x = 0.0;
  for (int b = 0; b < 5; ++b) {
    for (int k = 0; k < 10; ++k) sum += p.step(true, true, x, 0.0, 0.1, kDt);
    x += 0.002;
    for (int k = 0; k < 5; ++k) sum += p.step(true, false, x, 0.0, 0.0, kDt);
  }
  sum += p.step(true, true, x, 0.0, 0.0, kDt);  // lands again where it came down
  // 5 x 10 ms x 0.1 m/s sliding = 5 mm, plus five 2 mm gaps.
  EXPECT_NEAR(sum, 0.005 + 5 * 0.002, 1e-12);
  // Lift-off: out of stance nothing counts, and the next stance starts afresh.
  EXPECT_EQ(p.step(false, false, x + 0.05, 0.0, 0.0, kDt), 0.0);
  EXPECT_EQ(p.step(true, true, x + 0.1, 0.0, 0.0, kDt), 0.0);  // no gap from the last stance
}

TEST(StanceAccumulator, PhasesEndOnTheFirstSampleOutOfStance) {
  StanceAccumulator a(2, false);
  // Foot 0 starts in stance: that phase is cut and not counted; then two whole phases.
  for (int k = 0; k < 5; ++k) a.offer(0, true, 0.001, k * kDt);
  EXPECT_LT(a.offer(0, false, 0.0, 0.005), 0.0);
  for (int k = 0; k < 4; ++k) a.offer(0, true, 0.001, k * kDt);
  EXPECT_NEAR(a.offer(0, false, 0.0, 0.1), 0.004, 1e-12);
  a.offer(1, false, 0.0, 0.0);  // foot 1 starts in swing: its first stance counts
  for (int k = 0; k < 2; ++k) a.offer(1, true, 0.003, k * kDt);
  EXPECT_NEAR(a.offer(1, false, 0.0, 0.2), 0.006, 1e-12);
  EXPECT_EQ(a.stats().phases, 2u);
  EXPECT_NEAR(a.stats().mean_m(), 0.005, 1e-12);
  EXPECT_NEAR(a.stats().max_m, 0.006, 1e-12);
  EXPECT_EQ(a.stats().max_foot, 1);
  StanceAccumulator b(1, true);  // the hold drives: the first phase counts
  b.offer(0, true, 0.002, 0.0);
  b.offer(0, false, 0.0, 0.001);
  EXPECT_EQ(b.stats().phases, 1u);
}

TEST(SwingClearance, LeavesOutEachSwingsEdgesAndSeesADraggingPaw) {
  SwingClearance c(1, 3);
  // A swing of 10 samples: heights 0 at both ends (lift-off, touchdown), 0.02..0.05 between.
  const double h[10] = {0.0, 0.001, 0.002, 0.03, 0.05, 0.04, 0.02, 0.002, 0.001, 0.0};
  for (int k = 0; k < 10; ++k) c.offer(0, true, h[k], k * kDt);
  c.offer(0, false, 0.0, 0.010);
  ASSERT_TRUE(c.any());
  EXPECT_EQ(c.samples(), 4u);  // samples 3..6
  EXPECT_DOUBLE_EQ(c.min_m(), 0.02);
  EXPECT_DOUBLE_EQ(c.t_s(), 6 * kDt);
  // A swing too short for its edges gives nothing; a dragging one (0 in the middle) shows.
  SwingClearance s(1, 3);
  for (int k = 0; k < 6; ++k) s.offer(0, true, 0.05, k * kDt);
  s.offer(0, false, 0.0, 0.0);
  EXPECT_FALSE(s.any());
  for (int k = 0; k < 12; ++k) s.offer(0, true, k == 6 ? 0.0005 : 0.03, k * kDt);
  EXPECT_DOUBLE_EQ(s.min_m(), 0.0005);
}

// A kind's monitor over a synthetic run of two feet, from a scenario's expect list.
struct Synthetic {
  Scenario s;
  RunSetup run;
  std::vector<std::unique_ptr<ExpectationMonitor>> monitors;
  std::vector<uint8_t> stance, swing;
  std::vector<double> travel, height, speed;
  int64_t step = 0;

  explicit Synthetic(const std::string& list, bool controller_phases = true) {
    s.path = "synthetic.yaml";
    s.duration_s = 10.0;
    s.drive = Drive::kController;
    YamlMap top(YAML::Load("expect:\n" + list), "synthetic.yaml", "");
    read_expectations(top, s);
    top.finish();
    run.scenario_path = s.path;
    run.dt_s = kDt;
    run.duration_s = s.duration_s;
    run.controller = run.twin = true;
    run.controller_phases = controller_phases;
    run.feet = {"FR_paw_link", "FL_paw_link"};
    ObservationNeeds needs;
    for (const Expectation& e : s.expectations) monitors.push_back(e.kind->start(e, run, needs));
    stance.assign(2, 1);
    swing.assign(2, 0);
    travel.assign(2, 0.0);
    height.assign(2, 0.0);
    speed.assign(2, 0.0);
  }
  // One step: foot 0 as given, foot 1 always in swing at 0.03 m.
  void observe(bool stance0, double travel0, double height0 = 0.0) {
    ++step;
    stance = {static_cast<uint8_t>(stance0), 0};
    swing = {static_cast<uint8_t>(!stance0), 1};
    travel = {stance0 ? travel0 : 0.0, 0.0};
    height = {height0, 0.03};
    Observation o;
    o.step = step;
    o.t_s = static_cast<double>(step) * kDt;
    o.in_stance = stance;
    o.in_swing = swing;
    o.slip_travel_m = travel;
    o.slip_speed_mps = speed;
    o.paw_height_m = height;
    for (auto& m : monitors) m->observe(o);
  }
  ExpectationResult result(size_t i) const { return monitors[i]->result(); }
};

TEST(StanceSlipKinds, AStanceWithBouncesIsOnePhaseForTheMeanAndTheMax) {
  Synthetic r("  - mean_stance_slip: {max_m: 0.003}\n  - max_stance_slip: {max_m: 0.008}\n");
  // The first stance, under way at the start, is cut: 1 mm.
  for (int k = 0; k < 100; ++k) r.observe(true, 0.00001);
  // Three whole stances of 200 steps, each 4 mm of travel in bursts (the bounces are inside
  // the controller's stance: in_stance stays 1), then a swing of 100 steps.
  for (int st = 0; st < 3; ++st) {
    for (int k = 0; k < 100; ++k) r.observe(false, 0.0, 0.03);
    for (int k = 0; k < 200; ++k) r.observe(true, (k % 40) < 10 ? 0.0001 : 0.0);
  }
  for (int k = 0; k < 100; ++k) r.observe(false, 0.0, 0.03);
  // A stance cut by the end of the run (window): 6 mm so far, not a step for the mean.
  for (int k = 0; k < 60; ++k) r.observe(true, 0.0001);
  const ExpectationResult mean = r.result(0), max = r.result(1);
  EXPECT_NEAR(mean.value, 0.005, 1e-9);  // 5 bursts x 10 steps x 0.1 mm = 5 mm per stance
  EXPECT_FALSE(mean.passed) << mean.reason;
  EXPECT_NE(mean.reason.find("over 3 stance phases"), std::string::npos) << mean.reason;
  EXPECT_NEAR(max.value, 0.006, 1e-9);  // the cut one is the largest so far
  EXPECT_TRUE(max.passed) << max.reason;
}

TEST(StanceSlipKinds, MeanWithoutAWholeStanceFails) {
  Synthetic r("  - mean_stance_slip: {max_m: 0.003}\n");
  for (int k = 0; k < 500; ++k) r.observe(true, 0.0);  // standing all along
  const ExpectationResult res = r.result(0);
  EXPECT_FALSE(res.passed);
  EXPECT_TRUE(std::isnan(res.value));
  EXPECT_NE(res.reason.find("no whole stance phase"), std::string::npos) << res.reason;
}

TEST(StanceSlipKinds, MinSwingClearanceLeavesOutTheEdgesAndFailsADraggingPaw) {
  // Foot 1 swings at 0.03 m all along; foot 0 swings 100 steps at a time at `h`, 0 at the ends.
  Synthetic ok("  - min_swing_clearance: {min_m: 0.01, edge_s: 0.02}\n");
  Synthetic drag("  - min_swing_clearance: {min_m: 0.01, edge_s: 0.02}\n");
  for (int st = 0; st < 3; ++st) {
    for (int k = 0; k < 100; ++k) {
      const bool edge = k < 10 || k >= 90;  // inside the 20 ms edges
      ok.observe(false, 0.0, edge ? 0.0 : 0.02);
      drag.observe(false, 0.0, edge ? 0.0 : (k == 50 ? 0.001 : 0.02));
    }
    for (int k = 0; k < 50; ++k) {
      ok.observe(true, 0.0);
      drag.observe(true, 0.0);
    }
  }
  const ExpectationResult a = ok.result(0), b = drag.result(0);
  EXPECT_TRUE(a.passed) << a.reason;
  EXPECT_NEAR(a.value, 0.02, 1e-12);
  EXPECT_FALSE(b.passed) << b.reason;
  EXPECT_NEAR(b.value, 0.001, 1e-12);
  EXPECT_NE(b.reason.find("FR_paw_link"), std::string::npos) << b.reason;
}

TEST(StanceSlipKinds, MinSwingClearanceNeedsTheControllersPhases) {
  EXPECT_THROW(Synthetic("  - min_swing_clearance: {min_m: 0.01}\n", false), ScenarioError);
}

}  // namespace
}  // namespace hyperdog::sim
