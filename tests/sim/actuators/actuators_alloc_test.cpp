// Every per-step actuator function allocates nothing (under the allocation guard).

#include <gtest/gtest.h>

#include <cmath>

#include "actuator_fixture.hpp"
#include "sim/actuators/linkage.hpp"
#include "tests/common/alloc_guard.hpp"

namespace hyperdog::sim {
namespace {

TEST(ActuatorsAlloc, StepsAllocateNothing) {
  const ServoParams servo = test::rds5160_params(true);
  const PawParams paw = paw_params_from(test::paper_paw(), 0.03, 1e-3);
  const BatteryParams battery = test::paper_battery();
  ServoState servo_state;
  BatteryState battery_state = battery_initial_state(battery);

  double sink = 0;
  hyperdog::test::LimitMalloc guard;
  for (int i = 0; i < 1000; ++i) {
    if (i % 20 == 0) servo_set_pulse(servo, servo_state, 1000.0f + i);
    const double supply_V = battery_step(battery, battery_state, 2.0, 1e-3);
    const ServoOutput out = servo_step(servo, servo_state, 0.001 * i, 0.5, supply_V, 1e-3);
    const LegVec3d q = leg_joint_torque_from_servo({out.torque_Nm, out.torque_Nm, out.torque_Nm});
    const ServoVec12d all = joint_torque_from_servo(servo_from_joint(ServoVec12d{}));
    sink += q[1] + all[0] + paw_force(paw, 1e-5 * i, 0.01).joint_force_N;
  }
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace hyperdog::sim
