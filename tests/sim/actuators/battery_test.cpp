// Tests of sim/actuators/battery: V = OCV(soc) - I R, SOC falls by the charge drawn / capacity;
// the electronics' constant-power load through the regulators; the charge usable down to the
// cut-off voltage, and the runtime it projects.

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

TEST(Electronics, DrawTheirLoadsOverTheRegulatorsEfficiency) {
  const ElectronicsParams e = test::typical_electronics();
  // (5 + 0.4 + 0.2) W / 0.87 = 6.437 W from the pack; at 7.4 V that is 0.870 A.
  EXPECT_NEAR(electronics_pack_W(e), 5.6 / 0.87, 1e-12);
  EXPECT_NEAR(electronics_current_A(e, 7.4), 5.6 / 0.87 / 7.4, 1e-12);
  // Constant power: more current at a lower voltage; nothing at 0 V.
  EXPECT_GT(electronics_current_A(e, 6.5), electronics_current_A(e, 8.4));
  EXPECT_EQ(electronics_current_A(e, 0.0), 0.0);
  // The Jetson's 10 W mode adds 5 W / 0.87 = 5.75 W.
  ElectronicsParams ten = e;
  ten.computer_W = 10.0;
  EXPECT_NEAR(electronics_pack_W(ten) - electronics_pack_W(e), 5.0 / 0.87, 1e-12);
}

TEST(Battery, UsableChargeEndsWhereTheLoadedVoltageReachesTheCutoff) {
  const BatteryParams p = test::paper_battery();  // cut-off 6.4 V = OCV at SOC 0
  // At rest all of it; under 7 A the pack sags 0.42 V, so the cut-off comes at OCV 6.82 V:
  // fraction (6.82 - 6.4) / 2 = 0.21 of the range, on the first segment of the curve (SOC 0 ->
  // 0.05 spans 0 -> 0.25): SOC 0.05 x 0.21 / 0.25 = 0.042.
  EXPECT_DOUBLE_EQ(battery_cutoff_soc(p, 0.0), 0.0);
  EXPECT_NEAR(battery_cutoff_soc(p, 7.0), 0.042, 1e-9);
  EXPECT_NEAR(battery_usable_charge_Ah(p, 1.0, 7.0), 8.8 * (1.0 - 0.042), 1e-8);
  EXPECT_NEAR(battery_ocv_V(p, battery_cutoff_soc(p, 7.0)) - 7.0 * 0.06, 6.4, 1e-9);
  // A cut-off above full: nothing usable; runtime 0 without a current.
  BatteryParams high = p;
  high.cutoff_V = 8.39;
  EXPECT_DOUBLE_EQ(battery_usable_charge_Ah(high, 1.0, 1.0), 0.0);
  EXPECT_EQ(battery_runtime_min(p, 0.0), 0.0);
}

TEST(Battery, TheElectronicsShortenTheProjectedRuntimeByTheirShareOfTheCurrent) {
  // The trot's servos draw about 6 A: 8.8 Ah x (1 - 0.036) / 6 A = 84.8 min to the cut-off
  // (sag 0.36 V: fraction 0.18, SOC 0.036). The electronics add 6.437 W; at the trot's mean
  // 7.4 V that is 0.870 A: 6.870 A, sag 0.412 V, SOC 0.0412, 8.8 x 0.9588 / 6.870 = 73.7 min.
  const BatteryParams p = test::paper_battery();
  const ElectronicsParams e = test::typical_electronics();
  const double servos_A = 6.0, electronics_A = electronics_current_A(e, 7.4);
  EXPECT_NEAR(battery_runtime_min(p, servos_A), 8.8 * (1.0 - 0.036) / 6.0 * 60.0, 1e-6);
  const double with = battery_runtime_min(p, servos_A + electronics_A);
  const double soc_cut = 0.05 * ((servos_A + electronics_A) * 0.06 / 2.0) / 0.25;
  EXPECT_NEAR(with, 8.8 * (1.0 - soc_cut) / (servos_A + electronics_A) * 60.0, 1e-6);
  EXPECT_NEAR(with, 73.7, 0.05);
  EXPECT_NEAR(battery_runtime_min(p, servos_A) - with, 11.1, 0.1);
  // With the electronics switched off (no load) the projection is the servos' alone.
  ElectronicsParams none = e;
  none.computer_W = none.mcu_W = none.peripherals_W = 0.0;
  EXPECT_EQ(battery_runtime_min(p, servos_A + electronics_current_A(none, 7.4)), battery_runtime_min(p, servos_A));
}

TEST(Battery, StepsDrawTheElectronicsCurrentWithTheServos) {
  // One hour at 2 A of servo current plus the electronics' constant power: the pack loses
  // the sum; the electronics' charge alone is their power over the voltage at each step.
  const BatteryParams p = test::paper_battery();
  const ElectronicsParams e = test::typical_electronics();
  BatteryState with = battery_initial_state(p), without = battery_initial_state(p);
  double v = battery_terminal_V(p, with, 0.0), electronics_Ah = 0.0;
  for (int i = 0; i < 3600; ++i) {
    const double ie = electronics_current_A(e, v);
    electronics_Ah += ie / 3600.0;
    v = battery_step(p, with, 2.0 + ie, 1.0);
    battery_step(p, without, 2.0, 1.0);
  }
  EXPECT_NEAR(without.charge_drawn_Ah, 2.0, 1e-9);
  EXPECT_NEAR(with.charge_drawn_Ah - without.charge_drawn_Ah, electronics_Ah, 1e-9);
  // 6.437 W at 7.2-8.4 V: 0.77-0.89 A.
  EXPECT_GT(electronics_Ah, 0.77);
  EXPECT_LT(electronics_Ah, 0.89);
}

}  // namespace
}  // namespace hyperdog::sim
