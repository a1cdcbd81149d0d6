// Firmware-in-the-loop: the 20 deg descents with the descending touchdowns (matched landings on
// a descent steeper than 12 deg) pass every expectation; with linear landings
// (`gait.descent_matching: false`) the front swing paw drags over the flat at the levelled
// descent's foot and the body yaws past the heading bound, and the ground-following descent
// tilts past its bound with the firmware's PWM frame.

#include <gtest/gtest.h>

#include <string>

#include "tests/common/firmware_run.hpp"

#ifndef HYPERDOG_SCENARIO_DIR
#error "HYPERDOG_SCENARIO_DIR must name scenarios/"
#endif

namespace hyperdog::sim {
namespace {

struct Case {
  const char* scenario;
  const char* expectation;  // the one the linear landings fail
};

class DescentScenario : public ::testing::TestWithParam<Case> {};

TEST_P(DescentScenario, PassesInTheLoopWithDescendingTouchdownsAndNotWithout) {
  const Case c = GetParam();
  const RunResult with = test::run_bundled_in_firmware(c.scenario, {}, "descent_on");
  EXPECT_TRUE(with.passed) << c.scenario;
  for (const ExpectationResult& e : with.expectations) EXPECT_TRUE(e.passed) << c.scenario << ": " << e.reason;
  const RunResult without =
      test::run_bundled_in_firmware(c.scenario, {}, "descent_off", "gait: {descent_matching: false}\n");
  EXPECT_TRUE(test::failed(without, c.expectation))
      << c.scenario << ": " << c.expectation << " passed with linear landings on the descent";
}

INSTANTIATE_TEST_SUITE_P(FirmwareDescent, DescentScenario,
                         ::testing::Values(Case{"slope_level_20_down", "heading_change"},
                                           Case{"slope_20_down", "max_tilt"}),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.scenario); });

}  // namespace
}  // namespace hyperdog::sim
