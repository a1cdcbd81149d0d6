// Firmware-in-the-loop: the host-built firmware driving the twin through the emulated
// PCA9685, ADC, IMU chips and the framed gamepad link gives the in-process controller's
// outcome; outputs stay off until the first frame; a link loss engages its failsafe.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "sim/app/firmware_loop.hpp"
#include "sim/run/runner.hpp"
#include "sim/run/scenario_sim.hpp"

#ifndef HYPERDOG_SCENARIO_DIR
#error "HYPERDOG_SCENARIO_DIR must name scenarios/"
#endif

namespace hyperdog::sim {
namespace {

using controller::FailsafeState;

Scenario trot() {
  return load_scenario(HYPERDOG_SCENARIO_DIR "/trot_forward.yaml");
}

// A time as a whole number of physics steps.
int64_t steps_of(const Scenario& s, double t_s) {
  return std::llround(t_s / s.timestep_s);
}

// One base sample.
struct BaseSample {
  Eigen::Vector3d p_m;  // position, world [m]
  double yaw_rad;
  double tilt_rad;  // angle between body z and world z
};

BaseSample sample(const ScenarioSim& sim) {
  const Eigen::Isometry3d pose = sim.robot().base_pose();
  const Eigen::Matrix3d r = pose.linear();
  return {pose.translation(), std::atan2(r(1, 0), r(0, 0)), std::acos(std::clamp(r(2, 2), -1.0, 1.0))};
}

// The base trajectory every 10 ms over the whole scenario; with the firmware, its own servo
// protection on (the thermal model) and checked never to cut a servo off.
std::vector<BaseSample> trajectory(const Scenario& s, bool firmware_in_loop) {
  const LoadedModel model = load_model(s.model_path);
  ScenarioSim sim(s, model, firmware_in_loop ? sim::firmware_in_loop() : ExternalControllerFactory{});
  std::vector<BaseSample> out{sample(sim)};
  const int64_t every = steps_of(s, 0.010), total = steps_of(s, s.duration_s);
  for (int64_t k = 1; k <= total; ++k) {
    sim.step();
    if (k % every == 0) out.push_back(sample(sim));
  }
  if (firmware_in_loop) {
    // The firmware really ran the loop: every tick, every frame accepted, every chip there.
    const firmware::FirmwareStatus& st = firmware_of(sim)->status();
    EXPECT_EQ(st.ticks, static_cast<uint32_t>(total));
    EXPECT_EQ(st.link.frames_ok, static_cast<uint32_t>(std::llround(s.duration_s * s.gamepad.rate_Hz)));
    EXPECT_EQ(st.link.crc_errors + st.link.format_errors + st.link.replayed, 0u);
    EXPECT_EQ(st.i2c_errors, 0u);
    EXPECT_TRUE(st.imu.mpu && st.imu.mag && st.imu.baro);
    EXPECT_EQ(st.pwm_writes, static_cast<uint32_t>(total / 20 * kNumLegs));
    EXPECT_EQ(firmware_of(sim)->firmware().config().protection.mode, firmware::ProtectionMode::kThermal);
    EXPECT_EQ(st.current_faults, 0u);
  }
  return out;
}

double yaw_diff(const BaseSample& a, const BaseSample& b) {
  return std::abs(std::remainder(a.yaw_rad - b.yaw_rad, 2 * std::numbers::pi));
}

// Horizontal path length [m].
double path_m(const std::vector<BaseSample>& t) {
  double d = 0;
  for (size_t i = 1; i < t.size(); ++i) d += (t[i].p_m - t[i - 1].p_m).head<2>().norm();
  return d;
}

TEST(FirmwareInLoop, TrotMatchesTheInProcessController) {
  // The firmware with its protection on: the thermal model never cuts a trotting servo off.
  const Scenario s = trot();
  const std::vector<BaseSample> a = trajectory(s, false), b = trajectory(s, true);
  ASSERT_EQ(a.size(), b.size());

  // Drop, stand-up and gait selection (t < 1.5 s, before the gait starts), sample by sample:
  // differences are the 3 ms PWM phase at t = 0, the firmware's complementary filter vs the
  // twin's attitude (levelling feedback on), current ADC steps (contact estimate only).
  double early_m = 0, early_rad = 0;
  for (size_t i = 0; i < 150; ++i) {
    early_m = std::max(early_m, (a[i].p_m - b[i].p_m).norm());
    early_rad = std::max({early_rad, std::abs(a[i].tilt_rad - b[i].tilt_rad), yaw_diff(a[i], b[i])});
  }
  EXPECT_LT(early_m, 0.002);
  EXPECT_LT(early_rad, 0.010);

  // The whole trot, sample by sample. Heading and position drift with the paws' slip, and
  // the twin's trot is sensitive to any perturbation at that level (in-process alone: IMU
  // noise seed 2 moves the path by 5.5 cm / 0.15 rad, ten seeds spread +-0.10 m / +-0.27 rad
  // about their mean, the PWM frame 3 ms later 0.13 m / 0.47 rad), so xy and yaw bounds are that
  // scale; height and tilt (gait, posture, no fall) are tight.
  double max_xy = 0, max_z = 0, max_yaw = 0, max_tilt = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    max_xy = std::max(max_xy, (a[i].p_m - b[i].p_m).head<2>().norm());
    max_z = std::max(max_z, std::abs(a[i].p_m.z() - b[i].p_m.z()));
    max_yaw = std::max(max_yaw, yaw_diff(a[i], b[i]));
    max_tilt = std::max(max_tilt, std::abs(a[i].tilt_rad - b[i].tilt_rad));
  }
  EXPECT_LT(max_z, 0.015);
  EXPECT_LT(max_tilt, 0.2);
  EXPECT_LT(max_xy, 0.30);
  EXPECT_LT(max_yaw, 0.75);

