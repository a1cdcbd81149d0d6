// Tests of sim/run/divergence and the run loop's stop at the first diverged step: each checked
// quantity trips on a synthetic state (and not just below its limit), the joints' limits come
// from their servos and the penetration limit from the paws' travel, an energy rise trips only
// beyond the work that explains it; runs pushed with 1e308 N (NaN) and 1e9 N (1,000 m/s) stop
// at the push with the summary and the telemetry up to that step, a drop trips a low
// penetration limit at its landing, a push that crushes the robot into the ground trips the energy check;
// a trot and a drop with the default limits do not trip.

#include "sim/run/divergence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/run/runner.hpp"
#include "tests/common/test_files.hpp"

namespace hyperdog::sim {
namespace {

using hyperdog::test::read_file;

namespace fs = std::filesystem;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const LoadedModel& model() {
  static const LoadedModel m = load_model(HYPERDOG_MODEL);
  return m;
}

// The HyperDog's feet: its <twin> paws.
const std::vector<int>& paws() {
  static const std::vector<int> f = default_feet(model().spec, &*model().twin).links;
  return f;
}

int joint_slot(const DivergenceChecker& c, const std::string& name) {
  for (size_t i = 0; i < c.joints().size(); ++i)
    if (model().spec.joints[static_cast<size_t>(c.joints()[i])].name == name) return static_cast<int>(i);
  ADD_FAILURE() << "no checked joint " << name;
  return 0;
}

int body_slot(const DivergenceChecker& c, const std::string& link) {
  for (size_t i = 0; i < c.bodies().size(); ++i)
    if (model().spec.links[static_cast<size_t>(c.bodies()[i])].name == link) return static_cast<int>(i);
  ADD_FAILURE() << "no checked body " << link;
  return 0;
}

// A fresh checker's verdict on `s`, and what tripped.
std::optional<Divergence> verdict(const DivergenceSample& s) {
  DivergenceChecker c(model().spec, &*model().twin, paws());
  const bool ok = c.check(s, 42, 0.042);
  EXPECT_EQ(ok, !c.divergence().has_value());
  return c.divergence();
}

TEST(Divergence, EveryNonFiniteQuantityTrips) {
  const DivergenceChecker c(model().spec, &*model().twin, paws());
  const DivergenceSample rest = c.make_sample();
  ASSERT_FALSE(verdict(rest)) << "a robot at rest is finite and still";
  const int hip = joint_slot(c, "FR_hip_joint"), paw = joint_slot(c, "BL_paw_joint");
  const int lower = body_slot(c, "FL_lower_link");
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
      {"FL_lower_link_penetration_m", [&](DivergenceSample& s) { s.penetration_m[lower] = kNan; }},
      {"energy_J", [](DivergenceSample& s) { s.energy_J = kInf; }},
      {"push_work_J", [](DivergenceSample& s) { s.push_work_J = -kInf; }},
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
  DivergenceChecker c(model().spec, &*model().twin, paws());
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
  const DivergenceChecker c(model().spec, &*model().twin, paws());
  const double servo_radps = (M_PI / 3.0) / 0.15;
  EXPECT_NEAR(c.joint_speed_limits()[static_cast<size_t>(joint_slot(c, "BR_upper_joint"))],
              lim.joint_speed_factor * servo_radps, 1e-9);
  EXPECT_NEAR(c.joint_speed_limits()[static_cast<size_t>(joint_slot(c, "BR_paw_joint"))], lim.joint_speed_factor * 5.0,
              1e-9);
  // A slower servo type halves the limit of the joints it drives.
  TwinSpec slow = *model().twin;
  for (ServoTypeSpec& t : slow.servo_types) t.no_load_speed_s_per_60deg *= 2.0;
  const DivergenceChecker s(model().spec, &slow, paws());
  EXPECT_NEAR(s.joint_speed_limits()[static_cast<size_t>(joint_slot(s, "BR_upper_joint"))],
              lim.joint_speed_factor * servo_radps / 2.0, 1e-9);
  // Without a <twin>: the URDF's velocity limit (6.981 rad/s); without that either, the fallback.
  ModelSpec bare = model().spec;
  const DivergenceChecker u(bare, nullptr, paws());
  EXPECT_NEAR(u.joint_speed_limits()[static_cast<size_t>(joint_slot(u, "BR_upper_joint"))],
              lim.joint_speed_factor * 6.981, 1e-9);
  for (JointSpec& j : bare.joints) j.velocity = 0.0;
  const DivergenceChecker none(bare, nullptr, paws());
  EXPECT_EQ(none.joint_speed_limits()[static_cast<size_t>(joint_slot(none, "BR_upper_joint"))],
            lim.max_unrated_joint_speed);
}

TEST(Divergence, APenetrationPastTheLimitTripsAndOneWithinDoesNot) {
  DivergenceChecker c(model().spec, &*model().twin, paws());
  const double limit = c.penetration_limit_m();
  EXPECT_EQ(limit, 0.010) << "the HyperDog paws' travel";
  ASSERT_EQ(c.bodies().size(), 17u) << "the base and one body per moving joint";
  for (const char* link : {"FR_paw_link", "base_link", "BL_upper_link"}) {
    SCOPED_TRACE(link);
    DivergenceSample within = c.make_sample(), past = c.make_sample();
    within.penetration_m[body_slot(c, link)] = 0.99 * limit;
    past.penetration_m[body_slot(c, link)] = 1.01 * limit;
    EXPECT_FALSE(verdict(within));
    const std::optional<Divergence> d = verdict(past);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->quantity, std::string(link) + "_penetration_m");
    EXPECT_EQ(d->value, 1.01 * limit);
    EXPECT_EQ(d->limit, limit);
    EXPECT_EQ(d->unit, "m");
    EXPECT_EQ(d->reason(),
              "run diverged at t = 0.042 s (step 42): " + std::string(link) + "_penetration_m = 0.0101 m > 0.01 m");
  }
  // The peak is the deepest fraction so far.
  DivergenceSample s = c.make_sample();
  s.penetration_m[body_slot(c, "FR_paw_link")] = 0.4 * limit;
  EXPECT_TRUE(c.check(s, 1, 0.001));
  EXPECT_DOUBLE_EQ(c.peaks().penetration, 0.4);
}

TEST(Divergence, ThePenetrationLimitIsTheLongestPawTravelElseTheDefaultUnlessGiven) {
  TwinSpec longer = *model().twin;
  longer.paws.at(2).travel_m = 0.015;
  EXPECT_EQ(DivergenceChecker(model().spec, &longer, paws()).penetration_limit_m(), 0.015);
  EXPECT_EQ(DivergenceChecker(model().spec, nullptr, paws()).penetration_limit_m(),
            DivergenceLimits::kDefaultMaxPenetration_m);
  TwinSpec no_paws = *model().twin;
  no_paws.paws.clear();
  EXPECT_EQ(DivergenceChecker(model().spec, &no_paws, paws()).penetration_limit_m(),
            DivergenceLimits::kDefaultMaxPenetration_m);
  DivergenceLimits given;
  given.max_penetration_m = 0.003;
  EXPECT_EQ(DivergenceChecker(model().spec, &*model().twin, paws(), given).penetration_limit_m(), 0.003);
}

TEST(Divergence, AnEnergyRiseTripsOnlyBeyondTheWorkThatExplainsIt) {
  const DivergenceLimits lim;
  const DivergenceChecker probe(model().spec, &*model().twin, paws());
  const int knee = joint_slot(probe, "FR_lower_joint");
  // A step of 2 ms: the knee speeds up from 1 to 3 rad/s under 100 N·m (work 100 * 2 * 0.002 =
  // 0.4 J) and a push does 0.3 J.
  DivergenceSample before = probe.make_sample();
  before.energy_J = 10.0;
  before.qd[knee] = 1.0;
  DivergenceSample after = before;
  after.qd[knee] = 3.0;
  after.tau[knee] = 100.0;
  after.push_work_J = 0.3;
  const double explained_J = 0.4 + 0.3;
  // The energy check's verdict on `after` with the energy `e`, following `before`.
  auto verdict_after = [&](const DivergenceSample& a, double e) {
    DivergenceChecker c(model().spec, &*model().twin, paws());
    EXPECT_TRUE(c.check(before, 10, 0.010));
    DivergenceSample s = a;
    s.energy_J = e;
    c.check(s, 11, 0.012);
    if (!c.divergence()) {
      EXPECT_NEAR(c.peaks().energy_jump, std::max(0.0, e - 10.0 - explained_J) / lim.max_energy_jump_J, 1e-9);
    }
    return c.divergence();
  };
  EXPECT_FALSE(verdict_after(after, 10.0 + explained_J + 0.99 * lim.max_energy_jump_J));
  EXPECT_FALSE(verdict_after(after, 10.0 - 100.0)) << "energy going out (contacts, damping) never trips";
  const std::optional<Divergence> d = verdict_after(after, 10.0 + explained_J + 1.01 * lim.max_energy_jump_J);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->quantity, "energy_jump_J");
  EXPECT_NEAR(d->value, 1.01 * lim.max_energy_jump_J, 1e-9);
  EXPECT_EQ(d->limit, lim.max_energy_jump_J);
  EXPECT_EQ(d->unit, "J");
  EXPECT_EQ(d->step, 11);
  EXPECT_EQ(d->reason(), "run diverged at t = 0.012 s (step 11): energy_jump_J = 1.01 J > 1 J");
  // Without the drive's or the push's work the same rise is unexplained.
  DivergenceSample no_drive = after, no_push = after;
  no_drive.tau[knee] = 0.0;
  no_push.push_work_J = 0.0;
  for (const DivergenceSample* a : {&no_drive, &no_push}) {
    const std::optional<Divergence> u = verdict_after(*a, 10.0 + explained_J + 0.99 * lim.max_energy_jump_J);
    ASSERT_TRUE(u);
    EXPECT_EQ(u->quantity, "energy_jump_J");
  }
  // The first sample is only the reference.
  DivergenceSample first = probe.make_sample();
  first.energy_J = 1e6;
  EXPECT_FALSE(verdict(first));
}

