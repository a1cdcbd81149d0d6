// Firmware-in-the-loop: the firmware reads one leg's potentiometers per tick (each leg every
// 4 ms, 8 ms across the PWM burst) and the controller gets each leg's reading held in between.
// The leg odometry extrapolates a leg's last two samples (velocity.odom_sample_gap_us); taking
// the held readings as they are it reads the trot's speed about 2.5 % low, the velocity loop
// lengthens the stride to make up for it and the classic trot on friction 0.5 overspeeds.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "tests/common/firmware_run.hpp"

#ifndef HYPERDOG_SCENARIO_DIR
#error "HYPERDOG_SCENARIO_DIR must name scenarios/"
#endif

namespace hyperdog::sim {
namespace {

// speed_trot_classic_mu05 in the loop with seed `seed` and `params_yaml` over its parameters.
RunResult run_mu05(uint64_t seed, const std::string& params_yaml, const std::string& tag) {
  return test::run_bundled_in_firmware("speed_trot_classic_mu05", FirmwareLoopOptions{},
                                       tag + "_" + std::to_string(seed), params_yaml, seed);
}

class HeldReadings : public ::testing::TestWithParam<uint64_t> {};

// Seeds whose run overspeeds without the extrapolation (speed ratio 1.115 and 1.115 against
// the bound 1.1; with it 1.053 and 1.059), on the classic trot's linear touchdowns (with its
// default matched ones it holds 0.97-1.02 of the command without the velocity loop at all).
TEST_P(HeldReadings, TheClassicTrotOnFriction05HoldsItsSpeedOnlyWithTheExtrapolation) {
  const uint64_t seed = GetParam();
  const RunResult with = run_mu05(seed, "gait: {trot_matching: false}\n", "on");
  EXPECT_TRUE(with.passed);
  for (const ExpectationResult& e : with.expectations) EXPECT_TRUE(e.passed) << e.reason;
  const RunResult without = run_mu05(seed, "gait: {trot_matching: false}\nvelocity: {odom_sample_gap_us: 0}\n", "off");
  EXPECT_TRUE(test::failed(without, "speed_ratio")) << "speed held with the readings taken as they are";
}

INSTANTIATE_TEST_SUITE_P(FirmwareOdometry, HeldReadings, ::testing::Values(14u, 17u),
                         [](const ::testing::TestParamInfo<uint64_t>& info) {
                           return "seed" + std::to_string(info.param);
                         });

}  // namespace
}  // namespace hyperdog::sim
