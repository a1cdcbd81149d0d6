// Expectations over real runs: for every kind a run where it passes and one where it fails,
// with the metric checked against what the run's own state says (an independent reading of
// the same run). The tracker's allocations per step: scenario_sim_alloc_test; its cost:
// `hyperdog bench`.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/expect/kinds.hpp"
#include "sim/expect/kinds/peak.hpp"
#include "sim/run/expectations.hpp"
#include "sim/run/runner.hpp"
#include "sim/scenario/expectation_yaml.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

const std::string kModel = std::string("model: ") + HYPERDOG_MODEL + "\n";

// Standing on four paws, joints held by the servo models.
const std::string kStand = kModel +
                           "duration_s: 2\n"
                           "initial:\n"
                           "  drop_m: 0.002\n"
                           "  joints_deg: {\"*_upper_joint\": -45, \"*_lower_joint\": 90}\n";

// Dropped on its side from 35 cm: a fall.
const std::string kTilted = kModel +
                            "duration_s: 1.5\n"
                            "initial:\n"
                            "  base_position_m: [0, 0, 0.35]\n"
                            "  base_rpy_deg: [80, 0, 0]\n"
                            "  joints_deg: {\"*_upper_joint\": -45, \"*_lower_joint\": 90}\n";

// The short-swing trot forward from the gamepad (as scenarios/trot_forward.yaml), the radio
// link lost from 4 s to the end.
const std::string kTrot = kModel +
                          "duration_s: 5.5\n"
                          "initial:\n"
                          "  drop_m: 0.002\n"
                          "gamepad:\n"
                          "  events:\n"
                          "    - {t: 0.5, tap: start}\n"
                          "    - {t: 1.0, tap: y}\n"
                          "    - {t: 1.5, tap: back}\n"
                          "    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}\n"
                          "  link_loss:\n"
                          "    - {from_s: 4.0, to_s: 5.5}\n";

using Results = std::map<std::string, ExpectationResult>;

Results run(const std::string& yaml, const std::string& tag, RunResult* out = nullptr) {
  const Scenario s = parse_scenario(yaml, "expectations_test_" + tag + ".yaml");
  RunOptions o;
  o.out_dir = (fs::temp_directory_path() / ("hyperdog_expectations_test_" + tag)).string();
  o.telemetry_rate_Hz = 10;
  const RunResult r = run_scenario(s, load_model(s.model_path), o);
  Results m;
  for (const ExpectationResult& e : r.expectations) m[e.name] = e;
  EXPECT_EQ(m.size(), s.expectations.size());
  if (out) *out = r;
  return m;
}

std::string all(const Results& r) {
  std::string out;
  for (const auto& [name, e] : r) out += "\n  " + name + (e.passed ? " pass: " : " FAIL: ") + e.reason;
  return out;
}

#define EXPECT_PASS(r, name)                                                 \
  do {                                                                       \
    ASSERT_TRUE((r).count(name)) << name;                                    \
    EXPECT_TRUE((r).at(name).passed) << name << ": " << (r).at(name).reason; \
  } while (0)
#define EXPECT_FAIL(r, name)                                                  \
  do {                                                                        \
    ASSERT_TRUE((r).count(name)) << name;                                     \
    EXPECT_FALSE((r).at(name).passed) << name << ": " << (r).at(name).reason; \
  } while (0)