TEST(Divergence, AStepFromAJointPastItsLimitIsNotEnergyChecked) {
  // The same 5 J rise from a sample with a joint past its limit (the limit's correction adds
  // energy on purpose) and from one without.
  auto trips = [&](bool past_limit) {
    DivergenceChecker c(model().spec, &*model().twin, paws());
    DivergenceSample s = c.make_sample();
    s.joint_past_limit = past_limit;
    EXPECT_TRUE(c.check(s, 1, 0.001));
    s.joint_past_limit = false;
    s.energy_J = 5.0;
    return !c.check(s, 2, 0.002);
  };
  EXPECT_FALSE(trips(true));
  EXPECT_TRUE(trips(false));
}

TEST(Divergence, TheFirstTripIsKept) {
  DivergenceChecker c(model().spec, &*model().twin, paws());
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

// The telemetry's rows: the t_s column.
std::vector<std::string> times_of(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::string> t;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) t.push_back(line.substr(0, line.find(',')));
  return t;
}

RunResult run(const Scenario& s, const std::string& tag, const DivergenceLimits& limits = {}) {
  RunOptions o;
  o.out_dir = (fs::temp_directory_path() / ("hyperdog_divergence_test_" + tag)).string();
  o.divergence = limits;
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
  const nlohmann::json j = nlohmann::json::parse(read_file(r.summary_path));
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
  EXPECT_EQ(nlohmann::json::parse(read_file(r.summary_path)).at("divergence").at("value"), "nan");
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
  EXPECT_EQ(nlohmann::json::parse(read_file(r.summary_path)).at("status"), "completed");
  EXPECT_FALSE(nlohmann::json::parse(read_file(r.summary_path)).contains("divergence"));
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
  // Measured: base 0.008, angular 0.010, paw links 0.099, joints 0.086, penetration 0.15 (at the
  // start, the paws' preload pressing them onto the ground), energy rise 0.004 of their limits.
  const DivergenceChecker::Peaks& p = r.divergence_peaks;
  for (double f : {p.base_speed, p.base_angular_speed, p.link_speed, p.joint_speed, p.penetration, p.energy_jump}) {
    EXPECT_GT(f, 0.0);
    EXPECT_LT(f, 0.25);
  }
}