  // Outcome: the same gait at the same speed and height.
  const double path_a = path_m(a), path_b = path_m(b);
  EXPECT_NEAR(path_b / path_a, 1.0, 0.05);
  double z_a = 0, z_b = 0;  // mean height while trotting (3..8 s)
  for (size_t i = 300; i < 800; ++i) {
    z_a += a[i].p_m.z() / 500;
    z_b += b[i].p_m.z() / 500;
  }
  EXPECT_NEAR(z_a, z_b, 0.002);
  const double fwd_a = a.back().p_m.x() - a.front().p_m.x(), fwd_b = b.back().p_m.x() - b.front().p_m.x();
  EXPECT_GT(fwd_a, 0.5);
  EXPECT_NEAR(fwd_b, fwd_a, 0.15);
  std::printf(
      "t < 1.5 s: max |dp| %.2f mm, %.1f mrad; whole run: |dxy| %.3f m, |dz| %.1f mm, |dyaw| %.3f rad, "
      "|dtilt| %.3f rad; path %.3f / %.3f m; mean z %.4f / %.4f m; forward %.3f / %.3f m\n",
      early_m * 1e3, early_rad * 1e3, max_xy, max_z * 1e3, max_yaw, max_tilt, path_a, path_b, z_a, z_b, fwd_a, fwd_b);
}

TEST(FirmwareInLoop, TrueServoCurrentsReachTheFirmwaresThermalModel) {
  // The twin's true currents travel through the ADC codes into the firmware's thermal model.
  // The oracle: the same first-order model in double precision on the currents fed at each
  // tick (the ADC's 4.9 mA steps are the difference).
  Scenario s = trot();
  s.duration_s = 6.0;
  const LoadedModel model = load_model(s.model_path);
  ScenarioSim sim(s, model, firmware_in_loop());
  const firmware::ServoProtectionParams& p = firmware_of(sim)->firmware().config().protection;
  std::array<double, kNumServos> heat{};
  double hottest = 0.0;
  for (int64_t k = 0; k < steps_of(s, s.duration_s); ++k) {
    const TwinReadout& r = sim.twin()->readout();  // what this step's tick reads
    for (int c = 0; c < kNumServos; ++c)
      if (k > 0) heat[c] += 1e-3 / p.thermal_time_constant_s * (r.current_A[c] * r.current_A[c] - heat[c]);
    sim.step();
  }
  const firmware::FirmwareStatus& st = firmware_of(sim)->status();
  for (int c = 0; c < kNumServos; ++c) {
    EXPECT_NEAR(st.servo_heat_A2[c], heat[c], 0.01 + 0.01 * heat[c]) << c;
    hottest = std::max(hottest, heat[c]);
  }
  EXPECT_GT(hottest, 0.3);  // the front knees work
  EXPECT_EQ(st.current_faults, 0u);
  EXPECT_NEAR(firmware_of(sim)->protection().thermal_load_max, hottest / firmware::thermal_trip_level_A2(p), 0.01);
}

TEST(FirmwareInLoop, TrueServoCurrentsTripTheInstantLatch) {
  // The instantaneous rule (2.5 A for 100 ms) on the same currents. The oracle: a channel
  // trips when the current fed at each tick stays over 2.5 A for 100 ms; the front knees do
  // at every stance, so the rule cannot let the robot trot.
  Scenario s = trot();
  s.duration_s = 4.0;
  const LoadedModel model = load_model(s.model_path);
  ScenarioSim sim(s, model, firmware_in_loop());
  firmware::ServoProtectionParams lim;
  lim.mode = firmware::ProtectionMode::kInstantLatch;
  firmware_of(sim)->set_protection(lim);
  std::array<int64_t, kNumServos> over_since{}, expected_trip{};
  over_since.fill(-1);
  expected_trip.fill(-1);
  std::array<int64_t, kNumServos> tripped{};
  tripped.fill(-1);
  for (int64_t k = 0; k < steps_of(s, s.duration_s); ++k) {
    const TwinReadout& r = sim.twin()->readout();  // what this step's tick reads
    for (int c = 0; c < kNumServos; ++c) {
      const bool over = std::abs(r.current_A[c]) > lim.latch_limit_A;
      if (!over)
        over_since[c] = -1;
      else if (over_since[c] < 0)
        over_since[c] = k;
      if (expected_trip[c] < 0 && over_since[c] >= 0 && k - over_since[c] >= lim.latch_time_us / 1000)
        expected_trip[c] = k;
    }
    sim.step();
    for (int c = 0; c < kNumServos; ++c)
      if (tripped[c] < 0 && (firmware_of(sim)->status().current_faults >> c & 1)) tripped[c] = k;
  }
  for (int c = 0; c < kNumServos; ++c) {
    // Near 2.5 A the ADC's 4.9 mA steps can move the trip by a tick or two.
    if (expected_trip[c] < 0) {
      EXPECT_LT(tripped[c], 0) << c;
    } else {
      EXPECT_NEAR(static_cast<double>(tripped[c]), static_cast<double>(expected_trip[c]), 2.0) << c;
    }
  }
  EXPECT_NE(firmware_of(sim)->status().current_faults, 0u);
}

TEST(FirmwareInLoop, OutputsStayOffUntilTheFirstFrame) {
  // No link for the first 0.5 s: the firmware keeps every channel full-off (servos limp).
  Scenario s = trot();
  s.gamepad.link_loss.push_back({0.0, 0.5});
  const LoadedModel model = load_model(s.model_path);
  ScenarioSim sim(s, model, firmware_in_loop());
  const FirmwareInLoop& fil = *firmware_of(sim);
  const int64_t first_frame = steps_of(s, 0.5);
  for (int64_t k = 0; k < first_frame; ++k) {
    sim.step();
    ASSERT_FALSE(fil.status().armed) << "step " << k;
    for (int c = 0; c < kNumServos; ++c) {
      ASSERT_EQ(fil.pulses()[c], 0.0f) << "step " << k << " channel " << c;
      ASSERT_EQ(sim.twin()->readout().pulse_us[c], 0.0) << "step " << k << " channel " << c;
    }
  }
  // The first frame arms it; its 20 ms refresh writes the four legs in ticks 0..3, and the
  // twin's PWM frame after the last one drives every servo.
  sim.step();
  EXPECT_TRUE(fil.status().armed);
  EXPECT_EQ(fil.status().link.frames_ok, 1u);
  for (int i = 0; i < kNumLegs - 1; ++i) sim.step();
  for (int c = 0; c < kNumServos; ++c) {
    EXPECT_GT(fil.pulses()[c], 500.0f) << c;
    EXPECT_LT(fil.pulses()[c], 2500.0f) << c;
    EXPECT_NEAR(sim.twin()->readout().pulse_us[c], fil.pulses()[c], 1e-3) << c;  // same PCA9685 count
  }
}

TEST(FirmwareInLoop, LinkLossEngagesTheFirmwaresFailsafe) {
  // Link down from 3 s to 6 s while trotting: hold after 0.5 s of silence, lost after 2 s;
  // the in-process controller is the oracle for when.
  Scenario s = trot();
  s.duration_s = 7.0;
  s.gamepad.link_loss.push_back({3.0, 6.0});
  const LoadedModel model = load_model(s.model_path);
  ScenarioSim fw(s, model, firmware_in_loop()), ref(s, model);
  const FirmwareInLoop& fil = *firmware_of(fw);
  uint32_t frames_before = 0;
  bool saw_hold = false, saw_lost = false;
  for (int64_t tick_ms = 0; tick_ms < 7000; ++tick_ms) {  // one step = one tick at tick_ms
    fw.step();
    ref.step();
    const FailsafeState f = fw.controller_output()->failsafe, r = ref.controller_output()->failsafe;
    ASSERT_EQ(f, fil.output().failsafe);
    saw_hold = saw_hold || f == FailsafeState::kLinkHold;
    saw_lost = saw_lost || f == FailsafeState::kLinkLost;
    // During the window no frame is accepted; the outputs stay on (the failsafe holds the pose).
    if (tick_ms == 2999) frames_before = fil.status().link.frames_ok;
    if (tick_ms >= 3000 && tick_ms < 6000) {
      ASSERT_EQ(fil.status().link.frames_ok, frames_before) << tick_ms;
      ASSERT_TRUE(fil.status().outputs_on) << tick_ms;
    }
    // The in-process controller's failsafe, except when the link returns: after 2 s of silence
    // the firmware's decoder takes the second of two consecutive frames (link_protocol.hpp),
    // one 50 ms message period after the in-process controller got its first.
    if (tick_ms < 6000 || tick_ms >= 6050) {
      ASSERT_EQ(f, r) << tick_ms;
    } else {
      ASSERT_EQ(f, FailsafeState::kLinkLost) << tick_ms;
    }
  }
  EXPECT_TRUE(saw_hold);
  EXPECT_TRUE(saw_lost);
  EXPECT_EQ(fw.controller_output()->failsafe, FailsafeState::kNormal);
  EXPECT_EQ(fil.status().link.replayed, 1u);  // the first frame after the silence
}

// The firmware in the loop with servo protection `p`.
ExternalControllerFactory firmware_with(const firmware::ServoProtectionParams& p) {
  return [p](const controller::ControllerParams& params, const TwinParams& twin) {
    auto fw = std::make_unique<FirmwareInLoop>(params, twin);
    fw->set_protection(p);
    return std::unique_ptr<ExternalController>(std::move(fw));
  };
}

// The instantaneous latch at `limit_A` for 100 ms.
firmware::ServoProtectionParams instant_latch(float limit_A = 2.5f) {
  firmware::ServoProtectionParams p;
  p.mode = firmware::ProtectionMode::kInstantLatch;
  p.latch_limit_A = limit_A;
  return p;
}

firmware::ServoProtectionParams protection_off() {
  firmware::ServoProtectionParams p;
  p.mode = firmware::ProtectionMode::kOff;
  return p;
}

namespace fs = std::filesystem;

// A run's telemetry: the header's columns and the rows.
struct Csv {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
  }
};
Csv read_csv(const fs::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line, cell;
  std::getline(in, line);
  for (std::istringstream h(line); std::getline(h, cell, ',');) c.columns.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::istringstream r(line); std::getline(r, cell, ',');) row.push_back(std::stod(cell));
    c.rows.push_back(std::move(row));
  }
  return c;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// A run of `s` through the run loop with the firmware's servo protection `p`, into a fresh
