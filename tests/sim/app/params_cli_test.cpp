// Controller parameters through the CLI: `hyperdog params --dump/--check`, `run --params`,
// the scenario's `controller: params:`, `suite --params`, `bench --params`, the firmware in
// the loop, and the generated header's hash (hyperdog_gen_params --params).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "tests/common/run_command.hpp"
#include "tests/common/test_files.hpp"

namespace {

using hyperdog::test::read_file;

namespace fs = std::filesystem;

using Result = hyperdog::test::CommandResult;
using hyperdog::test::run_command;

Result run(const std::string& args) {
  return run_command(std::string(HYPERDOG_BIN) + " " + args);
}

fs::path temp_dir(const std::string& name) {
  return hyperdog::test::fresh_temp_dir("hyperdog_params_cli_test_" + name);
}

// The 64-hex hash after `prefix` in `text`, or "".
std::string hash_after(const std::string& text, const std::string& prefix) {
  const size_t at = text.find(prefix);
  if (at == std::string::npos || text.size() < at + prefix.size() + 64) return "";
  const std::string h = text.substr(at + prefix.size(), 64);
  return std::regex_match(h, std::regex("[0-9a-f]{64}")) ? h : "";
}

// The controller stands up (Start at 0.2 s) at its start-up height; the expectation holds
// for the model's 220 mm and fails for a body 60 mm lower.
std::string stand_scenario(const std::string& controller = "") {
  return std::string("model: ") + HYPERDOG_MODEL +
         "\nduration_s: 1.5\ninitial: {drop_m: 0.005}\ngamepad:\n  events:\n    - {t: 0.2, tap: start}\n" + controller +
         "expect:\n  - height: {min_m: 0.2, from_s: 1.2}\n";
}

TEST(ParamsCli, DumpEditRunRoundTrip) {
  const fs::path d = temp_dir("roundtrip");
  const Result dump = run("params --dump");
  ASSERT_EQ(dump.code, 0) << dump.output;
  const std::string model_sha = hash_after(dump.output, "# sha256 of this set: ");
  ASSERT_FALSE(model_sha.empty()) << dump.output;
  std::ofstream(d / "dump.yaml") << dump.output;
  // The dump is a valid parameter file that changes nothing.
  const Result check = run("params --check " + (d / "dump.yaml").string());
  ASSERT_EQ(check.code, 0) << check.output;
  EXPECT_NE(check.output.find("ok, 0 of "), std::string::npos) << check.output;
  EXPECT_EQ(hash_after(check.output, "sha256 "), model_sha);

  std::ofstream(d / "stand.yaml") << stand_scenario();
  const Result plain = run("run " + (d / "stand.yaml").string() + " --quiet --out " + (d / "plain").string());
  ASSERT_EQ(plain.code, 0) << plain.output;
  const std::string plain_summary = read_file(d / "plain" / "summary.json");
  EXPECT_EQ(hash_after(plain_summary, "\"sha256\": \""), model_sha) << plain_summary;
  EXPECT_NE(plain_summary.find("\"overrides\": {}"), std::string::npos) << plain_summary;

  // Edit one value of the dump: the run uses it (a lower stance fails the height).
  std::string edited = dump.output;
  const std::string from = "  default_height_m: 0.22\n";
  ASSERT_NE(edited.find(from), std::string::npos) << edited;
  edited.replace(edited.find(from), from.size(), "  default_height_m: 0.16\n");
  std::ofstream(d / "edited.yaml") << edited;
  const Result low = run("run " + (d / "stand.yaml").string() + " --quiet --params " + (d / "edited.yaml").string() +
                         " --out " + (d / "low").string());
  EXPECT_EQ(low.code, 1) << low.output;
  const std::string low_summary = read_file(d / "low" / "summary.json");
  EXPECT_NE(low_summary.find("\"overrides\": {\n      \"teleop.default_height_m\": 0.16\n    }"), std::string::npos)
      << low_summary;
  EXPECT_NE(low_summary.find("\"files\": [\n      \"" + (d / "edited.yaml").string() + "\"\n    ]"), std::string::npos)
      << low_summary;
  const std::string low_sha = hash_after(low_summary, "\"sha256\": \"");
  EXPECT_NE(low_sha, model_sha);
  EXPECT_FALSE(low_sha.empty());
  EXPECT_NE(read_file(d / "low" / "telemetry.csv"), read_file(d / "plain" / "telemetry.csv"));
  // The dump of that set has the run's hash.
  EXPECT_EQ(hash_after(run("params --dump --params " + (d / "edited.yaml").string()).output, "# sha256 of this set: "),
            low_sha);
}

TEST(ParamsCli, BadParameterFilesExitTwoNamingFileLineAndKey) {
  const fs::path d = temp_dir("bad");
  std::ofstream(d / "stand.yaml") << stand_scenario();
  struct Case {
    const char* file;
    const char* yaml;
    const char* message;  // after "FILE:"
  };
  const Case cases[] = {
      {"unknown.yaml", "teleop:\n  default_hieght_m: 0.2\n",
       "2: key 'teleop.default_hieght_m': no such controller parameter (closest: 'teleop.default_height_m'"},
      {"type.yaml", "gait:\n  trot_cycle_us: fast\n",
       "2: key 'gait.trot_cycle_us': must be a whole number, got 'fast'"},
      {"range.yaml", "failsafe:\n  fall_tilt_rad: 2\n",
       "2: key 'failsafe.fall_tilt_rad': 2 rad is outside [0.17, 1.5708] rad"},
      {"cross.yaml", "gait:\n  trot_swing_us: 500000\n",
       "2: key 'gait.trot_swing_us': 500000 us must be at most half of gait.trot_cycle_us (800000 us)"},
  };
  for (const Case& c : cases) {
    const fs::path f = d / c.file;
    std::ofstream(f) << c.yaml;
    const std::string want = f.string() + ":" + c.message;
    const Result r =
        run("run " + (d / "stand.yaml").string() + " --params " + f.string() + " --out " + (d / "out").string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(want), std::string::npos) << r.output;
    const Result check = run("params --check " + f.string());
    EXPECT_EQ(check.code, 2) << check.output;
    EXPECT_NE(check.output.find(want), std::string::npos) << check.output;
  }
  const Result missing = run("run " + (d / "stand.yaml").string() + " --params " + (d / "none.yaml").string() +
                             " --out " + (d / "out").string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.output.find((d / "none.yaml").string() + ": cannot open the parameter file"), std::string::npos)
      << missing.output;
  EXPECT_EQ(run("params").code, 2);
  EXPECT_EQ(run("params --check " + (d / "none.yaml").string()).code, 2);
}

TEST(ParamsCli, ScenarioParamsInlineOrAFileAndTheCommandLineWins) {
  const fs::path d = temp_dir("scenario");
  std::ofstream(d / "low.yaml") << "teleop: {default_height_m: 0.16}\n";
  std::ofstream(d / "high.yaml") << "teleop: {default_height_m: 0.22}\n";
  std::ofstream(d / "inline.yaml") << stand_scenario("controller:\n  params:\n    teleop: {default_height_m: 0.16}\n");
  std::ofstream(d / "path.yaml") << stand_scenario("controller:\n  params: low.yaml\n");
  for (const char* s : {"inline.yaml", "path.yaml"}) {
    const Result r = run("run " + (d / s).string() + " --quiet --out " + (d / "out").string());
    EXPECT_EQ(r.code, 1) << s << r.output;
    EXPECT_NE(read_file(d / "out" / "summary.json").find("\"teleop.default_height_m\": 0.16"), std::string::npos) << s;
    // --params over the scenario's: back at 220 mm, nothing differs from the model.
    const Result cli = run("run " + (d / s).string() + " --quiet --params " + (d / "high.yaml").string() + " --out " +
                           (d / "cli").string());
    EXPECT_EQ(cli.code, 0) << s << cli.output;
    EXPECT_NE(read_file(d / "cli" / "summary.json").find("\"overrides\": {}"), std::string::npos) << s;
  }
}

TEST(ParamsCli, SuitePassesTheFileToEveryRunAndChecksItFirst) {
  const fs::path d = temp_dir("suite");
  fs::create_directories(d / "scenarios");
  std::ofstream(d / "scenarios" / "stand.yaml") << stand_scenario();
  std::ofstream(d / "low.yaml") << "teleop: {default_height_m: 0.16}\n";
  std::ofstream(d / "bad.yaml") << "teleop: {default_height_m: 1}\n";
  const Result ok = run("suite " + (d / "scenarios").string() + " --jobs 1 --out " + (d / "ok").string());
  EXPECT_EQ(ok.code, 0) << ok.output;
  const Result low = run("suite " + (d / "scenarios").string() + " --jobs 1 --params " + (d / "low.yaml").string() +
                         " --out " + (d / "low").string());
  EXPECT_EQ(low.code, 1) << low.output;
  EXPECT_NE(read_file(d / "low" / "stand" / "run.log").find(" --params " + (d / "low.yaml").string()),
            std::string::npos);
  EXPECT_NE(read_file(d / "low" / "stand" / "summary.json").find("\"teleop.default_height_m\": 0.16"),
            std::string::npos);
  const Result bad = run("suite " + (d / "scenarios").string() + " --params " + (d / "bad.yaml").string() + " --out " +
                         (d / "bad").string());
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find((d / "bad.yaml").string() + ":1: key 'teleop.default_height_m'"), std::string::npos)
      << bad.output;
  EXPECT_FALSE(fs::exists(d / "bad" / "stand" / "summary.json"));
}

