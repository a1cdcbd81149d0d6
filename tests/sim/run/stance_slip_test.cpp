// Stance slip (sim/run/stance_slip.*): the running count, sum and maximum over completed stance
// phases against the list of phases this test keeps itself from the per-step readings, on a
// trot, and their size independent of the run's length.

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

// The statistics are three numbers, whatever the number of phases: a run of any length keeps
// the same memory (the vectors are per foot, sized at construction).
static_assert(sizeof(SlipStats) == sizeof(size_t) + 2 * sizeof(double));
static_assert(std::is_trivially_copyable_v<SlipStats>);

}  // namespace
}  // namespace hyperdog::sim
