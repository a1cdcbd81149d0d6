// ScenarioSim with an external controller: ticked once per controller period with the
// scripted gamepad, its pulses reach the servos at the PWM frames (after its phase), its
// output is the run's controller output, and the controller drive is required.

#include "sim/run/external_controller.hpp"

#include <gtest/gtest.h>

#include "sim/run/scenario_sim.hpp"

namespace hyperdog::sim {
namespace {

// Counts its ticks and commands a fixed pulse on every channel.
class FixedPulses final : public ExternalController {
 public:
  explicit FixedPulses(int* ticks) : ticks_(ticks) { output_.walking = true; }
  void tick(uint64_t time_us, bool gamepad_message, const controller::Gamepad&, const HyperdogTwin&,
            const Robot&) override {
    EXPECT_EQ(time_us, static_cast<uint64_t>(*ticks_) * 1000u);  // 1 kHz control, 1 ms steps
    messages_ += gamepad_message;
    ++*ticks_;
  }
  std::array<float, kNumServos> pulses() const override {
    std::array<float, kNumServos> p;
    p.fill(1600.0f);
    return p;
  }
  const controller::ControllerOutput& output() const override { return output_; }
  int pwm_phase_ticks() const override { return 2; }
  ProtectionStatus protection() const override { return {}; }

 private:
  int* ticks_;
  int messages_ = 0;
  controller::ControllerOutput output_;
};

TEST(ExternalController, DrivesTheTwinInPlaceOfTheInProcessController) {
  const Scenario s = load_scenario(HYPERDOG_SCENARIO_DIR "/trot_forward.yaml");
  int ticks = 0;
  ScenarioSim sim(s, load_model(s.model_path),
                  [&](const controller::ControllerParams&, const TwinParams&) -> std::unique_ptr<ExternalController> {
                    return std::make_unique<FixedPulses>(&ticks);
                  });
  ASSERT_NE(sim.external_controller(), nullptr);
  EXPECT_EQ(sim.rates().pwm_phase_steps, 2 * sim.rates().control_steps);
  ASSERT_NE(sim.controller_output(), nullptr);
  EXPECT_TRUE(sim.controller_output()->walking);  // the external controller's output, not controller::step's
  // No pulse before the first frame (step 2), the external one from then on.
  sim.step();
  sim.step();
  EXPECT_EQ(sim.twin()->readout().pulse_us[0], 0.0);
  sim.step();
  // Within half a PCA9685 count (20 ms / 4096 = 4.9 us) of the commanded pulse.
  for (int c = 0; c < kNumServos; ++c) EXPECT_NEAR(sim.twin()->readout().pulse_us[c], 1600.0, 2.45) << c;
  for (int k = 3; k < 100; ++k) sim.step();
  EXPECT_EQ(ticks, 100);
}

TEST(ExternalController, NeedsTheControllerDrive) {
  const Scenario s = load_scenario(HYPERDOG_SCENARIO_DIR "/stand_hold.yaml");
  ASSERT_NE(s.drive, Drive::kController);
  int ticks = 0;
  const auto make = [&](const controller::ControllerParams&, const TwinParams&) -> std::unique_ptr<ExternalController> {
    return std::make_unique<FixedPulses>(&ticks);
  };
  EXPECT_THROW(ScenarioSim(s, load_model(s.model_path), make), ScenarioError);
  EXPECT_EQ(ticks, 0);
}

}  // namespace
}  // namespace hyperdog::sim
