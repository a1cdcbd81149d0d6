// The controller driving the twin: the bundled trot-forward scenario moves the robot forward
// at the speed step length and cycle time predict, with stance paws that do not slip.

#include <gtest/gtest.h>

#include <filesystem>

#include "sim/run/runner.hpp"

namespace hyperdog::sim {
namespace {

TEST(Trot, ForwardAtThePredictedSpeedWithoutSlip) {
  const Scenario s = load_scenario(HYPERDOG_SCENARIO_DIR "/trot_forward.yaml");
  const LoadedModel m = load_model(s.model_path);
  ScenarioSim sim(s, m);
  double x3 = 0, x8 = 0, predicted = 0;
  for (int k = 1; k <= 8000; ++k) {
    sim.step();
    if (k == 3000) x3 = sim.robot().base_pose().translation().x();
    if (k == 5000) predicted = sim.controller_output()->vx_mps;  // step length / stance time
  }
  x8 = sim.robot().base_pose().translation().x();
  const double speed = (x8 - x3) / 5.0;
  ASSERT_GT(predicted, 0.1);
  EXPECT_NEAR(speed, predicted, 0.3 * predicted) << "measured " << speed << " m/s";
  EXPECT_LT(std::abs(sim.robot().base_pose().translation().y()), 0.15);
}

TEST(Trot, StancePawsDoNotSlip) {
  Scenario s = load_scenario(HYPERDOG_SCENARIO_DIR "/trot_forward.yaml");
  s.controller_params.append(parse_params_text("gait: {touchdown_matching: true}\n", "matching"));
  RunOptions o;
  o.out_dir = (std::filesystem::temp_directory_path() / "hyperdog_trot_test").string();
  const RunResult r = run_scenario(s, load_model(s.model_path), o);
  EXPECT_GT(r.stance_phases, 20u);
  // Per controller stance (touchdown to lift-off), touchdown matching on: 6.7 mm; 24 mm with
  // the default linear swings.
  EXPECT_LT(r.mean_slip_m, 0.010);
  EXPECT_GT(r.displacement_m.x(), 0.5);
}

}  // namespace
}  // namespace hyperdog::sim