TEST(DivergenceRun, ADropTripsALowPenetrationLimitAtItsLandingAndNotTheDefault) {
  // 0.3 m of free fall: the paws land after sqrt(2 * 0.3 / 9.81) = 0.247 s.
  const Scenario drop = load_scenario(HYPERDOG_SCENARIO_DIR "/drop_0_3m.yaml");
  DivergenceLimits low;
  low.max_penetration_m = 2e-5;
  const RunResult r = run(drop, "drop_low", low);
  EXPECT_EQ(r.status, RunStatus::kDiverged);
  ASSERT_TRUE(r.divergence);
  const std::string& q = r.divergence->quantity;
  EXPECT_EQ(q.substr(2), "_paw_link_penetration_m") << q;
  EXPECT_GT(r.divergence->t_s, 0.24);
  EXPECT_LT(r.divergence->t_s, 0.26);
  EXPECT_GT(r.divergence->value, 2e-5);
  EXPECT_EQ(r.divergence->limit, 2e-5);
  const nlohmann::json j = nlohmann::json::parse(read_file(r.summary_path));
  EXPECT_EQ(j.at("status"), "diverged");
  EXPECT_EQ(j.at("divergence").at("quantity"), q);
  EXPECT_EQ(j.at("divergence").at("unit"), "m");

  // The check switched off: the same drop completes (the trip above is the check's).
  DivergenceLimits off;
  off.max_penetration_m = kInf;
  EXPECT_EQ(run(drop, "drop_off", off).status, RunStatus::kCompleted);

  // The default limits: measured 0.09 mm of the paws' 10 mm travel, an energy rise of 0.0005 J.
  const RunResult d = run(drop, "drop_default");
  EXPECT_EQ(d.status, RunStatus::kCompleted) << d.stop_reason;
  EXPECT_TRUE(d.passed);
  EXPECT_GT(d.divergence_peaks.penetration, 0.0);
  EXPECT_LT(d.divergence_peaks.penetration, 0.1);
  EXPECT_GT(d.divergence_peaks.energy_jump, 0.0);
  EXPECT_LT(d.divergence_peaks.energy_jump, 0.05);
}

