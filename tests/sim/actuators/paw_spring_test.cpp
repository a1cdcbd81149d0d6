// Tests of sim/actuators/paw_spring: the force law against hand values, static equilibria
// against (load - preload) / k, and stability of the law applied explicitly to a paw mass
// integrated here with semi-implicit Euler at dt = 1 ms.

#include "sim/actuators/paw_spring.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "actuator_fixture.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kDt_s = 1e-3;
constexpr double kPawMass_kg = 0.03;      // the paw link (models/hyperdog.urdf)
constexpr double kContactMass_kg = 1.25;  // a quarter of the robot behind a paw on the ground

// Mass m on the paw coordinate under an external load (+ toward compression).
struct PawRun {
  double compression_m = 0;
  double rate_mps = 0;
  double peak_m = 0;        // largest compression seen
  double late_swing_m = 0;  // max |c - c_end| over the last half of the run
  bool diverged = false;
};

PawRun integrate(const PawParams& p, double mass_kg, const std::function<double(double)>& load_N, double duration_s) {
  PawRun run;
  const int steps = static_cast<int>(duration_s / kDt_s);
  std::vector<double> history;
  history.reserve(steps);
  for (int i = 0; i < steps; ++i) {
    const double q = paw_force(p, run.compression_m, run.rate_mps).joint_force_N;
    run.rate_mps += kDt_s * (load_N(i * kDt_s) + q) / mass_kg;
    run.compression_m += kDt_s * run.rate_mps;
    if (!std::isfinite(run.compression_m) || std::abs(run.compression_m) > 1.0) {
      run.diverged = true;
      return run;
    }
    run.peak_m = std::max(run.peak_m, run.compression_m);
    history.push_back(run.compression_m);
  }
  for (int i = steps / 2; i < steps; ++i) {
    run.late_swing_m = std::max(run.late_swing_m, std::abs(history[i] - run.compression_m));
  }
  return run;
}

