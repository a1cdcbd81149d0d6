// Tests of sim/actuators/servo against hand computations of the DC-motor line and against
// a lever integrated here (semi-implicit Euler, J theta'' = tau_servo + tau_load).

#include "sim/actuators/servo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "actuator_fixture.hpp"
#include "hyperdog/controller/servo_map.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kSupply_V = 8.4;

// Hand numbers (README derivation): w0 = (pi/3) / 0.15 s = 6.981317 rad/s,
// kt = ke = 8.4 / w0 = 1.203211 N·m/A, R = 8.4^2 / (7 * w0) = 1.443853 ohm,
// stall current 8.4 / R = 5.817766 A, back-EMF damping kt^2 / R = 7 / w0 = 1.002676 N·m·s/rad.
constexpr double kW0_radps = 6.981317;
constexpr double kKt_Nm_per_A = 1.203211;
constexpr double kR_ohm = 1.443853;
constexpr double kStallCurrent_A = 5.817766;
constexpr double kDamping_Nms = 1.002676;
constexpr double kFriction_Nm = 0.05;

// Commands a servo-space angle the way the firmware does (pulse from the calibration).
void command_deg(const ServoParams& p, ServoState& s, double angle_deg) {
  servo_set_pulse(p, s, static_cast<float>(1500.0 + 7.4074 * angle_deg));
}

// A lever of inertia J on the servo output, with an external load torque load(t).
struct Lever {
  double inertia_kgm2 = 0.01;
  double angle_rad = 0;
  double velocity_radps = 0;
  double time_s = 0;
};

void step_lever(const ServoParams& p, ServoState& s, Lever& lever, double load_Nm, double dt_s) {
  const ServoOutput out = servo_step(p, s, lever.angle_rad, lever.velocity_radps, kSupply_V, dt_s);
  lever.velocity_radps += dt_s * (out.torque_Nm + load_Nm) / lever.inertia_kgm2;
  lever.angle_rad += dt_s * lever.velocity_radps;
  lever.time_s += dt_s;
}

