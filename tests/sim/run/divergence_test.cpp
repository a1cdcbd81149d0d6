// Tests of sim/run/divergence and the run loop's stop at the first diverged step: each checked
// quantity trips on a synthetic state (and not just below its limit), the joints' limits come
// from their servos, and runs pushed with 1e308 N (NaN) and 1e9 N (1,000 m/s) stop at the push
// with the summary and the telemetry up to that step; a trot does not trip.

#include "sim/run/divergence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/run/runner.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const LoadedModel& model() {
  static const LoadedModel m = load_model(HYPERDOG_MODEL);
  return m;
}

int joint_slot(const DivergenceChecker& c, const std::string& name) {
  for (size_t i = 0; i < c.joints().size(); ++i)
    if (model().spec.joints[static_cast<size_t>(c.joints()[i])].name == name) return static_cast<int>(i);
  ADD_FAILURE() << "no checked joint " << name;
  return 0;
}

// A fresh checker's verdict on `s`, and what tripped.
std::optional<Divergence> verdict(const DivergenceSample& s) {
  DivergenceChecker c(model().spec, &*model().twin);
  const bool ok = c.check(s, 42, 0.042);
  EXPECT_EQ(ok, !c.divergence().has_value());
  return c.divergence();
}

TEST(Divergence, EveryNonFiniteQuantityTrips) {
  const DivergenceChecker c(model().spec, &*model().twin);
  const DivergenceSample rest = c.make_sample();
  ASSERT_FALSE(verdict(rest)) << "a robot at rest is finite and still";
  const int hip = joint_slot(c, "FR_hip_joint"), paw = joint_slot(c, "BL_paw_joint");
  struct Case {
    const char* quantity;
    std::function<void(DivergenceSample&)> poke;
  };
  const Case cases[] = {
      {"base_y_m", [](DivergenceSample& s) { s.base_position_m.y() = kNan; }},
      {"base_orientation_qw", [](DivergenceSample& s) { s.base_orientation.w() = kNan; }},
      {"base_vz_mps", [](DivergenceSample& s) { s.base_velocity_mps.z() = -kInf; }},
      {"base_wx_radps", [](DivergenceSample& s) { s.base_angular_velocity_radps.x() = kNan; }},
      {"FR_hip_joint_q", [&](DivergenceSample& s) { s.q[hip] = kInf; }},
      {"BL_paw_joint_qd", [&](DivergenceSample& s) { s.qd[paw] = kNan; }},
      {"FR_hip_joint_tau", [&](DivergenceSample& s) { s.tau[hip] = kNan; }},
      {"BL_paw_link_speed_mps", [&](DivergenceSample& s) { s.link_speed_mps.back() = kNan; }},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.quantity);
    DivergenceSample s = rest;
    k.poke(s);
    const std::optional<Divergence> d = verdict(s);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->quantity, k.quantity);
    EXPECT_FALSE(std::isfinite(d->value));
    EXPECT_TRUE(std::isnan(d->limit));
    EXPECT_EQ(d->step, 42);
    EXPECT_EQ(d->t_s, 0.042);
    EXPECT_EQ(d->reason(), std::string("run diverged at t = 0.042 s (step 42): ") + k.quantity + " = " +
                               (std::isnan(d->value) ? "nan"
                                : d->value > 0       ? "inf"
                                                     : "-inf") +
                               " (not finite)");
  }
}

TEST(Divergence, EverySpeedTripsAboveItsLimitAndNotBelow) {
  const DivergenceLimits lim;
  DivergenceChecker c(model().spec, &*model().twin);
  const DivergenceSample rest = c.make_sample();
  const int knee = joint_slot(c, "FL_lower_joint"), paw = joint_slot(c, "FR_paw_joint");
  const double knee_limit = c.joint_speed_limits()[static_cast<size_t>(knee)];
  const double paw_limit = c.joint_speed_limits()[static_cast<size_t>(paw)];
  struct Case {
    const char* quantity;
    double limit;
    std::function<void(DivergenceSample&, double)> set;  // sets the quantity to a speed
  };
  const Case cases[] = {
      {"base_speed_mps", lim.max_base_speed_mps,
       [](DivergenceSample& s, double v) { s.base_velocity_mps = Eigen::Vector3d(0.6, 0.0, -0.8) * v; }},
      {"base_angular_speed_radps", lim.max_base_angular_speed_radps,
       [](DivergenceSample& s, double v) { s.base_angular_velocity_radps = Eigen::Vector3d(0.0, v, 0.0); }},
      {"FL_paw_link_speed_mps", lim.max_link_speed_mps,
       [&](DivergenceSample& s, double v) { s.link_speed_mps[1] = v; }},
      {"FL_lower_joint_speed_radps", knee_limit, [&](DivergenceSample& s, double v) { s.qd[knee] = -v; }},
      {"FR_paw_joint_speed_mps", paw_limit, [&](DivergenceSample& s, double v) { s.qd[paw] = v; }},
  };
  ASSERT_EQ(model().spec.links[static_cast<size_t>(c.links()[1])].name, "FL_paw_link");
  for (const Case& k : cases) {
    SCOPED_TRACE(k.quantity);
    DivergenceSample below = rest, above = rest;
    k.set(below, 0.99 * k.limit);
    k.set(above, 1.01 * k.limit);
    EXPECT_FALSE(verdict(below));
    const std::optional<Divergence> d = verdict(above);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->quantity, k.quantity);
    EXPECT_NEAR(d->value, 1.01 * k.limit, 1e-9 * k.limit);
    EXPECT_EQ(d->limit, k.limit);
  }
}

