// A whole physics step of a trotting scenario allocates nothing once the first simulated
// second is over: the twin (servo models, paws, battery, sensors), the in-process controller,
// Bullet's contacts, and the per-step work of the runner's loop (stance slip, expectations).

#include <gtest/gtest.h>

#include <cstdint>

#include "sim/run/divergence.hpp"
#include "sim/run/expectations.hpp"
#include "sim/run/scenario_sim.hpp"
#include "sim/run/stance_slip.hpp"
#include "tests/common/alloc_guard.hpp"

namespace hyperdog::sim {
namespace {

constexpr int64_t kWarmupSteps = 1000;  // the first simulated second: Bullet's pools fill

// trot_forward.yaml: Start at 0.5 s, the trot chosen at 1 s, walking from 1.5 s, the stick
// ramped from 2 s, the stop at 8 to 9.5 s; every step after the first second is guarded.
TEST(ScenarioSimAlloc, TrotStepAllocatesNothingAfterTheFirstSecond) {
  const Scenario s = load_scenario(HYPERDOG_SCENARIO_DIR "/trot_forward.yaml");
  const LoadedModel m = load_model(s.model_path);
  ScenarioSim sim(s, m);
  ASSERT_NE(sim.twin(), nullptr);
  ASSERT_NE(sim.controller_output(), nullptr);
  const auto total = static_cast<int64_t>(s.duration_s / s.timestep_s + 0.5);
  for (int64_t k = 0; k < kWarmupSteps; ++k) sim.step();
  bool walked = false;
  {
    hyperdog::test::LimitMalloc guard;
    for (int64_t k = kWarmupSteps; k < total; ++k) {
      sim.step();
      walked = walked || sim.controller_output()->walking;
    }
  }
  EXPECT_TRUE(walked);  // the guarded steps include the trot
  EXPECT_EQ(sim.steps(), total);
}

// Flat-ground scenarios that reach joint limits for the first time after the first second
// (poses, a give-hand, a failsafe sit-down) or walk: no step allocates either.
class FlatScenarioAlloc : public ::testing::TestWithParam<const char*> {};

TEST_P(FlatScenarioAlloc, StepsAllocateNothingAfterTheFirstSecond) {
  const Scenario s = load_scenario(std::string(HYPERDOG_SCENARIO_DIR "/") + GetParam() + ".yaml");
  const LoadedModel m = load_model(s.model_path);
  ScenarioSim sim(s, m);
  const auto total = static_cast<int64_t>(s.duration_s / s.timestep_s + 0.5);
  for (int64_t k = 0; k < kWarmupSteps; ++k) sim.step();
  hyperdog::test::LimitMalloc guard;
  for (int64_t k = kWarmupSteps; k < total; ++k) sim.step();
}

INSTANTIATE_TEST_SUITE_P(Scenarios, FlatScenarioAlloc,
                         ::testing::Values("stand_hold", "height_sweep", "attitude_sweep", "give_hand",
                                           "link_loss_failsafe", "walk_forward", "trot_turn_on_spot", "push_trotting",
                                           "payload_trot_2kg", "start_stop"));

// The runner's loop (sim/run/runner.cpp): step, divergence check, stance slip, expectations, with a link loss
// and ten expectations of every kind the run can measure.
TEST(ScenarioSimAlloc, RunnerLoopWithSlipAndExpectationsAllocatesNothing) {
  const Scenario s = parse_scenario(std::string("model: ") + HYPERDOG_MODEL +
                                        "\n"
                                        "duration_s: 5.5\n"
                                        "initial: {drop_m: 0.002}\n"
                                        "gamepad:\n"
                                        "  events:\n"
                                        "    - {t: 0.5, tap: start}\n"
                                        "    - {t: 1.0, tap: y}\n"
                                        "    - {t: 1.5, tap: back}\n"
                                        "    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}\n"
                                        "  link_loss:\n"
                                        "    - {from_s: 4.0, to_s: 5.5}\n"
                                        "expect:\n"
                                        "  - no_fall: {}\n"
                                        "  - distance: {min_m: 0.1, direction_deg: 0, from_s: 2}\n"
                                        "  - heading_change: {min_deg: -30, max_deg: 30}\n"
                                        "  - height: {min_m: 0.15, max_m: 0.35}\n"
                                        "  - max_tilt: {max_deg: 10}\n"
                                        "  - max_stance_slip: {max_m: 0.02}\n"
                                        "  - max_tracking_error: {max_deg: 20}\n"
                                        "  - max_servo_current: {max_A: 5}\n"
                                        "  - event: {event: stopped, within_s: 1.2, after: link_loss}\n"
                                        "  - signal: {signal: roll_deg, stat: max, max: 10}\n",
                                    "loop.yaml");
  const LoadedModel m = load_model(s.model_path);
  ScenarioSim sim(s, m);
  const auto total = static_cast<int64_t>(s.duration_s / s.timestep_s + 0.5);
  StanceSlip slip(sim.model(), sim.feet().links);
  ExpectationTracker expectations(s, sim);
  DivergenceChecker divergence(sim.model(), m.twin ? &*m.twin : nullptr, sim.feet().links);
  bool finite = true;
  const auto loop_step = [&] {
    sim.step();
    finite = divergence.check(sim) && finite;
    slip.update(sim.robot(), s.timestep_s);
    expectations.update(sim, slip);
  };
  for (int64_t k = 0; k < kWarmupSteps; ++k) loop_step();
  const size_t phases_before = slip.stats().phases;
  {
    hyperdog::test::LimitMalloc guard;
    for (int64_t k = kWarmupSteps; k < total; ++k) loop_step();
  }
  EXPECT_GT(slip.stats().phases, phases_before + 10);  // stance phases ended under the guard
  EXPECT_EQ(expectations.results().size(), 10u);
  EXPECT_TRUE(finite);  // every guarded step was checked in full
}

}  // namespace
}  // namespace hyperdog::sim
