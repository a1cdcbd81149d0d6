// The gait frame hold through `open/slope_20_down_any_pwm_phase` (an open problem: 14 of 20 seeds), which draws its
// PWM frame's phase from its seed (14 ms at seed 2); with the hold each frame carries the same
// gait output as at phase 0 and the descent passes, without it (gait.frame_hold_us 0) the frame
// samples the swings elsewhere and the body rolls past the tilt bound at the ramp's foot.

#include <gtest/gtest.h>

#include "sim/run/runner.hpp"
#include "tests/common/scenario_variant.hpp"

namespace hyperdog::sim {
namespace {

using test::failed;

TEST(FrameHoldScenarios, AtADrawnPwmPhaseTheDescentHoldsItsTiltOnlyWithTheHold) {
  // With linear landings (the descending touchdowns off): matched, the descent holds its tilt
  // at this phase without the hold too.
  const RunResult on =
      test::run_bundled_with("open/slope_20_down_any_pwm_phase", {{"params.gait.descent_matching", "false"}}, "on");
  EXPECT_TRUE(on.passed);
  const RunResult off =
      test::run_bundled_with("open/slope_20_down_any_pwm_phase",
                             {{"params.gait.descent_matching", "false"}, {"params.gait.frame_hold_us", "0"}}, "off");
  EXPECT_FALSE(off.passed);
  EXPECT_TRUE(failed(off, "max_tilt"));
}

}  // namespace
}  // namespace hyperdog::sim