TEST(Divergence, JointLimitsComeFromTheServoTypeElseTheUrdf) {
  // RDS5160: 0.15 s per 60 deg, so 6.98 rad/s; the paw joints have no servo: URDF 5 m/s.
  const DivergenceLimits lim;
  const DivergenceChecker c(model().spec, &*model().twin);
  const double servo_radps = (M_PI / 3.0) / 0.15;
  EXPECT_NEAR(c.joint_speed_limits()[static_cast<size_t>(joint_slot(c, "BR_upper_joint"))],
              lim.joint_speed_factor * servo_radps, 1e-9);
  EXPECT_NEAR(c.joint_speed_limits()[static_cast<size_t>(joint_slot(c, "BR_paw_joint"))], lim.joint_speed_factor * 5.0,
              1e-9);
  // A slower servo type halves the limit of the joints it drives.
  TwinSpec slow = *model().twin;
  for (ServoTypeSpec& t : slow.servo_types) t.no_load_speed_s_per_60deg *= 2.0;
  const DivergenceChecker s(model().spec, &slow);
  EXPECT_NEAR(s.joint_speed_limits()[static_cast<size_t>(joint_slot(s, "BR_upper_joint"))],
              lim.joint_speed_factor * servo_radps / 2.0, 1e-9);
  // Without a <twin>: the URDF's velocity limit (6.981 rad/s); without that either, the fallback.
  ModelSpec bare = model().spec;
  const DivergenceChecker u(bare, nullptr);
  EXPECT_NEAR(u.joint_speed_limits()[static_cast<size_t>(joint_slot(u, "BR_upper_joint"))],
              lim.joint_speed_factor * 6.981, 1e-9);
  for (JointSpec& j : bare.joints) j.velocity = 0.0;
  const DivergenceChecker none(bare, nullptr);
  EXPECT_EQ(none.joint_speed_limits()[static_cast<size_t>(joint_slot(none, "BR_upper_joint"))],
            lim.max_unrated_joint_speed);
}

TEST(Divergence, TheFirstTripIsKept) {
  DivergenceChecker c(model().spec, &*model().twin);
  DivergenceSample s = c.make_sample();
  s.base_velocity_mps.x() = 1000.0;
  EXPECT_FALSE(c.check(s, 7, 0.007));
  s = c.make_sample();
  s.base_position_m.x() = kNan;
  EXPECT_FALSE(c.check(s, 8, 0.008));
  EXPECT_FALSE(c.check(c.make_sample(), 9, 0.009)) << "a diverged run stays diverged";
  ASSERT_TRUE(c.divergence());
  EXPECT_EQ(c.divergence()->quantity, "base_speed_mps");
  EXPECT_EQ(c.divergence()->step, 7);
  EXPECT_EQ(c.divergence()->reason(), "run diverged at t = 0.007 s (step 7): base_speed_mps = 1000 m/s > 50 m/s");
}

// ---------------------------------------------------------------------------------------
// Runs: a push of `force` N for 10 ms at t = 1 s on the standing robot, 3 s long.
// A 10 ms sideways push at 1 s. Forces beyond the scenario format's range (5 kN) are set on
// the parsed scenario: the run must survive whatever reaches it.
Scenario pushed(double force_N) {
  Scenario s = parse_scenario(std::string("name: pushed\nmodel: ") + HYPERDOG_MODEL +
                                  "\nduration_s: 3.0\ninitial: {drop_m: 0.002}\n"
                                  "gamepad:\n  events:\n    - {t: 0.5, tap: start}\n"
                                  "disturbances:\n  - push: {t: 1.0, force_N: [0, 1, 0], duration_s: 0.01}\n"
                                  "expect:\n  - no_fall: {}\n  - max_tilt: {max_deg: 20}\n",
                              "pushed.yaml");
  s.disturbances.pushes.at(0).force_N.y() = force_N;
  return s;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The telemetry's rows: the t_s column.
std::vector<std::string> times_of(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::string> t;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) t.push_back(line.substr(0, line.find(',')));
  return t;
}

RunResult run(const Scenario& s, const std::string& tag) {
  RunOptions o;
  o.out_dir = (fs::temp_directory_path() / ("hyperdog_divergence_test_" + tag)).string();
  fs::remove_all(o.out_dir);
  return run_scenario(s, model(), o);
}