// Bisection for f(x) = 0 on [lo, hi], f increasing.
double solve_increasing(const std::function<double(double)>& f, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(Servo, MotorConstantsAreDerivedFromStallTorqueAndNoLoadSpeed) {
  const ServoParams p = test::rds5160_params();
  EXPECT_NEAR(p.no_load_speed_radps, kW0_radps, 1e-6);
  EXPECT_NEAR(p.torque_constant_Nm_per_A, kKt_Nm_per_A, 1e-6);
  EXPECT_NEAR(p.winding_resistance_ohm, kR_ohm, 1e-6);
  EXPECT_NEAR(p.nominal_voltage_V / p.winding_resistance_ohm, kStallCurrent_A, 1e-5);
}

TEST(Servo, AllTwelveAreBuiltFromTheSpecByChannel) {
  TwinSpec spec;
  spec.servo_types = {test::rds5160_type()};
  spec.pwm = test::pca9685_50Hz();
  for (int channel = 0; channel < kNumServos; ++channel) {
    ServoSpec servo = test::hip_servo();
    servo.channel = channel;
    servo.type_index = 0;
    servo.center_deg = channel;  // tells the channels apart
    spec.servos.push_back(servo);
  }
  const auto params = servo_params_from(spec);
  for (int channel = 0; channel < kNumServos; ++channel) {
    EXPECT_NEAR(params[channel].center_rad, channel * kDeg, 1e-12);
    EXPECT_NEAR(params[channel].torque_constant_Nm_per_A, kKt_Nm_per_A, 1e-6);
    EXPECT_EQ(params[channel].pwm.prescale, 121);
  }
}

TEST(Servo, TargetFollowsQuantizedPulseAndCalibration) {
  const ServoParams p = test::rds5160_params();
  ServoState s;
  // 1500 us -> 307 counts -> 1498.16 us -> (1498.16 - 1500) / 7.4074 = -0.24840 deg
  servo_set_pulse(p, s, 1500.0f);
  EXPECT_TRUE(s.has_signal);
  EXPECT_EQ(s.pulse_counts, 307);
  EXPECT_NEAR(s.target_rad / kDeg, -0.24840, 1e-4);
  // A pulse beyond max_us: 3000 us -> 615 counts -> 3001.2 us, clamped to 2500 us -> 135 deg
  servo_set_pulse(p, s, 3000.0f);
  EXPECT_NEAR(s.target_rad / kDeg, 1000.0 / 7.4074, 1e-9);
  // Direction -1 mirrors about the centre
  const ServoParams mirrored = servo_params_from(test::rds5160_type(), test::hip_servo(-1), test::pca9685_50Hz());
  servo_set_pulse(mirrored, s, 1500.0f);
  EXPECT_NEAR(s.target_rad / kDeg, 0.24840, 1e-4);
}

// The controller's pulse for an angle comes back as that angle, within half a PCA9685 count
// (4.88 us / 2 / 7.4074 us/deg = 0.33 deg): both sides read the same calibration convention.
TEST(Servo, TargetRoundTripsTheControllersPulse) {
  const ServoParams p = test::rds5160_params();
  controller::ServoCalibration cal;
  cal.center_us = 1500;
  cal.us_per_rad = static_cast<float>(p.us_per_rad);
  cal.center_rad = 0;
  cal.direction = 1;
  ServoState s;
  for (const double angle_deg : {-80.0, -12.3, 0.0, 45.0, 120.0}) {
    servo_set_pulse(p, s, controller::pulse_us_from_servo_angle(cal, static_cast<float>(angle_deg * kDeg)));
    EXPECT_NEAR(s.target_rad / kDeg, angle_deg, 0.5 * 4.88 / 7.4074 + 1e-3) << angle_deg;
  }
}

TEST(Servo, StallDelivers7NmAndTheDerivedStallCurrent) {
  const ServoParams p = test::rds5160_params();
  ServoState s;
  command_deg(p, s, 30.0);  // error 30 deg, far beyond full drive (4 deg)
  const ServoOutput out = servo_step(p, s, 0.0, 0.0, kSupply_V, 1e-3);
  EXPECT_DOUBLE_EQ(out.drive, 1.0);
  EXPECT_NEAR(out.torque_Nm, 7.0, 0.05 * 7.0);
  EXPECT_NEAR(out.torque_Nm, 7.0, 1e-9);
  EXPECT_NEAR(out.motor_current_A, kStallCurrent_A, 0.05 * kStallCurrent_A);
  EXPECT_NEAR(out.current_A, kStallCurrent_A + 0.15, 1e-5);  // + idle
  // The other direction is symmetric
  command_deg(p, s, -30.0);
  EXPECT_NEAR(servo_step(p, s, 0.0, 0.0, kSupply_V, 1e-3).torque_Nm, -7.0, 1e-9);
}

TEST(Servo, StallTorqueSagsWithSupplyVoltage) {
  const ServoParams p = test::rds5160_params();
  ServoState s;
  command_deg(p, s, 30.0);
  EXPECT_NEAR(servo_step(p, s, 0.0, 0.0, 7.2, 1e-3).torque_Nm, 7.0 * 7.2 / 8.4, 1e-9);
}

TEST(Servo, CurrentLimitClampsTorqueToKtTimesLimit) {
  const ServoParams p = test::rds5160_params(/*current_limit_enabled=*/true);
  ServoState s;
  command_deg(p, s, 30.0);
  const ServoOutput out = servo_step(p, s, 0.0, 0.0, kSupply_V, 1e-3);
  EXPECT_NEAR(out.motor_current_A, 2.5, 1e-12);
  EXPECT_NEAR(out.torque_Nm, kKt_Nm_per_A * 2.5, 1e-5);  // 3.008 N·m
  // Supply side: terminal voltage R * 2.5 A = 3.61 V, so 3.61 * 2.5 / 8.4 + idle = 1.2245 A
  EXPECT_NEAR(out.current_A, kR_ohm * 2.5 * 2.5 / 8.4 + 0.15, 1e-5);
  // Below the limit nothing changes
  command_deg(p, s, 1.2);
  const ServoOutput small = servo_step(p, s, 0.0, 0.0, kSupply_V, 1e-3);
  EXPECT_LT(std::abs(small.motor_current_A), 2.5);
}

TEST(Servo, DeadbandThenProportionalDrive) {
  const ServoParams p = test::rds5160_params();
  ServoState s;
  command_deg(p, s, 10.0);
  const double target = s.target_rad;
  // |error| 0.2 deg < deadband: no drive, no torque at rest
  EXPECT_DOUBLE_EQ(servo_step(p, s, target - 0.2 * kDeg, 0.0, kSupply_V, 1e-3).torque_Nm, 0.0);
  // |error| 2.15 deg: drive (2.15 - 0.3) / (4 - 0.3) = 0.5 -> 3.5 N·m
  const ServoOutput half = servo_step(p, s, target - 2.15 * kDeg, 0.0, kSupply_V, 1e-3);
  EXPECT_NEAR(half.drive, 0.5, 1e-9);
  EXPECT_NEAR(half.torque_Nm, 3.5, 1e-9);
}

TEST(Servo, DampingOutputMatchesFiniteDifference) {
  const ServoParams p = test::rds5160_params();
  ServoState s;
  command_deg(p, s, 30.0);
  for (const double w : {-3.0, -0.05, 0.0, 0.3, 4.0}) {
    constexpr double h = 1e-6;
    const double fd =
        -(servo_step(p, s, 0.0, w + h, kSupply_V, 0).torque_Nm - servo_step(p, s, 0.0, w - h, kSupply_V, 0).torque_Nm) /
        (2 * h);
    EXPECT_NEAR(servo_step(p, s, 0.0, w, kSupply_V, 0).damping_Nms_per_rad, fd, 1e-5) << w;
  }
  EXPECT_NEAR(servo_step(p, s, 0.0, 0.0, kSupply_V, 0).damping_Nms_per_rad, kDamping_Nms + kFriction_Nm / 0.1, 1e-5);
}

TEST(Servo, NoSignalMeansNoDrive) {
  const ServoParams p = test::rds5160_params();
  ServoState s;
  // Before the first pulse: only gear friction and the idle current
  ServoOutput out = servo_step(p, s, 0.5, 1.0, kSupply_V, 1e-3);
  EXPECT_NEAR(out.torque_Nm, -kFriction_Nm * 1.0 / 1.1, 1e-12);
  EXPECT_DOUBLE_EQ(out.current_A, 0.15);
  // A 0 us pulse switches the signal off again
  command_deg(p, s, 30.0);
  servo_set_pulse(p, s, 0.0f);
  EXPECT_FALSE(s.has_signal);
  out = servo_step(p, s, 0.0, 0.0, kSupply_V, 1e-3);
  EXPECT_DOUBLE_EQ(out.torque_Nm, 0.0);
}

TEST(Servo, EnergyIsTheIntegralOfSupplyPower) {
  const ServoParams p = test::rds5160_params();
  ServoState s;
  command_deg(p, s, 30.0);
  for (int i = 0; i < 1000; ++i) servo_step(p, s, 0.0, 0.0, kSupply_V, 1e-3);
  EXPECT_NEAR(s.energy_J, 8.4 * (kStallCurrent_A + 0.15) * 1.0, 1e-3);
}

// Unloaded slew on a 0.01 kg·m² lever. With the error beyond 4 deg the drive is full, so
// J w' = tau_s - c w - f: w(t) = w_inf (1 - exp(-t / tau)), theta(t) = w_inf (t - tau (1 -
// exp(-t / tau))), w_inf = (7 - 0.05) / 1.002676 = 6.9315 rad/s, tau = J / c = 9.973 ms.
// 60 deg from rest: t = 1.0472 / 6.9315 + ~tau = 0.1611 s; at cruise, 60 deg takes
// 1.0472 / 6.9315 = 0.1511 s, the configured 0.15 s within 1 % (friction is the difference).
TEST(Servo, UnloadedSlewMatchesNoLoadSpeedIncludingAcceleration) {
  const ServoParams p = test::rds5160_params();
  ServoState s;
  command_deg(p, s, 125.0);  // full drive up to 121 deg, well past the 90 deg measured below
  Lever lever;
  const double dt = 1e-4;
  double t30 = -1, t60 = -1, t90 = -1;
  while (lever.time_s < 0.5 && t90 < 0) {
    step_lever(p, s, lever, 0.0, dt);
    if (t30 < 0 && lever.angle_rad >= 30 * kDeg) t30 = lever.time_s;
    if (t60 < 0 && lever.angle_rad >= 60 * kDeg) t60 = lever.time_s;
    if (t90 < 0 && lever.angle_rad >= 90 * kDeg) t90 = lever.time_s;
  }
  ASSERT_GT(t90, 0);

  // Oracle: the analytic first-order response
  const double w_inf = (7.0 - kFriction_Nm) / kDamping_Nms;
  const double tau = lever.inertia_kgm2 / kDamping_Nms;
  const auto theta = [&](double t) { return w_inf * (t - tau * (1 - std::exp(-t / tau))); };
  const double t60_oracle = solve_increasing([&](double t) { return theta(t) - 60 * kDeg; }, 0, 1);
  EXPECT_NEAR(t60_oracle, 0.1611, 0.0005);
  EXPECT_NEAR(t60, t60_oracle, 0.01 * t60_oracle);
  // Cruise: 60 deg in the configured 0.15 s +-5 %
  EXPECT_NEAR(t90 - t30, 0.15, 0.05 * 0.15);
}

// A constant load below stall: static equilibrium where drive * 7 N·m = load, i.e.
// error = deadband + load / 7 * (full_drive - deadband) = 0.3 + 6.5 / 7 * 3.7 = 3.7357 deg.
TEST(Servo, HoldsALoadBelowStallWithinDeadbandPlusDroop) {
  const ServoParams p = test::rds5160_params();
  ServoState s;
  command_deg(p, s, 0.0);
  Lever lever;
  lever.angle_rad = s.target_rad;
  while (lever.time_s < 1.0) step_lever(p, s, lever, -6.5, 1e-4);
  const double error_deg = (s.target_rad - lever.angle_rad) / kDeg;
  EXPECT_NEAR(error_deg, 0.3 + 6.5 / 7.0 * 3.7, 0.005);
  EXPECT_LT(error_deg, 4.0);
  EXPECT_NEAR(lever.velocity_radps, 0.0, 1e-6);
}

// A load ramped 0 -> 8 N·m over 2 s: held until it passes 7 N·m, then the servo is
// backdriven, faster as the load grows: c w + f w / (w + w_s) = load - 7 at steady state,
// trailing the ramp by the first-order lag J * ramp / c^2 = 0.01 * 4 / 1.0027^2 = 0.040 rad/s.
TEST(Servo, BackdrivesOnceTheLoadPassesStallTorque) {
  const ServoParams p = test::rds5160_params();
  ServoState s;
  command_deg(p, s, 0.0);
  Lever lever;
  lever.angle_rad = s.target_rad;
  const double dt = 1e-4;
  const double ramp_Nm_per_s = 4.0;
  double last_velocity = 0.0;
  while (lever.time_s < 2.0) {
    const double load = ramp_Nm_per_s * lever.time_s;
    step_lever(p, s, lever, -load, dt);
    const double error_deg = (s.target_rad - lever.angle_rad) / kDeg;
    if (load < 6.9) {
      // Holding: quasi-static droop; past the deadband (braked creep) it moves only as fast
      // as the droop grows, d(error)/dt = ramp / (7 N·m / 3.7 deg) = 0.037 rad/s
      ASSERT_LT(error_deg, 0.3 + load / 7.0 * 3.7 + 0.05) << "load " << load;
      if (load > 1.0) {
        ASSERT_LT(std::abs(lever.velocity_radps), 0.05) << "load " << load;
      }
    }
    if (load > 7.2) {
      // Backdriven: negative velocity, growing in magnitude
      ASSERT_LT(lever.velocity_radps, 0.0) << "load " << load;
      ASSERT_LE(lever.velocity_radps, last_velocity + 1e-9) << "load " << load;
      ASSERT_GT(error_deg, 4.0);
    }
    last_velocity = lever.velocity_radps;
  }
  const double w_term = solve_increasing(
      [](double w) { return kDamping_Nms * w + kFriction_Nm * w / (w + kFrictionSmoothing_radps) - (8.0 - 7.0); }, 0,
      10);
  const double lag = lever.inertia_kgm2 * ramp_Nm_per_s / (kDamping_Nms * kDamping_Nms);
  EXPECT_NEAR(-lever.velocity_radps, w_term - lag, 0.01 * w_term);
}

// Faults. Dead: unpowered, so no drive and no current (not even idle) whatever the pulse;
// only the gear friction is left: -f w / (|w| + 0.1).
TEST(ServoFault, DeadGivesNoTorqueAndDrawsNothing) {
  const ServoParams p = test::rds5160_params();
  ServoState s;
  command_deg(p, s, 30.0);
  servo_set_fault(s, ServoFaultMode::kDead, 0.0);
  ServoOutput out = servo_step(p, s, 0.0, 0.0, kSupply_V, 1e-3);
  EXPECT_DOUBLE_EQ(out.torque_Nm, 0.0);
  EXPECT_DOUBLE_EQ(out.current_A, 0.0);
  EXPECT_DOUBLE_EQ(out.motor_current_A, 0.0);
  out = servo_step(p, s, 0.0, 1.0, kSupply_V, 1e-3);
  EXPECT_NEAR(out.torque_Nm, -kFriction_Nm * 1.0 / 1.1, 1e-12);
  command_deg(p, s, -30.0);  // new pulses change nothing
  EXPECT_DOUBLE_EQ(servo_step(p, s, 0.0, 0.0, kSupply_V, 1e-3).torque_Nm, 0.0);
  EXPECT_DOUBLE_EQ(s.energy_J, 0.0);
  // Healthy again: the full stall torque
  servo_set_fault(s, ServoFaultMode::kNone, 0.0);
  EXPECT_NEAR(servo_step(p, s, 0.0, 0.0, kSupply_V, 1e-3).torque_Nm, -7.0, 1e-9);
}

// Weak at 0.4: R / 0.4, so the stall torque is 0.4 * 7 = 2.8 N·m at 0.4 * 5.818 A (kt is
// unchanged: torque = kt * current still), and the no-load speed stays w0.
TEST(ServoFault, WeakCapsTorqueAtScaleTimesStallWithConsistentCurrent) {
  const ServoParams p = test::rds5160_params();
  ServoState s;
  command_deg(p, s, 30.0);
  servo_set_fault(s, ServoFaultMode::kWeak, 0.0, 0.4);
  const ServoOutput stall = servo_step(p, s, 0.0, 0.0, kSupply_V, 1e-3);
  EXPECT_NEAR(stall.torque_Nm, 0.4 * 7.0, 1e-9);
  EXPECT_NEAR(stall.motor_current_A, 0.4 * kStallCurrent_A, 1e-5);
  EXPECT_NEAR(stall.torque_Nm, kKt_Nm_per_A * stall.motor_current_A, 1e-5);
  EXPECT_NEAR(stall.current_A, 0.4 * kStallCurrent_A + 0.15, 1e-5);
  // Driven toward the target at any speed it never exceeds the cap (back-EMF only lowers it) ...
  for (const double w : {0.5, 2.0, 6.0}) EXPECT_LT(servo_step(p, s, 0.0, w, kSupply_V, 1e-3).torque_Nm, 0.4 * 7.0) << w;
  // ... and at the no-load speed the motor torque is zero, as for the healthy servo
  EXPECT_NEAR(servo_step(p, s, 0.0, kW0_radps, kSupply_V, 1e-3).motor_current_A, 0.0, 1e-5);
  // A load of 4 N·m, held by the healthy servo (test above), backdrives the weak one
  command_deg(p, s, 0.0);
  Lever lever;
  lever.angle_rad = s.target_rad;
  while (lever.time_s < 0.5) step_lever(p, s, lever, -4.0, 1e-4);
  EXPECT_LT(lever.velocity_radps, -0.5);
}

// Stuck: the output holds the jam angle under a load the healthy servo cannot hold (10 N·m >
// 7 N·m stall), deflecting by load / (7 N·m / 1 deg) = 1.43 deg; the motor, stalled behind
// the jam and commanded 30 deg away, draws its stall current. Beyond 3 x stall the jam slips.
TEST(ServoFault, StuckHoldsItsAngleUnderLoad) {
  const ServoParams p = test::rds5160_params();
  ServoState s;
  command_deg(p, s, 0.0);
  Lever lever;
  lever.angle_rad = 20.0 * kDeg;
  servo_set_fault(s, ServoFaultMode::kStuck, lever.angle_rad);
  command_deg(p, s, -10.0);
  while (lever.time_s < 1.0) step_lever(p, s, lever, -10.0, 1e-4);
  EXPECT_NEAR(lever.angle_rad / kDeg, 20.0 - 10.0 / 7.0, 0.01);
  EXPECT_NEAR(lever.velocity_radps, 0.0, 1e-6);
  const ServoOutput out = servo_step(p, s, lever.angle_rad, 0.0, kSupply_V, 1e-3);
  EXPECT_NEAR(out.torque_Nm, 10.0, 1e-6);
  EXPECT_NEAR(out.motor_current_A, -kStallCurrent_A, 1e-5);
  // The same servo healthy is backdriven by the load
  ServoState healthy;
  command_deg(p, healthy, 20.0);
  Lever free_lever;
  free_lever.angle_rad = healthy.target_rad;
  while (free_lever.time_s < 1.0) step_lever(p, healthy, free_lever, -10.0, 1e-4);
  EXPECT_LT(free_lever.angle_rad / kDeg, 0.0);
  // The hold is bounded at 3 x stall
  EXPECT_NEAR(servo_step(p, s, 30.0 * kDeg, 0.0, kSupply_V, 1e-3).torque_Nm, -kStuckTorqueLimitStalls * 7.0, 1e-9);
}

// No fault set, and a fault cleared, leave every output bit-identical to a fresh servo.
TEST(ServoFault, NoneIsBitIdenticalToHealthy) {
  const ServoParams p = test::rds5160_params(/*current_limit_enabled=*/true);
  ServoState a, b;
  command_deg(p, a, 12.0);
  command_deg(p, b, 12.0);
  servo_set_fault(b, ServoFaultMode::kWeak, 0.3, 0.5);
  servo_set_fault(b, ServoFaultMode::kNone, 0.3);
  for (const double w : {-2.0, 0.0, 0.7}) {
    const ServoOutput x = servo_step(p, a, 0.1, w, kSupply_V, 1e-3), y = servo_step(p, b, 0.1, w, kSupply_V, 1e-3);
    EXPECT_EQ(x.torque_Nm, y.torque_Nm);
    EXPECT_EQ(x.current_A, y.current_A);
    EXPECT_EQ(x.damping_Nms_per_rad, y.damping_Nms_per_rad);
  }
  EXPECT_EQ(a.energy_J, b.energy_J);
}

}  // namespace
}  // namespace hyperdog::sim
