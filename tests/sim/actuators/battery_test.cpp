// Tests of sim/actuators/battery: V = OCV(soc) - I R, SOC falls by the charge drawn / capacity.

#include "sim/actuators/battery.hpp"

#include <gtest/gtest.h>

#include "actuator_fixture.hpp"

namespace hyperdog::sim {
namespace {

TEST(Battery, OcvSpansEmptyToFullMonotonically) {
  const BatteryParams p = test::paper_battery();
  EXPECT_DOUBLE_EQ(battery_ocv_V(p, 1.0), 8.4);
  EXPECT_DOUBLE_EQ(battery_ocv_V(p, 0.0), 6.4);
  // Table point: 0.5 -> fraction 0.58 -> 6.4 + 0.58 * 2 = 7.56 V (3.78 V per cell)
  EXPECT_NEAR(battery_ocv_V(p, 0.5), 7.56, 1e-12);
  double last = battery_ocv_V(p, 0.0);
  for (int i = 1; i <= 1000; ++i) {
    const double v = battery_ocv_V(p, i / 1000.0);
    ASSERT_GT(v, last) << i;
    last = v;
  }
}

TEST(Battery, VoltageSagsWithLoadCurrent) {
  const BatteryParams p = test::paper_battery();
  const BatteryState s = battery_initial_state(p);
  EXPECT_DOUBLE_EQ(battery_terminal_V(p, s, 0.0), 8.4);
  EXPECT_NEAR(battery_terminal_V(p, s, 10.0), 8.4 - 10.0 * 0.06, 1e-12);  // 7.8 V
  EXPECT_NEAR(battery_terminal_V(p, s, 70.0), 8.4 - 70.0 * 0.06, 1e-12);  // 12 stalled servos
}

TEST(Battery, SocFallsByTheIntegralOfCurrentOverCapacity) {
  const BatteryParams p = test::paper_battery();
  BatteryState s = battery_initial_state(p);
  // 8.8 A for 360 s = 0.88 Ah = 10 % of 8.8 Ah
  for (int i = 0; i < 360000; ++i) battery_step(p, s, 8.8, 1e-3);
  EXPECT_NEAR(s.charge_drawn_Ah, 0.88, 1e-9);
  EXPECT_NEAR(s.soc, 0.9, 1e-9);
  // At SOC 0.9 the table gives 0.88 -> 8.16 V open circuit; under 5 A: 8.16 - 0.3
  EXPECT_NEAR(battery_step(p, s, 5.0, 1e-3), 8.16 - 0.3, 1e-6);
}

TEST(Battery, DrainedPackClampsAtEmpty) {
  BatteryParams p = test::paper_battery();
  p.initial_soc = 0.001;
  BatteryState s = battery_initial_state(p);
  for (int i = 0; i < 10000; ++i) battery_step(p, s, 10.0, 1e-2);
  EXPECT_DOUBLE_EQ(s.soc, 0.0);
  EXPECT_NEAR(battery_terminal_V(p, s, 1.0), 6.4 - 0.06, 1e-12);
}

}  // namespace
}  // namespace hyperdog::sim