// folder.
RunResult firmware_run(const Scenario& s, const std::string& tag, const firmware::ServoProtectionParams& p) {
  const LoadedModel model = load_model(s.model_path);
  RunOptions o;
  o.out_dir = (fs::temp_directory_path() / ("hyperdog_firmware_loop_test_" + tag)).string();
  fs::remove_all(o.out_dir);
  o.telemetry_rate_Hz = 100.0;
  o.external_controller = firmware_with(p);
  return run_scenario(s, model, o);
}

// A 3 s trot run with the firmware's protection `p`.
RunResult trot_run(const std::string& tag, const firmware::ServoProtectionParams& p) {
  Scenario s = trot();
  s.duration_s = 3.0;
  return firmware_run(s, tag, p);
}

// The named expectation's result in a run.
const ExpectationResult& expectation(const RunResult& r, const std::string& name) {
  for (const ExpectationResult& e : r.expectations)
    if (e.name == name) return e;
  ADD_FAILURE() << "no expectation " << name;
  static const ExpectationResult none{};
  return none;
}

TEST(FirmwareInLoop, ACurrentLatchIsAnEventInTelemetrySummaryAndResult) {
  // The instantaneous latch at 1 A: the loaded servos exceed it within the first second.
  const RunResult r = trot_run("latch", instant_latch(1.0f));
  ASSERT_FALSE(r.events.empty());
  const ProtectionEvent& first = r.events.front();
  EXPECT_EQ(first.kind, "current_latch");
  ASSERT_GE(first.servo, 0);
  EXPECT_TRUE(first.channel.find("_joint") != std::string::npos) << first.channel;  // the servo's joint
  EXPECT_NE(first.message().find("firmware cut off " + first.channel), std::string::npos) << first.message();
  EXPECT_NE(first.detail.find("above 1 A for 100 ms"), std::string::npos) << first.detail;

  // summary.json: the same events, in time order.
  const nlohmann::json summary = read_json(r.summary_path);
  const nlohmann::json& events = summary.at("events");
  ASSERT_EQ(events.size(), r.events.size());
  double t_prev = 0.0;
  uint16_t latched = 0;
  for (size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].at("kind"), r.events[i].kind);
    EXPECT_DOUBLE_EQ(events[i].at("t_s").get<double>(), r.events[i].t_s);
    EXPECT_GE(r.events[i].t_s, t_prev);
    t_prev = r.events[i].t_s;
    if (r.events[i].kind == "current_latch") {
      EXPECT_EQ(events[i].at("channel"), r.events[i].channel);
      latched |= static_cast<uint16_t>(1u << r.events[i].servo);
    }
  }

  // Telemetry: the latch mask is 0 before the first event and has its bit from the first
  // sample at or after it (every 10 ms); at the end it holds every latched channel.
  const Csv csv = read_csv(r.telemetry_path);
  const int mask = csv.column("fw_current_latched");
  ASSERT_GE(mask, 0);
  ASSERT_GE(csv.column("fw_rejected_commands"), 0);
  ASSERT_GE(csv.column("fw_watchdog_resets"), 0);
  bool seen = false;
  for (const std::vector<double>& row : csv.rows) {
    const double t = row[0];
    const auto m = static_cast<uint16_t>(row[mask]);
    if (t < first.t_s - 1e-9) {
      ASSERT_EQ(m, 0u) << "t = " << t;
    } else {
      ASSERT_NE(m & (1u << first.servo), 0u) << "t = " << t;
      if (!seen) {
        EXPECT_LT(t - first.t_s, 0.010 + 1e-9);
      }
      seen = true;
    }
  }
  EXPECT_TRUE(seen);
  EXPECT_EQ(static_cast<uint16_t>(csv.rows.back()[mask]), latched);
}

