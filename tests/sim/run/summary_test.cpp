// Tests of sim/run/summary: summary.json's key order and number forms, and strings with
// control characters, quotes and backslashes read back equal by nlohmann-json and by an
// independent parser (Python's json module).

#include "sim/run/summary.hpp"
#include "tests/common/test_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace hyperdog::sim {
namespace {

using hyperdog::test::read_file;

namespace fs = std::filesystem;

// Every control character JSON must escape, quotes, backslashes, a slash, UTF-8.
const std::string kNasty = std::string("line 1\nline 2\ttab\r\b\f\x01\x1f\x7f \"quoted\" back\\slash / ") +
                           "\xc3\xa9 \xe2\x82\xac " + std::string(1, '\0') + " end";

fs::path temp_dir(const std::string& tag) {
  return hyperdog::test::fresh_temp_dir("hyperdog_summary_test_" + tag);
}

// Python's json module reads `in` and writes it back as ASCII-only JSON (\u escapes) to
// `out`. False if there is no python3 (tools/install-deps.sh installs it).
bool python_reencode(const fs::path& in, const fs::path& out) {
  if (std::system("python3 -c pass >/dev/null 2>&1") != 0) return false;
  const std::string cmd =
      "python3 -c 'import json,sys; json.dump(json.load(open(sys.argv[1])), open(sys.argv[2], \"w\"), "
      "ensure_ascii=True)' " +
      in.string() + " " + out.string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "python3 could not parse " << in;
  return true;
}

RunResult result_with(const std::string& text) {
  RunResult r;
  r.scenario = text;
  r.sim_time_s = 6.0;
  r.wall_time_s = 0.25;
  r.steps = 6000;
  r.steps_per_s = 24000.0;
  r.telemetry_path = "/tmp/" + text + "/telemetry.csv";
  r.telemetry_rows = 601;
  r.displacement_m = Eigen::Vector3d(0.1, -0.002, 0.0);
  r.stance_phases = 12;
  r.mean_slip_m = 1.5e-05;
  r.max_slip_m = 0.001;
  r.observer_error = text;
  r.expectations.push_back({text, "no_fall", text, 10.25, text, false, text, 7, 5.295});
  r.expectations.push_back({"never", "event", "delay", std::nan(""), "s", false, "never happened", 8, std::nan("")});
  r.passed = false;
  return r;
}

Scenario scenario_with(const std::string& text) {
  Scenario s;
  s.name = text;
  s.path = text + ".yaml";
  s.model_path = text + ".urdf";
  s.description = text;
  s.seed = 18446744073709551615ull;
  return s;
}

void expect_strings(const nlohmann::json& j, const std::string& text, const std::string& from) {
  SCOPED_TRACE(from);
  EXPECT_EQ(j.at("scenario").get<std::string>(), text);
  EXPECT_EQ(j.at("scenario_file").get<std::string>(), text + ".yaml");
  EXPECT_EQ(j.at("model").get<std::string>(), text + ".urdf");
  EXPECT_EQ(j.at("description").get<std::string>(), text);
  EXPECT_EQ(j.at("observer_error").get<std::string>(), text);
  EXPECT_EQ(j.at("telemetry").get<std::string>(), "/tmp/" + text + "/telemetry.csv");
  const nlohmann::json& e = j.at("expectations").at(0);
  for (const char* key : {"name", "metric", "unit", "reason"}) EXPECT_EQ(e.at(key).get<std::string>(), text) << key;
}

TEST(Summary, StringsRoundTripThroughTwoParsers) {
  const fs::path d = temp_dir("strings");
  const std::string path = (d / "summary.json").string();
  write_summary(path, result_with(kNasty), scenario_with(kNasty), {"controller", false, 100.0});
  expect_strings(nlohmann::json::parse(read_file(path)), kNasty, "nlohmann");
  ASSERT_TRUE(python_reencode(path, d / "python.json")) << "no python3 (tools/install-deps.sh installs it)";
  expect_strings(nlohmann::json::parse(read_file(d / "python.json")), kNasty, "python3");
}

TEST(Summary, KeyOrderAndNumberForms) {
  const fs::path d = temp_dir("numbers");
  const std::string path = (d / "summary.json").string();
  RunResult r = result_with("s");
  r.has_battery = true;
  r.energy_J = 120.0;
  write_summary(path, r, scenario_with("s"), {"servo hold", true, 100.0});
  const std::string text = read_file(path);
  // The file's start, exactly: keys in the order written, two-space indentation.
  const std::string start =
      "{\n  \"scenario\": \"s\",\n  \"scenario_file\": \"s.yaml\",\n  \"model\": \"s.urdf\",\n"
      "  \"description\": \"s\",\n  \"status\": \"completed\",\n  \"passed\": false,\n  \"expectations\": [\n"
      "    {\n      \"name\": \"s\",\n";
  EXPECT_EQ(text.substr(0, start.size()), start);
  EXPECT_EQ(text.back(), '\n');
  // Whole numbers without ".0", the shortest decimal form otherwise, NaN as null; an
  // expectation without a time has no at_s.
  for (const char* line :
       {"\"sim_time_s\": 6,", "\"steps\": 6000,", "\"steps_per_second\": 24000,", "\"wall_time_s\": 0.25,",
        "\"realtime_factor\": 24,", "\"timestep_s\": 0.001,", "\"seed\": 18446744073709551615,", "\"value\": 10.25,",
        "\"at_s\": 5.295\n", "\"value\": null,", "\"mean_stance_slip_m\": 1.5e-05,", "\"max_stance_slip_m\": 0.001,",
        "\"energy_J\": 120,", "\"telemetry_rate_Hz\": 100,", "\"drive\": \"servo hold\",",
        "\"firmware_in_loop\": true,", "    \"position_m\": [\n      0,\n      0,\n      0\n    ],",
        "\"displacement_m\": [\n      0.1,\n      -0.002,\n      0\n    ],"})
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_FALSE(j.at("expectations").at(1).contains("at_s"));
  const std::vector<std::string> keys = {"scenario",
                                         "scenario_file",
                                         "model",
                                         "description",
                                         "status",
                                         "passed",
                                         "expectations",
                                         "drive",
                                         "firmware_in_loop",
                                         "seed",
                                         "timestep_s",
                                         "sim_time_s",
                                         "wall_time_s",
                                         "steps",
                                         "steps_per_second",
                                         "realtime_factor",
                                         "final_base_pose",
                                         "motion",
                                         "energy",
                                         "observer_error",
                                         "telemetry",
                                         "telemetry_rows",
                                         "telemetry_rate_Hz",
                                         "provenance",
                                         "events",
                                         "events_dropped"};
  const nlohmann::ordered_json ordered = nlohmann::ordered_json::parse(text);
  std::vector<std::string> got;
  for (const auto& [k, v] : ordered.items()) got.push_back(k);
  EXPECT_EQ(got, keys);
}

TEST(Summary, ProvenanceAndProtectionEvents) {
  const fs::path d = temp_dir("provenance");
  const std::string path = (d / "summary.json").string();
  RunResult r = result_with("s");
  r.provenance = {"0123456789abcdef0123456789abcdef01234567",
                  "clean",
                  std::string(64, 'f'),
                  std::string(64, 'a'),
                  "firmware",
                  7,
                  "compliant"};
  r.events = {{1.25, 1250, "current_latch", "FR_lower_joint", 2, "|I| above 2.5 A for 100 ms"},
              {4.5, 4500, "link_hold", "", -1, "no gamepad message"}};
  r.events_dropped = 3;
  write_summary(path, r, scenario_with("s"), {"controller", true, 100.0});
  const nlohmann::json j = nlohmann::json::parse(read_file(path));
  EXPECT_EQ(j.at("provenance"), nlohmann::json::parse(R"({"git_commit": "0123456789abcdef0123456789abcdef01234567",
      "git_tree": "clean", "model_sha256": ")" + std::string(64, 'a') +
                                                      R"(", "drive": "firmware",
      "firmware_sha256": ")" + std::string(64, 'f') + R"(", "seed": 7, "contact_model": "compliant"})"));
  ASSERT_EQ(j.at("events").size(), 2u);
  EXPECT_EQ(j.at("events")[0], nlohmann::json::parse(R"({"t_s": 1.25, "step": 1250, "kind": "current_latch",
      "channel": "FR_lower_joint", "servo": 2, "detail": "|I| above 2.5 A for 100 ms",
      "message": "firmware cut off FR_lower_joint (servo 2) at t = 1.250 s"})"));
  EXPECT_TRUE(j.at("events")[1].at("channel").is_null());
  EXPECT_FALSE(j.at("events")[1].contains("servo"));
  EXPECT_EQ(j.at("events")[1].at("message"), "controller entered the link-hold failsafe at t = 4.500 s");
  EXPECT_EQ(j.at("events_dropped"), 3);
  // Without the firmware there is no firmware hash.
  r.provenance.firmware_sha256.clear();
  write_summary(path, r, scenario_with("s"), {"controller", false, 100.0});
  EXPECT_TRUE(nlohmann::json::parse(read_file(path)).at("provenance").at("firmware_sha256").is_null());
}

// The keys of a summary, in order.
std::vector<std::string> keys_of(const std::string& text) {
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  std::vector<std::string> got;
  for (const auto& [k, v] : j.items()) got.push_back(k);
  return got;
}

TEST(Summary, ADivergedRunSaysWhereAndWhat) {
  const fs::path d = temp_dir("diverged");
  const std::string path = (d / "summary.json").string();
  RunResult r = result_with("s");
  r.status = RunStatus::kDiverged;
  r.divergence = Divergence{1001, 1.001, "base_x_m", -std::nan(""), std::nan(""), "m"};
  r.stop_reason = r.divergence->reason();
  write_summary(path, r, scenario_with("s"), {"controller", false, 100.0});
  const std::string text = read_file(path);
  EXPECT_NE(text.find("  \"status\": \"diverged\",\n  \"divergence\": {\n    \"step\": 1001,\n    \"t_s\": 1.001,\n"
                      "    \"quantity\": \"base_x_m\",\n    \"value\": \"nan\",\n    \"limit\": null,\n"
                      "    \"unit\": \"m\",\n    \"reason\": \"run diverged at t = 1.001 s (step 1001): base_x_m = nan "
                      "(not finite)\"\n  },\n  \"passed\": false,"),
            std::string::npos)
      << text;
  EXPECT_EQ(keys_of(text).at(4), "status");
  EXPECT_EQ(keys_of(text).at(5), "divergence");
  // A speed: value and limit as numbers.
  r.divergence = Divergence{7, 0.007, "base_speed_mps", 1729.5, 50.0, "m/s"};
  write_summary(path, r, scenario_with("s"), {"controller", false, 100.0});
  const nlohmann::json j = nlohmann::json::parse(read_file(path));
  EXPECT_EQ(j.at("divergence").at("value"), 1729.5);
  EXPECT_EQ(j.at("divergence").at("limit"), 50);
}

TEST(Summary, AnInterruptedRunSaysWhenAndBySignal) {
  const fs::path d = temp_dir("interrupted");
  const std::string path = (d / "summary.json").string();
  RunResult r = result_with("s");
  r.status = RunStatus::kInterrupted;
  r.stop_signal = 2;
  r.stop_reason = "run interrupted at t = 6.000 s (step 6000) by signal 2 (Interrupt)";
  write_summary(path, r, scenario_with("s"), {"controller", false, 100.0});
  const std::string text = read_file(path);
  EXPECT_NE(text.find("  \"status\": \"interrupted\",\n  \"interruption\": {\n    \"step\": 6000,\n    \"t_s\": 6,\n"
                      "    \"signal\": 2,\n    \"reason\": \"run interrupted at t = 6.000 s (step 6000) by signal 2 "
                      "(Interrupt)\"\n  },\n  \"passed\": false,"),
            std::string::npos)
      << text;
  EXPECT_EQ(keys_of(text).at(5), "interruption");
}

TEST(Summary, UnwritablePathIsARunError) {
  try {
    write_summary("/proc/hyperdog/summary.json", result_with("s"), scenario_with("s"), {"PD hold", false, 100.0});
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()), "/proc/hyperdog/summary.json.partial: cannot create: No such file or directory");
  }
}

}  // namespace
}  // namespace hyperdog::sim