TEST(Expectations, StandingRobot) {
  RunResult rr;
  const Results r =
      run(kStand +
              "expect:\n"
              "  - no_fall: {}\n"
              "  - max_tilt: {max_deg: 5}\n"
              "  - distance: {max_m: 0.01, name: still}\n"
              "  - distance: {min_m: 0.1, name: must_move}\n"
              "  - distance: {max_m: 0.01, direction_deg: 0, name: still_forward}\n"
              "  - heading_change: {min_deg: -1, max_deg: 1, name: keeps_heading}\n"
              "  - heading_change: {min_deg: 10, name: must_turn}\n"
              "  - height: {min_m: 0.15, max_m: 0.35, from_s: 0.5, name: height_ok}\n"
              "  - height: {min_m: 0.30, name: too_low}\n"
              "  - max_tracking_error: {max_deg: 10, name: tracks}\n"
              "  - max_tracking_error: {max_deg: 0.001, name: tracks_exactly}\n"
              "  - max_paw_compression: {max_m: 0.011, name: paws_ok}\n"

              "  - max_servo_current: {max_A: 5, name: current_ok}\n"
              "  - max_servo_current: {max_A: 0.01, name: current_strict}\n"
              "  - max_stance_slip: {max_m: 0.005, name: no_slip}\n"
              "  - event: {event: standing, within_s: 1, name: stands}\n"
              "  - event: {event: stopped, within_s: 0.01, name: stopped_at_once}\n"
              "  - event: {event: fallen, within_s: 1, name: falls}\n"
              "  - signal: {signal: speed_mps, stat: max, max: 0.05, from_s: 0.5, name: slow}\n"
              "  - signal: {signal: battery_V, stat: mean, min: 100, name: battery_100V}\n"
              "  - signal: {signal: link_z_m, link: FR_paw_link, stat: max, max: 0.03, name: paw_down}\n"
              "  - signal: {signal: link_z_m, link: FR_paw_link, stat: max, min: 0.05, name: paw_lifted}\n",
          "stand", &rr);
  for (const char* n : {"no_fall", "max_tilt", "still", "still_forward", "keeps_heading", "height_ok", "tracks",
                        "paws_ok", "current_ok", "no_slip", "stands", "stopped_at_once", "slow", "paw_down"})
    EXPECT_PASS(r, n);
  for (const char* n :
       {"must_move", "must_turn", "too_low", "tracks_exactly", "current_strict", "falls", "battery_100V", "paw_lifted"})
    EXPECT_FAIL(r, n);
  EXPECT_FALSE(rr.passed);

  // The metrics against the run's own record.
  EXPECT_NEAR(r.at("still").value, rr.distance_m, 1e-12);
  EXPECT_EQ(r.at("still").unit, "m");
  const double z = rr.final_base_pose.translation().z();
  EXPECT_LE(r.at("too_low").value, z + 1e-12);  // min height over the run
  EXPECT_EQ(r.at("too_low").metric, "min height");
  EXPECT_EQ(r.at("stopped_at_once").value, 0.0);  // already at rest at t = 0
  EXPECT_TRUE(std::isnan(r.at("falls").value));
  EXPECT_NE(r.at("must_move").reason.find("< min 0.1 m"), std::string::npos) << r.at("must_move").reason;
  EXPECT_NE(r.at("current_strict").reason.find("> 0.01 A (servo "), std::string::npos) << r.at("current_strict").reason;
  EXPECT_NE(r.at("falls").reason.find("no fallen within 1 s after the start at 0 s"), std::string::npos)
      << r.at("falls").reason;

  // summary.json carries each verdict.
  std::ifstream in(rr.summary_path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("\"name\": \"must_move\""), std::string::npos);
  EXPECT_NE(text.str().find("\"passed\": false"), std::string::npos);
  EXPECT_NE(text.str().find("\"reason\": \"moved "), std::string::npos);
  RecordProperty("results", all(r));
}

TEST(Expectations, DropOntoThePaws) {
  // A 50 cm drop: the landing compresses the paw springs past their preload.
  const Results r = run(kModel +
                            "duration_s: 1.5\n"
                            "initial:\n"
                            "  drop_m: 0.5\n"
                            "  joints_deg: {\"*_upper_joint\": -45, \"*_lower_joint\": 90}\n"
                            "expect:\n"
                            "  - max_paw_compression: {max_m: 0.011, name: paws_ok}\n"
                            "  - max_paw_compression: {max_m: 0.0005, name: paws_strict}\n"
                            "  - max_paw_compression: {max_m: 0.0005, from_s: 1, name: paws_after_landing}\n"
                            "  - no_fall: {}\n"
                            "  - event: {event: standing, within_s: 1.2}\n"
                            "  - signal: {signal: vz_mps, stat: min, max: -1, name: falling_fast}\n"
                            "  - signal: {signal: height_m, stat: max, min: 0.35, to_s: 0.01, name: starts_high}\n",
                        "drop");
  for (const char* n : {"paws_ok", "paws_after_landing", "no_fall", "event", "falling_fast", "starts_high"})
    EXPECT_PASS(r, n);
  EXPECT_FAIL(r, "paws_strict");
  EXPECT_GT(r.at("paws_strict").value, 0.0005);
  EXPECT_LT(r.at("paws_strict").at_s, 0.5);  // at the landing
  EXPECT_NE(r.at("paws_strict").reason.find(" m > 0.0005 m (F"), std::string::npos) << r.at("paws_strict").reason;
  RecordProperty("results", all(r));
}