TEST(FirmwareInLoop, NoCutOffWhileTrottingWithTheThermalModel) {
  // The same run with the firmware's own protection: no cut-off event, the mask stays 0.
  const RunResult r = trot_run("no_latch", firmware::ServoProtectionParams{});
  for (const ProtectionEvent& e : r.events) EXPECT_NE(e.kind, "current_latch") << e.message();
  const Csv csv = read_csv(r.telemetry_path);
  const int mask = csv.column("fw_current_latched");
  ASSERT_GE(mask, 0);
  for (const std::vector<double>& row : csv.rows) ASSERT_EQ(row[mask], 0.0) << "t = " << row[0];
  EXPECT_TRUE(read_json(r.summary_path).at("events").empty() || r.events.front().kind != "current_latch");
}

TEST(FirmwareInLoop, TheBundledTrotPassesWithTheThermalModelAndFailsWithTheInstantLatch) {
  // trot_forward.yaml whole, firmware in the loop: with its thermal protection every
  // expectation passes and no servo is cut off; with the instantaneous 2.5 A / 100 ms latch
  // the front knees are cut off while trotting and the run fails.
  const Scenario s = trot();
  const RunResult on = firmware_run(s, "trot_thermal", firmware::ServoProtectionParams{});
  EXPECT_TRUE(on.passed);
  for (const ExpectationResult& e : on.expectations) EXPECT_TRUE(e.passed) << e.name << ": " << e.reason;
  for (const ProtectionEvent& e : on.events) EXPECT_NE(e.kind, "current_latch") << e.message();
  const RunResult old = firmware_run(s, "trot_latch", instant_latch());
  EXPECT_FALSE(old.passed);
  int cut = 0;
  for (const ProtectionEvent& e : old.events) cut += e.kind == "current_latch";
  EXPECT_GE(cut, 2);
}

