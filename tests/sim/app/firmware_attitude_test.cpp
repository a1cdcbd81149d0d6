// Firmware-in-the-loop with the firmware's own attitude estimate (AttitudeFilter on the
// emulated MPU-9250): against the base's true attitude while trotting and on a ramp, and in
// the bundled scenario that needs a good estimate (the failsafe stop after a weak knee). With
// the per-sample angle blend it replaced (AttitudeMode::kComplementary), the body's
// accelerations leak into the gravity direction: the estimate is further off and that
// scenario fails. (With one controller step per PWM frame the levelled climbs pass with
// either estimate.)

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sim/app/firmware_loop.hpp"
#include "sim/run/runner.hpp"
#include "sim/run/scenario_sim.hpp"
#include "sim/scenario/params_yaml.hpp"
#include "sim/sensors/imu.hpp"
#include "tests/common/firmware_run.hpp"

#ifndef HYPERDOG_SCENARIO_DIR
#error "HYPERDOG_SCENARIO_DIR must name scenarios/"
#endif

namespace hyperdog::sim {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979;

FirmwareLoopOptions with_attitude(firmware::AttitudeMode mode) {
  FirmwareLoopOptions f;
  f.attitude.mode = mode;
  return f;
}

// The firmware's roll and pitch against the base's true ones over [from_s, end]: mean of the
// pitch error and the root mean square of both [deg].
struct EstimateError {
  double mean_pitch_deg = 0, rms_deg = 0;
};
// `params_yaml`: controller parameters over the scenario's.
EstimateError estimate_error(const std::string& name, firmware::AttitudeMode mode, double from_s,
                             const std::string& params_yaml = "") {
  Scenario s = load_scenario(std::string(HYPERDOG_SCENARIO_DIR) + "/" + name + ".yaml");
  if (!params_yaml.empty()) s.controller_params.append(parse_params_text(params_yaml, name + " (test)"));
  const LoadedModel model = load_model(s.model_path);
  ScenarioSim sim(s, model, firmware_in_loop(with_attitude(mode)));
  const FirmwareInLoop* fw = firmware_of(sim);
  EXPECT_NE(fw, nullptr);
  if (fw == nullptr) return {};
  EstimateError e;
  double sum_sq = 0;
  int n = 0;
  const int64_t steps = std::llround(s.duration_s / s.timestep_s);
  const int64_t from = std::llround(from_s / s.timestep_s);
  for (int64_t k = 0; k < steps; ++k) {
    sim.step();
    if (k < from) continue;
    const Eigen::Vector3d truth = roll_pitch_yaw_from(Eigen::Quaterniond(sim.robot().base_pose().linear()));
    const controller::Imu& est = fw->firmware().input().sensors.imu;
    const double er = (est.roll_rad - truth.x()) * kDeg, ep = (est.pitch_rad - truth.y()) * kDeg;
    e.mean_pitch_deg += ep;
    sum_sq += er * er + ep * ep;
    ++n;
  }
  e.mean_pitch_deg /= n;
  e.rms_deg = std::sqrt(sum_sq / (2.0 * n));
  std::printf("%s, %s: pitch error mean %.3f deg, roll and pitch rms %.3f deg\n", name.c_str(),
              mode == firmware::AttitudeMode::kComplementary ? "angle blend" : "weighted filter", e.mean_pitch_deg,
              e.rms_deg);
  return e;
}

TEST(FirmwareAttitude, FollowsTheTrueAttitudeWhileTrottingAndOnARamp) {
  // The descent with linear landings: with the descending touchdowns (matched landings) the
  // weighted filter's pitch error there is -1.03 deg mean, 0.92 deg rms; the loaded climb with
  // the velocity loop off: with the file's loop, which lengthens the stride, -0.63 deg mean,
  // 0.59 deg rms (firmware/README.md, "Deviations and open points").
  for (const char* name : {"trot_forward", "slope_level_20_up_2kg", "slope_20_down"}) {
    const std::string n = name;
    const std::string params = n == "slope_20_down"           ? "gait: {descent_matching: false}\n"
                               : n == "slope_level_20_up_2kg" ? "velocity: {enabled: false}\n"
                                                              : "";
    const EstimateError weighted = estimate_error(name, firmware::AttitudeMode::kGravityWeighted, 2.0, params);
    const EstimateError blend = estimate_error(name, firmware::AttitudeMode::kComplementary, 2.0, params);
    EXPECT_LT(std::fabs(weighted.mean_pitch_deg), 0.5) << name;
    EXPECT_LT(weighted.rms_deg, 1.0) << name;
    EXPECT_LT(weighted.rms_deg, blend.rms_deg) << name;
  }
}

struct Case {
  const char* scenario;
  const char* expectation;  // the one the angle blend fails
  const char* params;       // controller parameters of both runs
};

class AttitudeScenario : public ::testing::TestWithParam<Case> {};

TEST_P(AttitudeScenario, PassesWithTheWeightedFilterAndNotWithTheAngleBlend) {
  const Case c = GetParam();
  test::expect_firmware_feature_needed(
      c.scenario, c.expectation, with_attitude(firmware::AttitudeMode::kGravityWeighted),
      with_attitude(firmware::AttitudeMode::kComplementary), "the angle blend", "attitude", c.params);
}

// The lowered failsafe pose levelling against the raw tilt (`failsafe.level_tilt_tau_s: 0`): its
// low-passed tilt (0.5 s, the default) also rides out the angle blend's errors.
INSTANTIATE_TEST_SUITE_P(FirmwareAttitude, AttitudeScenario,
                         ::testing::Values(Case{"servo_weak_knee_trot", "event_2",
                                                "failsafe: {level_tilt_tau_s: 0}\n"}),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.scenario); });

}  // namespace
}  // namespace hyperdog::sim
