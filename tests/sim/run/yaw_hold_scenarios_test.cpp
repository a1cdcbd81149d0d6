// The bundled yaw hold scenarios: with the yaw hold on (their own `controller: params:`) the
// classic trot keeps its heading; switched off (`yaw_hold.enabled: false`) the same runs lose
// it (scenarios/yaw_hold_trot_classic.yaml: 22 deg at its seed against 5.5 deg;
// speed_trot_classic_mu05.yaml, velocity loop on: 5.6 deg against 3.7, bound 5).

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

}  // namespace
}  // namespace hyperdog::sim