// Static equilibrium: load + Q(c, 0) = 0 (Q decreases with c), by bisection.
double static_compression(const PawParams& p, double load_N) {
  double lo = -0.05, hi = 0.05;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (load_N + paw_force(p, mid, 0.0).joint_force_N > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(PawSpring, ForceLawMatchesHandValues) {
  const PawParams p = paw_params_from(test::paper_paw(), kContactMass_kg, kDt_s);  // model values kept
  ASSERT_DOUBLE_EQ(p.stop_stiffness_N_per_m, 2e6);
  ASSERT_DOUBLE_EQ(p.damping_Ns_per_m, 150);
  EXPECT_DOUBLE_EQ(paw_force(p, 0.0, 0.0).joint_force_N, -148.0);               // preload on the stop
  EXPECT_NEAR(paw_force(p, 0.005, 0.0).joint_force_N, -198.0, 1e-9);            // 148 + 10 N/mm * 5 mm
  EXPECT_NEAR(paw_force(p, 0.005, 0.1).joint_force_N, -213.0, 1e-9);            // + 150 N·s/m * 0.1 m/s
  EXPECT_NEAR(paw_force(p, -0.001, 0.0).joint_force_N, -148.0 + 2000.0, 1e-9);  // preload stop pushes in
  EXPECT_NEAR(paw_force(p, 0.012, 0.0).joint_force_N, -248.0 - 4000.0, 1e-9);   // hard stop pushes out
  EXPECT_DOUBLE_EQ(paw_force(p, 0.005, -10.0).spring_N, 0.0);                   // a damper never pulls the paw in
  EXPECT_DOUBLE_EQ(paw_force(p, -0.001, 10.0).stop_N, 0.0);                     // a stop never sticks
}

TEST(PawSpring, StaticLoadsGiveThePapersCompression) {
  const PawParams p = paw_params_from(test::paper_paw(), kContactMass_kg, kDt_s);
  // 200 N: (200 - 148) * 0.1 mm/N = 5.2 mm
  EXPECT_NEAR(static_compression(p, 200.0), 0.0052, 0.0003);
  // 100 N: below the preload, the spring does not move (the paw stays on its stop)
  EXPECT_LE(static_compression(p, 100.0), 1e-9);
  EXPECT_GT(static_compression(p, 100.0), -1e-4);
  // 1000 N: at the hard stop, 752 N / 2e6 N/m = 0.38 mm beyond it
  EXPECT_NEAR(static_compression(p, 1000.0), 0.010 + 752.0 / 2e6, 1e-6);
  EXPECT_LT(static_compression(p, 1000.0), 0.0105);
}

TEST(PawSpring, ParamsAreCappedForThePawMassAndStep) {
  // m/dt^2 = 30000 N/m, m/dt = 30 N·s/m; spring index 10000 / 30000 = 0.333
  const PawParams p = paw_params_from(test::paper_paw(150, 2e6), kPawMass_kg, kDt_s);
  EXPECT_NEAR(p.stop_stiffness_N_per_m, 2.0 * 30000, 1e-6);
  EXPECT_NEAR(p.stop_damping_Ns_per_m, 0.5 * 30, 1e-9);
  EXPECT_NEAR(p.damping_Ns_per_m, 0.5 * (3.0 - 1.0 / 3.0) * 30, 1e-9);  // 40 N·s/m
  EXPECT_DOUBLE_EQ(p.preload_N, 148);
  EXPECT_LE(paw_stability_index(p, kPawMass_kg, kDt_s), kPawStabilityBudget + 1e-12);
  // Within the caps the model's numbers pass through
  EXPECT_DOUBLE_EQ(paw_params_from(test::paper_paw(30, 5e4), kPawMass_kg, kDt_s).damping_Ns_per_m, 30);
  EXPECT_DOUBLE_EQ(paw_params_from(test::paper_paw(30, 5e4), kPawMass_kg, kDt_s).stop_stiffness_N_per_m, 5e4);
  // A spring that no damping can save is a model error
  PawSpec stiff = test::paper_paw();
  stiff.stiffness_N_per_m = 1e6;
  EXPECT_THROW(paw_params_from(stiff, kPawMass_kg, kDt_s), ModelError);
}

// The oracle can fail: the model's uncapped numbers on the free paw diverge.
TEST(PawSpring, UncappedModelNumbersBlowUpOnTheFreePaw) {
  PawParams raw;
  raw.preload_N = 148;
  raw.stiffness_N_per_m = 1e4;
  raw.travel_m = 0.010;
  raw.damping_Ns_per_m = 150;
  raw.stop_stiffness_N_per_m = 2e6;
  EXPECT_GT(paw_stability_index(raw, kPawMass_kg, kDt_s), 4.0);
  EXPECT_TRUE(integrate(
                  raw, kPawMass_kg, [](double) { return 100.0; }, 0.5)
                  .diverged);
}

TEST(PawSpring, FreePawSettlesUnderStepLoads) {
  const PawParams p = paw_params_from(test::paper_paw(), kPawMass_kg, kDt_s);
  // 200 N step: settles at 5.2 mm, never reaching the hard stop
  const PawRun step200 = integrate(
      p, kPawMass_kg, [](double) { return 200.0; }, 1.0);
  ASSERT_FALSE(step200.diverged);
  EXPECT_NEAR(step200.compression_m, 0.0052, 0.0003);
  EXPECT_LT(step200.peak_m, 0.010);
  EXPECT_LT(step200.late_swing_m, 1e-9);
  EXPECT_LT(std::abs(step200.rate_mps), 1e-9);
  // 100 N step: ends with the spring not compressed
  const PawRun step100 = integrate(
      p, kPawMass_kg, [](double) { return 100.0; }, 1.0);
  ASSERT_FALSE(step100.diverged);
  EXPECT_LE(step100.compression_m, 0.0);
  EXPECT_LT(step100.late_swing_m, 1e-9);
  // In the air (gravity pulls the paw out): rests on its stop, stable
  const PawRun hanging = integrate(
      p, kPawMass_kg, [](double) { return -kPawMass_kg * 9.81; }, 1.0);
  ASSERT_FALSE(hanging.diverged);
  EXPECT_LE(hanging.compression_m, 0.0);
  EXPECT_LT(hanging.late_swing_m, 1e-9);
}

// 1000 N through a paw on the ground (the robot's mass behind the spring): the stop holds
// within a small penetration. Energy bound for the step: work to the stop
// (1000 - 148) * 0.01 - 1e4 * 0.01^2 / 2 = 8.02 J -> at most sqrt(2 * 8.02 / 2e6) = 2.8 mm.
TEST(PawSpring, ThousandNewtonsStayAtTheHardStop) {
  const PawParams p = paw_params_from(test::paper_paw(), kContactMass_kg, kDt_s);
  const PawRun step = integrate(
      p, kContactMass_kg, [](double) { return 1000.0; }, 1.0);
  ASSERT_FALSE(step.diverged);
  EXPECT_LT(step.peak_m, 0.010 + 0.0029);
  EXPECT_NEAR(step.compression_m, 0.010 + 752.0 / 2e6, 1e-5);
  EXPECT_LT(step.late_swing_m, 1e-9);
  // Applied slowly (over 0.5 s, quasi-static): the penetration never exceeds the static 0.38 mm by much
  const PawRun ramp = integrate(
      p, kContactMass_kg, [](double t) { return 1000.0 * std::min(t / 0.5, 1.0); }, 1.5);
  ASSERT_FALSE(ramp.diverged);
  EXPECT_LT(ramp.peak_m, 0.0105);
}

}  // namespace
}  // namespace hyperdog::sim