TEST(DivergenceRun, KneesStartedPastTheirStopsDoNotTripTheEnergyCheck) {
  // A servo hold from the model's default pose: every joint at 0, the knees 30 deg below their
  // lower limit. The limits pull them in at up to 105 rad/s (7 J in the first step), steps the
  // energy check skips; after them the largest rise is 0.05 J.
  Scenario s = parse_scenario(std::string("model: ") + HYPERDOG_MODEL +
                                  "\nduration_s: 0.5\ninitial: {drop_m: 0.002}\nexpect:\n  - no_fall: {}\n",
                              "zero_pose.yaml");
  const RunResult r = run(s, "zero_pose");
  EXPECT_EQ(r.status, RunStatus::kCompleted) << r.stop_reason;
  EXPECT_GT(r.divergence_peaks.energy_jump, 0.0);
  EXPECT_LT(r.divergence_peaks.energy_jump, 0.2);
}

TEST(DivergenceRun, ATrotTripsALowEnergyToleranceAndNotWhenTheCheckIsOff) {
  // A trot's steps gain up to 0.004 J that the drives' work does not explain (contact
  // corrections; 0.0015 J in its first steps, the paws' preload pressing them onto the ground):
  // 1 mJ trips, no tolerance does not.
  const Scenario trot = load_scenario(HYPERDOG_SCENARIO_DIR "/trot_forward.yaml");
  DivergenceLimits low;
  low.max_energy_jump_J = 1e-3;
  const RunResult r = run(trot, "trot_low", low);
  EXPECT_EQ(r.status, RunStatus::kDiverged);
  ASSERT_TRUE(r.divergence);
  EXPECT_EQ(r.divergence->quantity, "energy_jump_J");
  EXPECT_GT(r.divergence->value, 1e-3);
  EXPECT_EQ(nlohmann::json::parse(read_file(r.summary_path)).at("divergence").at("quantity"), "energy_jump_J");
  DivergenceLimits off;
  off.max_energy_jump_J = kInf;
  EXPECT_EQ(run(trot, "trot_off", off).status, RunStatus::kCompleted);
}

TEST(DivergenceRun, APushThatCrushesTheRobotTripsTheEnergyCheck) {
  // 5 kN down for 20 ms (100 N·s on 5 kg) crushes the standing robot: the legs splay at 80 rad/s
  // and the base hits the ground at 20 m/s, where the solver's impact gains 5 J in a step,
  // though no speed is past its limit yet.
  Scenario s = pushed(0.0);
  s.disturbances.pushes.at(0).force_N = Eigen::Vector3d(0, 0, -5000);
  s.disturbances.pushes.at(0).duration_s = 0.02;
  const RunResult r = run(s, "crush");
  EXPECT_EQ(r.status, RunStatus::kDiverged) << r.stop_reason;
  ASSERT_TRUE(r.divergence);
  EXPECT_EQ(r.divergence->quantity, "energy_jump_J");
  EXPECT_GT(r.divergence->value, 2.0);
  EXPECT_GT(r.divergence->step, 1000);
  EXPECT_LT(r.divergence->step, 1030);
  EXPECT_LT(r.divergence_peaks.base_speed, 1.0);
  EXPECT_LT(r.divergence_peaks.joint_speed, 1.0);
  // Off, the run goes on past that step (to a joint speed past its limit, later).
  DivergenceLimits off;
  off.max_energy_jump_J = kInf;
  EXPECT_GT(run(s, "crush_off", off).steps, r.steps);
}

}  // namespace
}  // namespace hyperdog::sim