TEST(FirmwareInLoop, AJammedServoIsCutOffByTheThermalModelAndNotWithoutIt) {
  // scenarios/firmware/servo_jam_cutoff.yaml: the FR knee jams at 2 s, the body is raised at
  // 2.5 s, the stalled motor draws its stall current. With protection on the firmware cuts
  // that channel off (one event, channel 2) within the documented time and the expectation on
  // the servo currents after it passes; with protection off the stall goes on and it fails.
  const Scenario s = load_scenario(HYPERDOG_SCENARIO_DIR "/firmware/servo_jam_cutoff.yaml");
  const RunResult on = firmware_run(s, "jam_thermal", firmware::ServoProtectionParams{});
  for (const ExpectationResult& e : on.expectations) EXPECT_TRUE(e.passed) << e.name << ": " << e.reason;
  std::vector<const ProtectionEvent*> cuts;
  for (const ProtectionEvent& e : on.events)
    if (e.kind == "current_latch") cuts.push_back(&e);
  ASSERT_EQ(cuts.size(), 1u);
  EXPECT_EQ(cuts[0]->servo, 2);
  EXPECT_EQ(cuts[0]->channel, "FR_lower_joint");
  // The position loop drives the jammed motor at its stall current from the raise on (5.6 A
  // at the sagging supply): cut off between the model's times for 5.8 A and 5.4 A from cold.
  const firmware::ServoProtectionParams p;
  EXPECT_GT(cuts[0]->t_s, 2.5 + firmware::thermal_cutoff_time_s(p, 5.8f));
  EXPECT_LT(cuts[0]->t_s, 2.8 + firmware::thermal_cutoff_time_s(p, 5.4f));
  std::printf("jammed FR knee cut off at t = %.3f s\n", cuts[0]->t_s);

  const RunResult off = firmware_run(s, "jam_off", protection_off());
  EXPECT_FALSE(expectation(off, "stall_cut_off").passed);
  for (const ProtectionEvent& e : off.events) EXPECT_NE(e.kind, "current_latch") << e.message();
}