TEST(Expectations, RobotDroppedOnItsSide) {
  const Results r = run(kTilted +
                            "expect:\n"
                            "  - no_fall: {}\n"
                            "  - no_fall: {tilt_deg: 179, name: base_touches}\n"
                            "  - no_fall: {from_s: 1.4, tilt_deg: 179, name: late_window}\n"
                            "  - max_tilt: {max_deg: 10}\n"
                            "  - max_tilt: {max_deg: 180, name: any_tilt}\n"
                            "  - event: {event: fallen, within_s: 0.001, name: fallen_at_once}\n"
                            "  - event: {event: standing, within_s: 1, name: stands}\n"
                            "  - signal: {signal: roll_deg, stat: max, min: 60, name: rolled}\n"
                            "  - signal: {signal: tilt_deg, stat: final, max: 30, name: upright_at_end}\n",
                        "tilted");
  EXPECT_FAIL(r, "no_fall_1");
  EXPECT_NE(r.at("no_fall_1").reason.find("fell at t = 0 s: tilt 80 deg > 60 deg"), std::string::npos)
      << r.at("no_fall_1").reason;
  EXPECT_FAIL(r, "base_touches");
  EXPECT_NE(r.at("base_touches").reason.find("the base touched the ground"), std::string::npos)
      << r.at("base_touches").reason;
  EXPECT_FAIL(r, "late_window");  // still lying on the ground
  EXPECT_FAIL(r, "max_tilt_1");
  EXPECT_GE(r.at("max_tilt_1").value, 80.0 - 1e-9);
  EXPECT_NE(r.at("max_tilt_1").reason.find(" deg > 10 deg (at t = "), std::string::npos) << r.at("max_tilt_1").reason;
  EXPECT_PASS(r, "any_tilt");
  EXPECT_PASS(r, "fallen_at_once");
  EXPECT_FAIL(r, "stands");
  EXPECT_PASS(r, "rolled");
  EXPECT_FAIL(r, "upright_at_end");
  RecordProperty("results", all(r));
}

TEST(Expectations, TrotAndLinkLoss) {
  RunResult rr;
  const Results r = run(kTrot +
                            "expect:\n"
                            "  - no_fall: {}\n"
                            "  - distance: {min_m: 0.1, direction_deg: 0, from_s: 2, to_s: 4, name: forward}\n"
                            "  - distance: {min_m: 0.1, direction_deg: 180, from_s: 2, to_s: 4, name: backward}\n"
                            "  - distance: {max_m: 0.05, from_s: 2, to_s: 4, name: stays}\n"
                            "  - heading_change: {min_deg: -30, max_deg: 30}\n"
                            "  - max_stance_slip: {max_m: 0.03, to_s: 4, name: slip_ok}\n"
                            "  - max_stance_slip: {max_m: 0.000001, name: slip_strict}\n"
                            "  - max_tracking_error: {max_deg: 0.01, name: tracks_exactly}\n"
                            "  - event: {event: walking, within_s: 1, after: 1.5, name: walks}\n"
                            "  - event: {event: walking, within_s: 1, after: 0.2, to_s: 0.6, name: walks_early}\n"
                            "  - event: {event: stopped, within_s: 1.2, after: link_loss, name: stops}\n"
                            "  - event: {event: stopped, within_s: 0.01, after: link_loss, name: stops_at_once}\n"
                            "  - event: {event: link_hold, within_s: 0.6, after: link_loss, name: holds}\n"
                            "  - event: {event: failsafe, within_s: 0.01, after: link_loss, name: failsafe_at_once}\n"
                            "  - event: {event: not_walking, within_s: 1, after: link_loss, name: gait_stops}\n"
                            "  - signal: {signal: cmd_vx_mps, stat: max, min: 0.05, name: commanded}\n"
                            "  - signal: {signal: vx_mps, stat: mean, min: 0.05, from_s: 2.5, to_s: 4, name: speed}\n",
                        "trot", &rr);
  for (const char* n : {"no_fall", "forward", "heading_change", "slip_ok", "walks", "stops", "holds", "gait_stops",
                        "commanded", "speed"})
    EXPECT_PASS(r, n);
  for (const char* n :
       {"backward", "stays", "slip_strict", "tracks_exactly", "walks_early", "stops_at_once", "failsafe_at_once"})
    EXPECT_FAIL(r, n);
  // The link-hold failsafe engages link_hold_us (0.5 s) after the last message.
  EXPECT_NEAR(r.at("holds").value, 0.5, 0.06) << r.at("holds").reason;
  // Stopping: the gait ends first, the base comes to rest (held 0.3 s) after it.
  EXPECT_GT(r.at("stops").value, r.at("gait_stops").value) << r.at("stops").reason;
  EXPECT_NE(r.at("stops_at_once").reason.find("s after link loss at 4 s (later than 0.01 s)"), std::string::npos)
      << r.at("stops_at_once").reason;
  EXPECT_NEAR(r.at("forward").value + r.at("backward").value, 0.0, 1e-12);
  EXPECT_GT(r.at("slip_strict").value, 0.0);
  EXPECT_GE(r.at("slip_strict").value, rr.max_slip_m - 1e-12);  // completed phases are part of it
  RecordProperty("results", all(r));
}