TEST(ParamsCli, BenchTakesTheFileForItsControllerWorkloads) {
  const fs::path d = temp_dir("bench");
  std::ofstream(d / "slow.yaml") << "gait: {trot_cycle_us: 1000000, trot_swing_us: 500000}\n";
  // Valid alone, broken against the model's trot cycle: only a workload that resolves the
  // set finds it, so the error shows the file reached the workloads.
  std::ofstream(d / "cross.yaml") << "gait: {trot_swing_us: 500000}\n";
  const std::string bench = "bench --seconds 0.05 --repeat 1 --params ";
  const Result ok = run(bench + (d / "slow.yaml").string());
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(ok.output.find("controller parameters: " + (d / "slow.yaml").string()), std::string::npos) << ok.output;
  const Result cross = run(bench + (d / "cross.yaml").string());
  EXPECT_EQ(cross.code, 2) << cross.output;
  EXPECT_NE(cross.output.find(":1: key 'gait.trot_swing_us': 500000 us must be at most half of gait.trot_cycle_us"),
            std::string::npos)
      << cross.output;
  EXPECT_EQ(run("bench --params " + (d / "none.yaml").string()).code, 2);
}

TEST(ParamsCli, FirmwareInTheLoopRunsTheResolvedSet) {
  const fs::path d = temp_dir("firmware");
  std::ofstream(d / "stand.yaml") << stand_scenario();
  std::ofstream(d / "low.yaml") << "teleop: {default_height_m: 0.16}\n";
  const Result ok = run("run " + (d / "stand.yaml").string() + " --quiet --firmware --out " + (d / "ok").string());
  EXPECT_EQ(ok.code, 0) << ok.output;
  const Result low = run("run " + (d / "stand.yaml").string() + " --quiet --firmware --params " +
                         (d / "low.yaml").string() + " --out " + (d / "low").string());
  EXPECT_EQ(low.code, 1) << low.output;
  const std::string summary = read_file(d / "low" / "summary.json");
  EXPECT_NE(summary.find("\"firmware_in_loop\": true"), std::string::npos);
  EXPECT_EQ(hash_after(summary, "\"sha256\": \""),
            hash_after(run("params --check " + (d / "low.yaml").string()).output, "sha256 "));
}

