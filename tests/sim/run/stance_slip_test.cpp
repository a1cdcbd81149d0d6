// Stance slip (sim/run/stance_slip.*): the running count, sum and maximum over completed stance
// phases against the list of phases this test keeps itself from the per-step readings, on a
// trot, with the contact force's phases and with the controller's (touchdown to lift-off: fewer,
// whole phases, one per step), and their size independent of the run's length.

#include "sim/run/stance_slip.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <type_traits>
#include <vector>

#include "sim/run/scenario_sim.hpp"

namespace hyperdog::sim {
namespace {

TEST(StanceSlip, StatisticsAreThoseOfEveryCompletedPhase) {
  const Scenario s = load_scenario(HYPERDOG_SCENARIO_DIR "/trot_forward.yaml");
  const LoadedModel m = load_model(s.model_path);
  ScenarioSim sim(s, m);
  StanceSlip slip(sim.model(), sim.feet().links);
  ASSERT_EQ(slip.feet(), 4u);
  EXPECT_EQ(slip.stats().phases, 0u);
  EXPECT_EQ(slip.stats().mean_m(), 0.0);

  // The phases as a list, from the per-step speed and stance: a phase ends on the first step
  // without stance, and its slip is its speeds times dt added up.
  std::vector<double> phases, current(slip.feet(), 0.0);
  std::vector<bool> was(slip.feet(), false);
  for (int k = 0; k < 6000; ++k) {  // into the trot (walking from 1.5 s)
    sim.step();
    slip.update(sim.robot(), s.timestep_s);
    for (size_t i = 0; i < slip.feet(); ++i) {
      if (slip.in_stance(i)) {
        current[i] += slip.speed(i) * s.timestep_s;
      } else {
        EXPECT_EQ(slip.speed(i), 0.0);
        if (was[i]) phases.push_back(current[i]);
        current[i] = 0.0;
      }
      was[i] = slip.in_stance(i);
    }
  }
  ASSERT_GT(phases.size(), 20u);  // the trot lifted every paw several times
  const SlipStats& st = slip.stats();
  EXPECT_EQ(st.phases, phases.size());
  EXPECT_EQ(st.max_m, *std::max_element(phases.begin(), phases.end()));
  EXPECT_DOUBLE_EQ(st.sum_m, std::accumulate(phases.begin(), phases.end(), 0.0));
  EXPECT_DOUBLE_EQ(st.mean_m(), st.sum_m / static_cast<double>(phases.size()));
  EXPECT_GT(st.max_m, 0.0);
  // Phases still open at the end are not counted.
  EXPECT_TRUE(std::any_of(was.begin(), was.end(), [](bool b) { return b; }));
}

TEST(StanceSlip, ControllerPhasesAreOnePerStepAndHoldTheBounces) {
  const Scenario s = load_scenario(HYPERDOG_SCENARIO_DIR "/trot_forward.yaml");
  const LoadedModel m = load_model(s.model_path);
  ScenarioSim sim(s, m);
  ASSERT_TRUE(StanceSlip::controller_phases(sim));
  StanceSlip by_controller(sim), by_force(sim.model(), sim.feet().links);
  ASSERT_EQ(by_controller.phases(), StanceSlip::Phases::kController);
  // Lift-offs of the controller after each foot's first one: the steps.
  std::vector<double> phases, current(by_controller.feet(), 0.0);
  std::vector<bool> was(by_controller.feet(), true), lifted(by_controller.feet(), false);
  for (int k = 0; k < 8000; ++k) {
    sim.step();
    by_controller.update(sim);
    by_force.update(sim.robot(), s.timestep_s);
    for (size_t i = 0; i < by_controller.feet(); ++i) {
      const bool stance = by_controller.in_stance(i);
      EXPECT_EQ(stance, !by_controller.in_swing(i));
      EXPECT_EQ(stance, !sim.controller_output()->in_swing[i]);  // the feet are the legs in order
      if (stance) current[i] += by_controller.travel(i);
      if (!stance && was[i] && lifted[i]) phases.push_back(current[i]);
      if (!stance && was[i]) lifted[i] = true;
      if (!stance) current[i] = 0.0;
      was[i] = stance;
    }
  }
  const SlipStats& st = by_controller.stats();
  ASSERT_GT(phases.size(), 20u);
  EXPECT_EQ(st.phases, phases.size());
  EXPECT_DOUBLE_EQ(st.sum_m, std::accumulate(phases.begin(), phases.end(), 0.0));
  EXPECT_EQ(st.max_m, *std::max_element(phases.begin(), phases.end()));
  // The contact force splits the stances at the bounces: more, shorter phases.
  EXPECT_GT(by_force.stats().phases, st.phases);
  // One gait (the short-swing trot): its statistics are the whole run's.
  const SlipStats& g = by_controller.gait_stats(static_cast<int>(controller::GaitType::kShortTrot));
  EXPECT_EQ(g.phases, st.phases);
  EXPECT_DOUBLE_EQ(g.max_m, st.max_m);
  // Swing clearance: the swings lift the paws.
  ASSERT_TRUE(by_controller.clearance().any());
  EXPECT_GT(by_controller.clearance().samples(), 100u);
}

// The statistics are a few numbers, whatever the number of phases: a run of any length keeps
// the same memory (the vectors are per foot, sized at construction).
static_assert(sizeof(SlipStats) <= sizeof(size_t) + 3 * sizeof(double) + sizeof(int64_t));
static_assert(std::is_trivially_copyable_v<SlipStats>);

}  // namespace
}  // namespace hyperdog::sim