// failed_so_far(), the live verdict (the video HUD's FAIL): settled failures only.
std::vector<std::pair<double, bool>> live_verdicts(const std::string& yaml, const std::string& tag) {
  const Scenario s = parse_scenario(yaml, "expectations_test_" + tag + ".yaml");
  RunOptions o;
  o.out_dir = (fs::temp_directory_path() / ("hyperdog_expectations_test_" + tag)).string();
  std::vector<std::pair<double, bool>> seen;
  o.observer = [&](const ScenarioSim& sim, int64_t steps, const ExpectationTracker& e) {
    if (steps % 100 == 0) seen.emplace_back(sim.world().time_s(), e.failed_so_far());
  };
  run_scenario(s, load_model(s.model_path), o);
  return seen;
}

TEST(Expectations, LiveVerdictFailsOnlyOnceSettled) {
  // Standing: a minimum distance not yet reached is not a failure before the window ends.
  const auto standing = live_verdicts(kStand + "gamepad:\n  events:\n    - {t: 0.1, tap: start}\n" +
                                          "expect:\n"
                                          "  - distance: {min_m: 0.1}\n"
                                          "  - event: {event: walking, within_s: 1.0}\n",
                                      "live_standing");
  ASSERT_FALSE(standing.empty());
  for (const auto& [t, failed] : standing) EXPECT_EQ(failed, t > 1.0 + 1e-9) << "t = " << t;  // the event's deadline
  // Tilted from the start: max_tilt fails at once.
  const auto tilted = live_verdicts(kTilted + "expect:\n  - max_tilt: {max_deg: 10}\n", "live_tilted");
  ASSERT_FALSE(tilted.empty());
  EXPECT_TRUE(tilted.front().second);
}

TEST(Expectations, PdHoldTrackingError) {
  const Results r = run("model: {file: " HYPERDOG_MODEL
                        ", actuator_models: false}\n"
                        "duration_s: 1\n"
                        "initial:\n"
                        "  drop_m: 0.002\n"
                        "  joints_deg: {\"*_upper_joint\": -45, \"*_lower_joint\": 90}\n"
                        "expect:\n"
                        "  - max_tracking_error: {max_deg: 10, name: tracks}\n"
                        "  - max_tracking_error: {max_deg: 0.0001, name: tracks_exactly}\n",
                        "pd");
  EXPECT_PASS(r, "tracks");
  EXPECT_FAIL(r, "tracks_exactly");
  EXPECT_NE(r.at("tracks_exactly").reason.find("(joint "), std::string::npos) << r.at("tracks_exactly").reason;
  RecordProperty("results", all(r));
}

TEST(Expectations, UnmeasurableExpectationNamesFileAndLine) {
  Scenario s =
      parse_scenario("model: {file: " HYPERDOG_MODEL ", actuator_models: false}\nduration_s: 0.1\n", "pd.yaml");
  Expectation e;
  e.kind = find_expectation_kind("max_servo_current");
  e.name = "current";
  e.params = std::make_shared<MaxParams>(1.0);
  e.to_s = 0.1;
  e.line = 7;
  s.expectations.push_back(e);
  const LoadedModel m = load_model(s.model_path);
  ScenarioSim sim(s, m);
  try {
    ExpectationTracker t(s, sim);
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& err) {
    EXPECT_NE(std::string(err.what())
                  .find("pd.yaml:7: expectation 'current' (max_servo_current) needs the twin's actuator models"),
              std::string::npos)
        << err.what();
  }
}

