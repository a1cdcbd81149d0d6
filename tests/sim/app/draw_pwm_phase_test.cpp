// `--draw-pwm-phase` (run and suite): a controller-drive scenario gets the PWM frame's phase
// drawn from the run's seed over the whole 20 ms frame, exactly as the scenario's own
// `randomize: {pwm_phase_ms: [0, 19]}` would draw it; a scenario with its own range keeps it,
// a hold drive is left alone, without the option nothing changes, and the firmware in the loop
// (which sets its own phase) refuses it.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "sim/run/randomize.hpp"
#include "sim/scenario/scenario.hpp"
#include "tests/common/run_command.hpp"
#include "tests/common/test_files.hpp"

namespace {

using hyperdog::test::read_file;

namespace fs = std::filesystem;
using hyperdog::sim::ScenarioOverrides;
using Result = hyperdog::test::CommandResult;

Result run(const std::string& args) {
  return hyperdog::test::run_command(std::string(HYPERDOG_BIN) + " " + args);
}

fs::path temp_dir(const std::string& name) {
  return hyperdog::test::fresh_temp_dir("hyperdog_draw_pwm_phase_test_" + name);
}

// Standing up and trotting briefly on the controller; `extra` is appended (a randomize section).
std::string trot(const std::string& extra = "") {
  return std::string("model: ") + HYPERDOG_MODEL +
         "\nseed: 1\nduration_s: 1.6\ngamepad:\n  events:\n    - {t: 0.1, tap: start}\n    - {t: 0.3, tap: back}\n"
         "    - {t: 0.4, axis: right_y, ramp_to: 0.4, over: 0.2}\n" +
         extra;
}

// The "pwm_phase_ms" value of a summary.json's "randomized" block (-1 if none).
double drawn_phase_ms(const fs::path& summary) {
  const std::string s = read_file(summary);
  const size_t block = s.find("\"randomized\"");
  if (block == std::string::npos) return -1.0;
  const size_t at = s.find("\"pwm_phase_ms\":", block);
  if (at == std::string::npos) return -1.0;
  return std::stod(s.substr(at + 15));
}

TEST(DrawPwmPhase, TheOptionAddsARangeOverTheWholeFrameToControllerScenariosOnly) {
  ScenarioOverrides o;
  o.draw_pwm_phase = true;
  const hyperdog::sim::Scenario s = hyperdog::sim::parse_scenario(trot(), "trot.yaml", o);
  ASSERT_TRUE(s.randomize.given);
  ASSERT_EQ(s.randomize.ranges.size(), 1u);
  EXPECT_EQ(s.randomize.ranges[0].name, "pwm_phase_ms");
  EXPECT_DOUBLE_EQ(s.randomize.ranges[0].lo, 0.0);
  EXPECT_DOUBLE_EQ(s.randomize.ranges[0].hi, 20.0 - s.timestep_s * 1e3);

  // Every phase of the frame is drawn by some seed, and only those.
  std::set<double> phases;
  for (uint64_t seed = 1; seed <= 400; ++seed) {
    const double p = hyperdog::sim::draw_range(s.randomize.ranges[0], seed, s.timestep_s);
    EXPECT_GE(p, 0.0);
    EXPECT_LT(p, 20.0);
    phases.insert(p);
  }
  EXPECT_EQ(phases.size(), 20u);

  // The scenario's own range wins; without the option nothing is added.
  const hyperdog::sim::Scenario own =
      hyperdog::sim::parse_scenario(trot("randomize:\n  pwm_phase_ms: [7, 7]\n"), "own.yaml", o);
  ASSERT_EQ(own.randomize.ranges.size(), 1u);
  EXPECT_DOUBLE_EQ(own.randomize.ranges[0].lo, 7.0);
  const hyperdog::sim::Scenario off = hyperdog::sim::parse_scenario(trot(), "trot.yaml", {});
  EXPECT_FALSE(off.randomize.given);
  EXPECT_TRUE(off.randomize.ranges.empty());

  // A hold drive has no controller frame to move: left alone.
  const std::string hold =
      std::string("model: ") + HYPERDOG_MODEL + "\nseed: 1\nduration_s: 0.5\nhold:\n  kp: 100\n  kd: 1.0\n";
  const hyperdog::sim::Scenario h = hyperdog::sim::parse_scenario(hold, "hold.yaml", o);
  EXPECT_FALSE(h.randomize.given);
  EXPECT_TRUE(h.randomize.ranges.empty());
}

TEST(DrawPwmPhase, TheSeedChoosesThePhaseAsTheScenariosOwnRangeWould) {
  const fs::path d = temp_dir("cli");
  const fs::path plain = d / "trot.yaml", ranged = d / "ranged.yaml";
  std::ofstream(plain) << trot();
  std::ofstream(ranged) << trot("randomize:\n  pwm_phase_ms: [0, 19]\n");
  std::set<double> phases;
  for (const char* seed : {"3", "4", "5"}) {
    const fs::path a = d / (std::string("drawn_") + seed), b = d / (std::string("ranged_") + seed);
    const Result ra =
        run("run " + plain.string() + " --draw-pwm-phase --quiet --seed " + seed + " --out " + a.string());
    const Result rb = run("run " + ranged.string() + " --quiet --seed " + seed + " --out " + b.string());
    ASSERT_EQ(ra.code, 0) << ra.output;
    ASSERT_EQ(rb.code, 0) << rb.output;
    const double p = drawn_phase_ms(a / "summary.json");
    EXPECT_GE(p, 0.0) << read_file(a / "summary.json");
    EXPECT_DOUBLE_EQ(p, drawn_phase_ms(b / "summary.json"));
    EXPECT_EQ(read_file(a / "telemetry.csv"), read_file(b / "telemetry.csv")) << "seed " << seed;
    phases.insert(p);
  }
  EXPECT_GT(phases.size(), 1u);

  // A seed whose phase is not 0 moves the frame: the run differs from the one without the option.
  for (const char* seed : {"3", "4", "5"}) {
    const fs::path a = d / (std::string("drawn_") + seed);
    if (drawn_phase_ms(a / "summary.json") == 0.0) continue;
    const fs::path o = d / (std::string("off_") + seed);
    const Result r = run("run " + plain.string() + " --quiet --seed " + seed + " --out " + o.string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(drawn_phase_ms(o / "summary.json"), -1.0);
    EXPECT_NE(read_file(a / "telemetry.csv"), read_file(o / "telemetry.csv")) << "seed " << seed;
    break;
  }
}

TEST(DrawPwmPhase, TheFirmwareInTheLoopRefusesIt) {
  const fs::path d = temp_dir("firmware");
  const fs::path f = d / "trot.yaml";
  std::ofstream(f) << trot();
  const Result r = run("run " + f.string() + " --firmware --draw-pwm-phase --out " + (d / "run").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--draw-pwm-phase"), std::string::npos) << r.output;
  const Result s = run("suite " + f.string() + " --firmware --draw-pwm-phase --out " + (d / "suite").string());
  EXPECT_EQ(s.code, 2) << s.output;
  EXPECT_NE(s.output.find("--draw-pwm-phase"), std::string::npos) << s.output;
  EXPECT_FALSE(fs::exists(d / "suite" / "trot"));
}

TEST(DrawPwmPhase, TheSuitePassesItToEveryRun) {
  const fs::path d = temp_dir("suite");
  std::ofstream(d / "trot.yaml") << trot();
  const Result r = run("suite " + d.string() + " --draw-pwm-phase --seeds 2 --jobs 1 --out " + (d / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* seed : {"1", "2"}) {
    const fs::path run_dir = d / "out" / "trot" / (std::string("seed-") + seed);
    EXPECT_GE(drawn_phase_ms(run_dir / "summary.json"), 0.0) << seed;
    EXPECT_NE(read_file(run_dir / "run.log").find("--draw-pwm-phase"), std::string::npos);
  }
}

}  // namespace