TEST(FirmwareInLoop, AMissedWatchdogRefreshIsCounted) {
  // Ticks every 1 ms refresh the watchdog (50 ms timeout); a tick 60 ms after the last one
  // finds it expired: a real MCU would have reset.
  Scenario s = trot();
  s.duration_s = 0.2;
  const LoadedModel model = load_model(s.model_path);
  ScenarioSim sim(s, model, firmware_in_loop());
  FirmwareInLoop& fil = *firmware_of(sim);
  for (int k = 0; k < 100; ++k) sim.step();
  EXPECT_EQ(fil.protection().watchdog_resets, 0u);
  ProtectionEvents events(sim);
  fil.tick(100000 + 60000, false, {}, *sim.twin(), sim.robot());
  EXPECT_EQ(fil.protection().watchdog_resets, 1u);
  events.update(sim);
  ASSERT_EQ(events.events().size(), 1u);
  EXPECT_EQ(events.events()[0].kind, "watchdog_reset");
  // Back on time: no further expiry.
  fil.tick(100000 + 61000, false, {}, *sim.twin(), sim.robot());
  EXPECT_EQ(fil.protection().watchdog_resets, 1u);
}

TEST(FirmwareInLoop, FailsafesAreEventsWithTheFirmwareAndInProcess) {
  // Link down from 3 s on: link hold 0.5 s later, link lost 2 s later, in either drive; the
  // in-process run's telemetry has no firmware columns.
  Scenario s = trot();
  s.duration_s = 5.5;
  s.gamepad.link_loss.push_back({3.0, 10.0});
  const LoadedModel model = load_model(s.model_path);
  for (const bool firmware : {false, true}) {
    RunOptions o;
    o.out_dir =
        (fs::temp_directory_path() / ("hyperdog_firmware_loop_test_failsafe" + std::to_string(firmware))).string();
    fs::remove_all(o.out_dir);
    if (firmware) o.external_controller = firmware_in_loop();
    const RunResult r = run_scenario(s, model, o);
    std::vector<std::string> kinds;
    for (const ProtectionEvent& e : r.events) kinds.push_back(e.kind);
    ASSERT_EQ(kinds, (std::vector<std::string>{"link_hold", "link_lost"})) << firmware;
    EXPECT_NEAR(r.events[0].t_s, 3.5, 0.06) << firmware;
    EXPECT_NEAR(r.events[1].t_s, 5.0, 0.06) << firmware;
    EXPECT_EQ(read_csv(r.telemetry_path).column("fw_current_latched") >= 0, firmware);
  }
}

TEST(FirmwareInLoop, NeedsTheControllerDrive) {
  const Scenario s = load_scenario(HYPERDOG_SCENARIO_DIR "/stand_hold.yaml");
  const LoadedModel model = load_model(s.model_path);
  EXPECT_THROW(ScenarioSim(s, model, firmware_in_loop()), ScenarioError);
  EXPECT_NO_THROW(ScenarioSim(s, model));
}

}  // namespace
}  // namespace hyperdog::sim