// A kind is one ExpectationKind row: this one, `max_speed`, lives in the test alone. Parsed
// with the bundled kinds plus it, and run by the tracker, it gets its name, keys, errors,
// window, live verdict and result without anything else knowing about it.
class MaxSpeedMonitor final : public PeakMonitor {
 public:
  using PeakMonitor::PeakMonitor;
  void observe(const Observation& o) override {
    if (in_window(o)) hi_.offer(o.speed_mps, o.t_s, 0);
  }
  ExpectationResult result() const override { return peak_result("max speed", "m/s", {}); }
};
constexpr const char* kMaxSpeedKeys[] = {"max_mps"};
const ExpectationKind kMaxSpeedKind = {
    "max_speed", kMaxSpeedKeys, [](KindReader& r) { return parse_max(r, "max_mps"); },
    [](const Expectation& e, const RunSetup& run, ObservationNeeds&) -> std::unique_ptr<ExpectationMonitor> {
      return std::make_unique<MaxSpeedMonitor>(e, run);
    }};

TEST(Expectations, AKindIsOneRow) {
  std::vector<const ExpectationKind*> kinds(expectation_kinds().begin(), expectation_kinds().end());
  kinds.push_back(&kMaxSpeedKind);
  Scenario s = parse_scenario(kTrot, "one_row.yaml");
  const auto read = [&](const std::string& expect) {
    YamlMap top(YAML::Load(expect), "one_row.yaml", "");
    read_expectations(top, s, kinds);
  };
  try {
    read("expect:\n  - max_speed: {max_mps: 1, max_m: 2}\n");
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("one_row.yaml:2: key 'expect[0].max_speed.max_m': unknown key (max_speed "
                                         "takes name, from_s, to_s, max_mps)"),
              std::string::npos)
        << e.what();
  }
  read("expect:\n  - max_speed: {max_mps: 0.5}\n  - max_speed: {max_mps: 0.1, from_s: 2}\n  - no_fall: {}\n");
  ASSERT_EQ(s.expectations.size(), 3u);
  EXPECT_EQ(s.expectations[1].name, "max_speed_2");

  // The run, against the speed the robot reports (an independent reading of the same run).
  const LoadedModel m = load_model(s.model_path);
  ScenarioSim sim(s, m);
  StanceSlip slip(sim.model(), sim.feet().links);
  ExpectationTracker tracker(s, sim);
  double max_speed_mps = 0.0, at_s = 0.0;
  bool failed_live = false;
  while (sim.world().steps() < std::llround(s.duration_s / s.timestep_s)) {
    sim.step();
    slip.update(sim.robot(), s.timestep_s);
    tracker.update(sim, slip);
    const double v = sim.robot().base_linear_velocity().head<2>().norm();
    if (v > max_speed_mps) {
      max_speed_mps = v;
      at_s = sim.world().time_s();
    }
    if (sim.world().steps() % 100 == 0) failed_live = failed_live || tracker.failed_so_far();
  }
  const std::vector<ExpectationResult> r = tracker.results();
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].kind, "max_speed");
  EXPECT_EQ(r[0].value, max_speed_mps);
  EXPECT_NEAR(r[0].at_s, at_s, 1e-9);
  EXPECT_TRUE(r[0].passed) << r[0].reason;
  EXPECT_FALSE(r[1].passed) << r[1].reason;  // the trot is faster than 0.1 m/s
  EXPECT_EQ(r[1].reason.rfind("max speed ", 0), 0u) << r[1].reason;
  EXPECT_NE(r[1].reason.find(" m/s > 0.1 m/s (at t = "), std::string::npos) << r[1].reason;
  EXPECT_NE(r[1].reason.find(") over [2, 5.5] s"), std::string::npos) << r[1].reason;
  EXPECT_TRUE(failed_live);
  EXPECT_TRUE(r[2].passed) << r[2].reason;
}

}  // namespace
}  // namespace hyperdog::sim