// The push acts from step 1000: the first state after it (step 1001) is the diverged one.
void expect_stopped_at_the_push(const RunResult& r, const std::string& quantity) {
  EXPECT_EQ(r.status, RunStatus::kDiverged);
  ASSERT_TRUE(r.divergence);
  EXPECT_EQ(r.divergence->quantity, quantity);
  EXPECT_EQ(r.divergence->step, 1001);
  EXPECT_EQ(r.steps, 1001);
  EXPECT_FALSE(r.passed);
  // Telemetry: every 10 ms up to 1 s, then the diverged step's row; nothing after it.
  const std::vector<std::string> t = times_of(r.telemetry_path);
  ASSERT_EQ(t.size(), 102u);
  EXPECT_EQ(r.telemetry_rows, 102u);
  EXPECT_EQ(t[100], "1");
  EXPECT_EQ(std::stod(t[101]), 1001 * 0.001);
  // No expectation passes; each names the divergence.
  ASSERT_EQ(r.expectations.size(), 2u);
  for (const ExpectationResult& e : r.expectations) {
    EXPECT_FALSE(e.passed) << e.name;
    EXPECT_EQ(e.reason, r.divergence->reason());
    EXPECT_TRUE(std::isnan(e.value));
  }
  const nlohmann::json j = nlohmann::json::parse(read(r.summary_path));
  EXPECT_EQ(j.at("status"), "diverged");
  EXPECT_EQ(j.at("passed"), false);
  EXPECT_EQ(j.at("divergence").at("step"), 1001);
  EXPECT_EQ(j.at("divergence").at("quantity"), quantity);
  EXPECT_EQ(j.at("divergence").at("reason"), r.divergence->reason());
  EXPECT_EQ(j.at("telemetry_rows"), 102);
  for (const auto& e : j.at("expectations")) EXPECT_EQ(e.at("reason"), r.divergence->reason());
}

TEST(DivergenceRun, A1e308NewtonPushIsNonFiniteAtThePushStep) {
  const RunResult r = run(pushed(1e308), "nan");
  expect_stopped_at_the_push(r, "base_x_m");
  EXPECT_TRUE(std::isnan(r.divergence->value));
  EXPECT_EQ(nlohmann::json::parse(read(r.summary_path)).at("divergence").at("value"), "nan");
}

TEST(DivergenceRun, A1e9NewtonPushIsTooFastAtThePushStep) {
  const RunResult r = run(pushed(1e9), "fast");
  expect_stopped_at_the_push(r, "base_speed_mps");
  EXPECT_GT(r.divergence->value, 500.0);
}

TEST(DivergenceRun, AHardButPhysicalPushCompletes) {
  // 1000 N for 10 ms: 10 N·s, 2 m/s on 5 kg; the robot falls over, nothing diverges.
  const RunResult r = run(pushed(1000), "hard");
  EXPECT_EQ(r.status, RunStatus::kCompleted) << r.stop_reason;
  EXPECT_EQ(r.steps, 3000);
  EXPECT_EQ(nlohmann::json::parse(read(r.summary_path)).at("status"), "completed");
  EXPECT_FALSE(nlohmann::json::parse(read(r.summary_path)).contains("divergence"));
}

TEST(DivergenceRun, APushWithinTheFormatsRangeThatNoRobotSurvivesDiverges) {
  // 5 kN (the format's limit) for 1 s on 5 kg: 1,000 m/s^2, past 50 m/s within 50 ms.
  Scenario s = pushed(5000);
  s.disturbances.pushes.at(0).duration_s = 1.0;
  const RunResult r = run(s, "in_range");
  EXPECT_EQ(r.status, RunStatus::kDiverged) << r.stop_reason;
  ASSERT_TRUE(r.divergence);
  EXPECT_GT(r.steps, 1000);
  EXPECT_LT(r.steps, 1060) << r.stop_reason;
}

TEST(DivergenceRun, ABaseStartedBelowTheGroundIsRefusedBeforeTheRun) {
  Scenario s = parse_scenario(std::string("model: ") + HYPERDOG_MODEL + "\nduration_s: 1.0\nexpect:\n  - no_fall: {}\n",
                              "below.yaml");
  s.base_height_given = true;
  s.base_position_m = Eigen::Vector3d(0, 0, -0.2);
  EXPECT_THROW(run(s, "below"), ScenarioError);
}

TEST(DivergenceRun, ATrotDoesNotTripAndStaysFarBelowEveryLimit) {
  const RunResult r = run(load_scenario(HYPERDOG_SCENARIO_DIR "/trot_forward.yaml"), "trot");
  EXPECT_EQ(r.status, RunStatus::kCompleted) << r.stop_reason;
  EXPECT_TRUE(r.passed);
  // Measured: base 0.008, angular 0.010, paw links 0.099, joints 0.086 of their limits.
  const DivergenceChecker::Peaks& p = r.divergence_peaks;
  for (double f : {p.base_speed, p.base_angular_speed, p.link_speed, p.joint_speed}) {
    EXPECT_GT(f, 0.0);
    EXPECT_LT(f, 0.25);
  }
}

}  // namespace
}  // namespace hyperdog::sim
