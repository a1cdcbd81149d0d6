// The bundled yaw hold scenarios: with the yaw hold on (their own `controller: params:`) the
// classic trot keeps its heading; switched off (`yaw_hold.enabled: false`) the same runs lose
// it (scenarios/yaw_hold_trot_classic.yaml: 22 deg at its seed against 5.5 deg;
// speed_trot_classic_mu05.yaml, velocity loop on: 5.6 deg against 3.7, bound 5). With the
// velocity loop on friction 1.0 (speed_trot_sideways, speed_trot_classic, speed_trot_backward:
// the hold with its integral at 5/s and gyro damping) the same holds: at the files' seeds
// 10.7, 10.7 and 7.7 deg off against 4.2, 4.1 and 4.4 deg on (bounds 8, 7.5 and 7 deg).

#include <gtest/gtest.h>

#include "sim/run/runner.hpp"
#include "tests/common/scenario_variant.hpp"

namespace hyperdog::sim {
namespace {

using test::failed;
using test::run_bundled_with;

TEST(YawHoldScenarios, WithTheHoldOnTheClassicTrotKeepsItsHeading) {
  for (const char* name : {"yaw_hold_trot_classic", "trot_classic_forward", "speed_trot_classic_mu05"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_bundled_with(name, {{"params.yaw_hold.enabled", "true"}}, "on");
    EXPECT_TRUE(r.passed);
  }
}

TEST(YawHoldScenarios, WithoutTheHoldTheClassicTrotYawsAway) {
  for (const char* name : {"yaw_hold_trot_classic", "speed_trot_classic_mu05"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_bundled_with(name, {{"params.yaw_hold.enabled", "false"}}, "off");
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(failed(r, "heading_drift"));
  }
}

TEST(YawHoldScenarios, WithTheVelocityLoopOnFriction1TheHoldKeepsTheHeading) {
  for (const char* name : {"speed_trot_sideways", "speed_trot_classic", "speed_trot_backward"}) {
    SCOPED_TRACE(name);
    const RunResult on = run_bundled_with(name, {{"params.yaw_hold.enabled", "true"}}, "speed_on");
    EXPECT_TRUE(on.passed);
    const RunResult off = run_bundled_with(name, {{"params.yaw_hold.enabled", "false"}}, "speed_off");
    EXPECT_FALSE(off.passed);
    EXPECT_TRUE(failed(off, "heading_drift"));
  }
}

}  // namespace
}  // namespace hyperdog::sim