TEST(ParamsCli, GeneratedHeaderCarriesTheValuesAndTheHash) {
  const fs::path d = temp_dir("header");
  std::ofstream(d / "tuned.yaml") << "gait: {trot_cycle_us: 900000}\nservo:\n  FR_knee: {center_us: 1510}\n"
                                     "feedback: {attitude_enabled: false}\n";
  const std::string gen = std::string(HYPERDOG_GEN_PARAMS) + " " + HYPERDOG_MODEL + " ";
  ASSERT_EQ(run_command(gen + (d / "model.hpp").string()).code, 0);
  const Result tuned = run_command(gen + (d / "tuned.hpp").string() + " --params " + (d / "tuned.yaml").string());
  ASSERT_EQ(tuned.code, 0) << tuned.output;
  const std::string model = read_file(d / "model.hpp"), header = read_file(d / "tuned.hpp");
  EXPECT_EQ(hash_after(model, "#define HYPERDOG_PARAMS_SHA256 \""),
            hash_after(run("params --dump").output, "# sha256 of this set: "));
  EXPECT_EQ(hash_after(header, "#define HYPERDOG_PARAMS_SHA256 \""),
            hash_after(run("params --check " + (d / "tuned.yaml").string()).output, "sha256 "));
  for (const char* line : {"  p.gait.trot_cycle_us = 900000u;  // gait.trot_cycle_us\n",
                           "  p.servo[2].center_us = 1510.0f;  // servo.FR_knee.center_us\n",
                           "  p.feedback.attitude_enabled = false;  // feedback.attitude_enabled\n"})
    EXPECT_NE(header.find(line), std::string::npos) << line << header;
  EXPECT_EQ(model.find("// gait."), std::string::npos) << "no parameter file: the model's values only";
  std::ofstream(d / "bad.yaml") << "gait: {trot_swing_us: 500000}\n";
  const Result bad = run_command(gen + (d / "bad.hpp").string() + " --params " + (d / "bad.yaml").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find((d / "bad.yaml").string() + ":1: key 'gait.trot_swing_us'"), std::string::npos)
      << bad.output;
}

}  // namespace
