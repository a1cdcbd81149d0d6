// The hyperdog command as a user runs it: exit codes, messages, output files.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>
#include "tests/common/run_command.hpp"
#include "tests/common/test_files.hpp"

namespace {

using hyperdog::test::read_file;

namespace fs = std::filesystem;

using Result = hyperdog::test::CommandResult;

Result run(const std::string& args) {
  return hyperdog::test::run_command(std::string(HYPERDOG_BIN) + " " + args);
}

fs::path temp_dir(const std::string& name) {
  return hyperdog::test::fresh_temp_dir("hyperdog_cli_test_" + name);
}

TEST(Cli, HelpOnEverySubcommand) {
  for (const char* sub : {"", "model-info ", "run ", "bench "}) {
    const Result r = run(std::string(sub) + "--help");
    EXPECT_EQ(r.code, 0) << sub << r.output;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << sub;
  }
}

// `bench --soak` on a short standing run sampled every simulated second: one table row per
// sample, the growth line and the run's outputs; bad input and a failed expectation.
TEST(Cli, BenchSoakPrintsMemoryPerSampleAndItsGrowth) {
  const fs::path d = temp_dir("soak");
  const std::string head = std::string("model: ") + HYPERDOG_MODEL + "\ninitial: {drop_m: 0.005}\n";
  std::ofstream(d / "stand.yaml") << head << "duration_s: 3.0\nexpect:\n  - no_fall: {}\n";
  std::ofstream(d / "short.yaml") << head << "duration_s: 1.5\n";
  std::ofstream(d / "fails.yaml") << head << "duration_s: 2.0\nexpect:\n  - height: {min_m: 1.0}\n";
  const std::string out = " --out " + (d / "out").string();

  // A bound this test cannot reach (the sanitizers' allocator keeps freed memory): the check
  // itself is tested in soak_test.cpp.
  const Result r = run("bench --soak " + (d / "stand.yaml").string() + out + " --sample-s 1 --max-rss-growth-kib 1e6");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("3 s simulated; this process's memory every 1 s simulated"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("VmRSS [KiB] VmHWM [KiB] RSS-1st [KiB]"), std::string::npos) << r.output;
  for (const char* row :
       {"\n         0      0 ", "\n         1      1 ", "\n         2      2 ", "\n         3      3 "})
    EXPECT_NE(r.output.find(row), std::string::npos) << row << r.output;
  EXPECT_NE(r.output.find("VmRSS from the first sample (1 s) to the last (3 s): "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bound 1000000 KiB: ok"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("pass no_fall"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(d / "out" / "summary.json"));
  EXPECT_EQ(read_file(d / "out" / "telemetry.csv").empty(), false);

  const Result too_short = run("bench --soak " + (d / "short.yaml").string() + out + " --sample-s 1");
  EXPECT_EQ(too_short.code, 2);
  EXPECT_NE(too_short.output.find("short.yaml: 1.5 s simulated gives fewer than two samples 1 s apart"),
            std::string::npos)
      << too_short.output;
  const Result part_step = run("bench --soak " + (d / "stand.yaml").string() + out + " --sample-s 0.0005");
  EXPECT_EQ(part_step.code, 2);
  EXPECT_NE(part_step.output.find("--sample-s 0.0005: not a whole number of physics steps (0.001 s)"),
            std::string::npos)
      << part_step.output;
  EXPECT_EQ(run("bench --soak " + (d / "missing.yaml").string()).code, 2);
  const Result fails = run("bench --soak " + (d / "fails.yaml").string() + out + " --sample-s 0.5");
  EXPECT_EQ(fails.code, 1) << fails.output;
  EXPECT_NE(fails.output.find("FAIL height"), std::string::npos) << fails.output;
  fs::remove_all(d);
}

TEST(Cli, ModelInfoListsJointsAndMasses) {
  const Result r = run(std::string("model-info ") + HYPERDOG_MODEL);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("total mass 5.0000 kg"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("FR_lower_joint"), std::string::npos);
  EXPECT_NE(r.output.find("30.0..130.0 deg"), std::string::npos);
  EXPECT_NE(r.output.find("subtree BL_hip_link          0.9500 kg"), std::string::npos) << r.output;
}

TEST(Cli, MalformedUrdfExitsTwoNamingTheFile) {
  const fs::path d = temp_dir("bad_urdf");
  std::ofstream(d / "broken.urdf") << "<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n";
  const Result r = run("model-info " + (d / "broken.urdf").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("broken.urdf:"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Segmentation"), std::string::npos);
}

TEST(Cli, RunWritesSummaryAndTelemetry) {
  const fs::path d = temp_dir("run");
  const Result r = run(std::string("run ") + HYPERDOG_SCENARIO_DIR "/stand_hold.yaml --out " + (d / "out").string() +
                       " --telemetry-rate 50");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find((d / "out" / "summary.json").string()), std::string::npos) << r.output;
  const std::string summary = read_file(d / "out" / "summary.json");
  for (const char* key :
       {"\"scenario\": \"stand_hold\"", "\"status\": \"completed\"", "\"sim_time_s\": 6", "\"wall_time_s\"",
        "\"steps\": 6000", "\"steps_per_second\"", "\"final_base_pose\"", "\"position_m\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key << "\n" << summary;
  // Header plus one row per 20 ms, from t = 0 to 6 s.
  std::ifstream csv(d / "out" / "telemetry.csv");
  std::string header, line;
  std::getline(csv, header);
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 301);
  for (const char* col : {"t_s", "base_z_m", "base_vx_mps", "FR_hip_joint_q", "BL_lower_joint_qd", "FL_upper_joint_tau",
                          "BR_paw_link_fz_N"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
}

TEST(Cli, ARunThatDivergesExitsThreeWithItsSummaryAndTelemetryUpToThatStep) {
  // 5 kN (the format's limit) for 1 s on a 5 kg robot: at step 524 a step gains 1.2 J that no
  // force explains (17 steps before a paw passes 50 m/s).
  const fs::path d = temp_dir("diverged");
  std::ofstream(d / "boom.yaml") << "model: " << HYPERDOG_MODEL
                                 << "\nduration_s: 2\ninitial: {drop_m: 0.002}\n"
                                    "disturbances:\n  - push: {t: 0.5, force_N: [0, 5000, 0], duration_s: 1.0}\n"
                                    "expect:\n  - no_fall: {}\n";
  const Result r = run("run " + (d / "boom.yaml").string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.code, 3) << r.output;
  const std::string reason = "run diverged at t = 0.524 s (step 524): energy_jump_J = 1.225 J > 1 J";
  EXPECT_NE(r.output.find("diverged: " + reason + " (summary.json and the telemetry up to that step are written)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("FAIL no_fall                  " + reason), std::string::npos) << r.output;
  const std::string summary = read_file(d / "out" / "summary.json");
  for (const std::string& key : std::vector<std::string>{
           "\"status\": \"diverged\"", "\"passed\": false", "\"step\": 524", "\"quantity\": \"energy_jump_J\"",
           "\"reason\": \"" + reason + "\"", "\"steps\": 524,", "\"telemetry_rows\": 54,"})
    EXPECT_NE(summary.find(key), std::string::npos) << key << "\n" << summary;
  // The telemetry: every 10 ms to 0.52 s, then the diverged step's row, the last one.
  std::ifstream csv(d / "out" / "telemetry.csv");
  std::string line, last;
  int rows = -1;
  while (std::getline(csv, line)) ++rows, last = line;
  EXPECT_EQ(rows, 54);
  EXPECT_EQ(last.substr(0, last.find(',')), "0.524");
  // --help documents the exit codes.
  const Result help = run("run --help");
  EXPECT_NE(help.output.find("3 the simulation diverged"), std::string::npos) << help.output;
}

TEST(Cli, RunsAreBitIdentical) {
  const fs::path d = temp_dir("determinism");
  for (const char* out : {"a", "b"})
    ASSERT_EQ(run(std::string("run ") + HYPERDOG_SCENARIO_DIR "/stand_hold.yaml --out " + (d / out).string()).code, 0);
  EXPECT_EQ(read_file(d / "a" / "telemetry.csv"), read_file(d / "b" / "telemetry.csv"));
}

// "seed": N of a run's summary.json.
std::string seed_line(const fs::path& out) {
  const std::string s = read_file(out / "summary.json");
  const size_t at = s.find("\"seed\": ");
  return at == std::string::npos ? "" : s.substr(at, s.find(',', at) - at);
}

TEST(Cli, SeedOverridesTheScenariosSeed) {
  const fs::path d = temp_dir("seed");
  // Standing up on the controller: the IMU's noise feeds the attitude loop.
  const fs::path f = d / "stand.yaml";
  std::ofstream(f) << "model: " << HYPERDOG_MODEL
                   << "\nseed: 4\nduration_s: 0.5\ninitial: {drop_m: 0.01}\ngamepad:\n  events:\n"
                      "    - {t: 0.1, tap: start}\n";
  const auto run_with = [&](const std::string& out, const std::string& seed) {
    const Result r = run("run " + f.string() + " --out " + (d / out).string() + seed);
    EXPECT_EQ(r.code, 0) << out << r.output;
    return read_file(d / out / "telemetry.csv");
  };
  const std::string own = run_with("own", ""), four = run_with("four", " --seed 4"),
                    seven = run_with("seven", " --seed 7"), seven_again = run_with("seven_again", " --seed=7");
  EXPECT_EQ(four, own);  // the scenario's own seed given again
  EXPECT_EQ(seven, seven_again);
  EXPECT_NE(seven, own);
  EXPECT_EQ(seed_line(d / "own"), "\"seed\": 4");
  EXPECT_EQ(seed_line(d / "seven"), "\"seed\": 7");
  EXPECT_EQ(run_with("max", " --seed 18446744073709551615").empty(), false);
  EXPECT_EQ(seed_line(d / "max"), "\"seed\": 18446744073709551615");
  // Without the servo, IMU and sensor models only the terrain draws from the seed: rough ground
  // without its own seed follows --seed, with one it does not.
  for (const char* own_seed : {"", ", seed: 3"}) {
    const fs::path g = d / "rough.yaml";
    std::ofstream(g) << "model: {file: " << HYPERDOG_MODEL
                     << ", actuator_models: false}\nduration_s: 0.3\ninitial: {drop_m: 0.01}\nterrain:\n  pieces:\n"
                        "    - rough: {amplitude_m: 0.02, size_m: [1, 1], cell_m: 0.05, origin_m: [-0.5, -0.5, 0]"
                     << own_seed << "}\n";
    std::string t[2];
    for (int k = 0; k < 2; ++k) {
      const fs::path out = d / ("rough" + std::to_string(k));
      const Result r = run("run " + g.string() + " --out " + out.string() + " --seed " + std::to_string(k + 1));
      ASSERT_EQ(r.code, 0) << r.output;
      t[k] = read_file(out / "telemetry.csv");
    }
    if (*own_seed == '\0')
      EXPECT_NE(t[0], t[1]) << "rough ground without its own seed";
    else
      EXPECT_EQ(t[0], t[1]) << "rough ground with its own seed";
  }
  // Not a seed: exit code 2 naming the option, before any run.
  for (const char* bad : {"-1", "x", "1.5", "0x10", "18446744073709551616", "''"}) {
    const Result r = run("run " + f.string() + " --out " + (d / "bad").string() + " --seed " + bad);
    EXPECT_EQ(r.code, 2) << bad << r.output;
    EXPECT_NE(r.output.find("--seed"), std::string::npos) << bad << r.output;
    EXPECT_FALSE(fs::exists(d / "bad" / "summary.json")) << bad;
  }
  const Result message = run("run " + f.string() + " --out " + (d / "bad").string() + " --seed 1.5");
  EXPECT_NE(message.output.find("'1.5' is not a seed: a non-negative integer below 2^64"), std::string::npos)
      << message.output;
}

TEST(Cli, BadScenarioInputExitsTwo) {
  const fs::path d = temp_dir("bad_scenario");
  const std::string model = std::string("model: ") + HYPERDOG_MODEL + "\n";
  const std::pair<const char*, std::string> cases[] = {
      {"unknown key 'duraton_s'", model + "duraton_s: 1\n"},
      {"key 'duration_s': must be a number", model + "duration_s: soon\n"},
      {"key 'duration_s': must be finite", model + "duration_s: .nan\n"},
      {"key 'duration_s': must be positive", model + "duration_s: -1\n"},
      {"matches no moving joint", model + "duration_s: 1\ninitial:\n  joints_deg:\n    nope_*: 3\n"},
      {"key 'model': model file not found", "model: missing.urdf\nduration_s: 1\n"},
      {"malformed YAML", "model: [\n"},
      // The scenario format's sections: each error names the line and the key.
      {":6: key 'gamepad.events[1].t': events must be in time order",
       model + "duration_s: 5\ngamepad:\n  events:\n    - {t: 2, tap: start}\n    - {t: 1, tap: back}\n"},
      {":5: key 'gamepad.events[0].t': must be >= 0",
       model + "duration_s: 5\ngamepad:\n  events:\n    - {t: -1, tap: start}\n"},
      {":5: key 'gamepad.events[0].value': axis values must be in [-1, 1]",
       model + "duration_s: 5\ngamepad:\n  events:\n    - {t: 1, axis: right_y, value: 1.5}\n"},
      {":5: key 'gamepad.events[0].tap': unknown button 'jump'",
       model + "duration_s: 5\ngamepad:\n  events:\n    - {t: 1, tap: jump}\n"},
      {":4: key 'expect[0].max_tilt.max_degs': unknown key",
       model + "duration_s: 5\nexpect:\n  - max_tilt: {max_degs: 3}\n"},
      {":4: key 'disturbances[0].push.t'",
       model + "duration_s: 5\ndisturbances:\n  - push: {t: .nan, impulse_Ns: [0, 1, 0]}\n"},
      {":4: key 'disturbances[0].push.impulse_Ns'",
       model + "duration_s: 5\ndisturbances:\n  - push: {t: 1, impulse_Ns: sideways}\n"},
      {"missing.png", model + "duration_s: 5\nterrain:\n  pieces:\n    - heightfield: {file: missing.png, cell_m: "
                              "0.02, height_m: 0.05}\n"},
      {":6: key 'terrain.pieces[0].slope.angle_deg': must be in (0, 60)",
       model + "duration_s: 5\nterrain:\n  pieces:\n    - slope:\n        angle_deg: 70\n        length_m: 1\n"},
  };
  int i = 0;
  for (const auto& [expected, text] : cases) {
    const fs::path f = d / ("case" + std::to_string(i++) + ".yaml");
    std::ofstream(f) << text;
    const Result r = run("run " + f.string() + " --out " + (d / "out").string());
    EXPECT_EQ(r.code, 2) << text << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << expected << " in: " << r.output;
    EXPECT_NE(r.output.find(f.filename().string()), std::string::npos) << r.output;
  }
}

TEST(Cli, MissingScenarioFileExitsTwo) {
  const fs::path d = temp_dir("missing_scenario");
  const Result r = run("run " + (d / "no_such.yaml").string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("no_such.yaml: cannot open the scenario file"), std::string::npos) << r.output;
}

TEST(Cli, UnwritableOutputExitsTwo) {
  const Result r = run(std::string("run ") + HYPERDOG_SCENARIO_DIR "/stand_hold.yaml --out /proc/hyperdog/out");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("cannot create the output folder"), std::string::npos) << r.output;
}

TEST(Cli, FirmwareInTheLoopRunsAndNeedsTheGamepad) {
  // A scenario without the controller drive: a clear error, exit code 2.
  const fs::path d = temp_dir("firmware");
  const Result bad =
      run(std::string("run ") + HYPERDOG_SCENARIO_DIR "/stand_hold.yaml --firmware --out " + (d / "bad").string());
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("stand_hold.yaml: firmware-in-the-loop needs the controller drive"), std::string::npos)
      << bad.output;
  // A short gamepad scenario runs through the firmware; the summary says so.
  const fs::path f = d / "stand_up.yaml";
  std::ofstream(f) << "model: " << HYPERDOG_MODEL
                   << "\nduration_s: 1.0\ngamepad:\n  events:\n    - {t: 0.2, tap: start}\n";
  const Result ok = run("run " + f.string() + " --firmware --out " + (d / "out").string());
  ASSERT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(read_file(d / "out" / "summary.json").find("\"firmware_in_loop\": true"), std::string::npos);
  ASSERT_EQ(run("run " + f.string() + " --out " + (d / "ref").string()).code, 0);
  EXPECT_NE(read_file(d / "ref" / "summary.json").find("\"firmware_in_loop\": false"), std::string::npos);
}

// A shell command's standard output, its trailing newline removed; "" if it fails.
std::string shell(const std::string& cmd) {
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "";
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  if (pclose(p) != 0) return "";
  while (!r.output.empty() && r.output.back() == '\n') r.output.pop_back();
  return r.output;
}

// sha256sum of a file (coreutils: an oracle independent of sim/model/sha256).
std::string sha256sum(const fs::path& f) {
  return shell("sha256sum '" + f.string() + "' | cut -c1-64");
}

nlohmann::json provenance_of(const fs::path& summary) {
  return nlohmann::json::parse(read_file(summary)).at("provenance");
}

TEST(Cli, SummaryRecordsTheBuildTheModelTheDriveAndTheSeed) {
  const fs::path d = temp_dir("provenance");
  // The model, as the bundled one and as a copy with one comment more (meshes beside it).
  fs::copy(fs::path(HYPERDOG_MODEL).parent_path(), d / "models", fs::copy_options::recursive);
  std::ofstream(d / "models" / "hyperdog.urdf", std::ios::app) << "<!-- another revision -->\n";
  for (const auto& [name, model] : {std::pair{"a.yaml", std::string(HYPERDOG_MODEL)},
                                    std::pair{"b.yaml", (d / "models" / "hyperdog.urdf").string()}})
    std::ofstream(d / name) << "model: " << model
                            << "\nseed: 41\nduration_s: 0.5\ngamepad:\n  events:\n    - {t: 0.2, tap: start}\n";
  ASSERT_EQ(run("run " + (d / "a.yaml").string() + " --out " + (d / "a").string()).code, 0);
  ASSERT_EQ(run("run " + (d / "a.yaml").string() + " --seed 7 --firmware --out " + (d / "fw").string()).code, 0);
  ASSERT_EQ(run("run " + (d / "b.yaml").string() + " --out " + (d / "b").string()).code, 0);
  const nlohmann::json a = provenance_of(d / "a" / "summary.json"), fw = provenance_of(d / "fw" / "summary.json"),
                       b = provenance_of(d / "b" / "summary.json");

  // The commit: git's, when the source is a git checkout (its top level), else "unknown".
  const std::string src = HYPERDOG_SOURCE_DIR;
  const std::string top = shell("git -C '" + src + "' rev-parse --show-toplevel 2>/dev/null");
  const bool checkout = !top.empty() && fs::equivalent(top, src);
  const std::string head = checkout ? shell("git -C '" + src + "' rev-parse HEAD") : "unknown";
  const std::string commit = a.at("git_commit");
  if (checkout && commit != head) {
    // Committed since the build: the build's commit must be one of HEAD's ancestors.
    EXPECT_EQ(shell("git -C '" + src + "' merge-base --is-ancestor " + commit + " HEAD && echo ancestor"), "ancestor")
        << commit << " is neither HEAD (" << head << ") nor an ancestor of it";
  } else {
    EXPECT_EQ(commit, head);
  }
  if (checkout) {
    EXPECT_EQ(head.size(), 40u);
    EXPECT_TRUE(a.at("git_tree") == "clean" || a.at("git_tree") == "dirty") << a;
  } else {
    EXPECT_EQ(a.at("git_tree"), "unknown");
  }
  EXPECT_EQ(fw.at("git_commit"), a.at("git_commit"));

  // The model file's SHA-256; a changed file, another hash.
  EXPECT_EQ(a.at("model_sha256"), sha256sum(HYPERDOG_MODEL));
  EXPECT_EQ(b.at("model_sha256"), sha256sum(d / "models" / "hyperdog.urdf"));
  EXPECT_NE(b.at("model_sha256"), a.at("model_sha256"));

  // The drive, the firmware's source hash with the firmware, and the seed used.
  EXPECT_EQ(a.at("drive"), "controller");
  EXPECT_TRUE(a.at("firmware_sha256").is_null());
  EXPECT_EQ(a.at("seed"), 41);
  EXPECT_EQ(fw.at("drive"), "firmware");
  EXPECT_EQ(fw.at("seed"), 7);
  // The firmware hash recomputed from its definition: sha256sum over the manifest of the
  // controller's and the firmware's sources, sorted by path.
  const std::string manifest_cmd =
      "cd '" + src +
      "' && find controller firmware -type f \\( -name '*.c' -o -name '*.cpp' -o -name '*.h' -o -name '*.hpp' -o "
      "-name '*.ld' -o -name '*.cmake' -o -name CMakeLists.txt \\) | LC_ALL=C sort | xargs sha256sum | sha256sum | "
      "cut -c1-64";
  const std::string expected = shell(manifest_cmd);
  ASSERT_EQ(expected.size(), 64u) << manifest_cmd;
  EXPECT_EQ(fw.at("firmware_sha256"), expected);
}

TEST(Cli, BadCommandLineExitsTwo) {
  EXPECT_EQ(run("run").code, 2);
  EXPECT_EQ(run("frobnicate").code, 2);
  EXPECT_EQ(run("bench --seconds -3").code, 2);
}

}  // namespace

namespace {

TEST(Cli, VideoAndFramesOnSimulatedTime) {
  const fs::path d = temp_dir("video");
  std::ofstream(d / "short.yaml") << "model: " << HYPERDOG_MODEL << "\nduration_s: 1.0\ninitial: {drop_m: 0.01}\n";
  const Result r =
      run("run " + (d / "short.yaml").string() + " --out " + (d / "out").string() + " --video " +
          (d / "out" / "v.mp4").string() + " --frames " + (d / "png").string() + " --width 320 --height 240");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("(30 frames)"), std::string::npos) << r.output;
  EXPECT_GT(fs::file_size(d / "out" / "v.mp4"), 1000u);
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(d / "png")) pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, 30);  // 1 s at 30 fps
}

TEST(Cli, FramesShowTheScenarioTerrain) {
  // The same short run on flat ground and with a tall box beside the robot: the side camera's
  // first frame differs.
  const fs::path d = temp_dir("terrain_frames");
  const std::string head = "model: " + std::string(HYPERDOG_MODEL) + "\nduration_s: 0.1\ninitial: {drop_m: 0.01}\n";
  std::ofstream(d / "flat.yaml") << head;
  std::ofstream(d / "box.yaml")
      << head << "terrain:\n  pieces:\n    - box: {size_m: [0.3, 0.3, 0.4], position_m: [0.5, 0, 0.2]}\n";
  for (const char* n : {"flat", "box"})
    ASSERT_EQ(run("run " + (d / (std::string(n) + ".yaml")).string() + " --out " + (d / n).string() + " --frames " +
                  (d / n / "png").string() + " --camera side --width 160 --height 120")
                  .code,
              0);
  const std::string flat = read_file(d / "flat" / "png" / "frame_000000.png");
  const std::string box = read_file(d / "box" / "png" / "frame_000000.png");
  ASSERT_FALSE(flat.empty());
  EXPECT_NE(flat, box);
}

TEST(Cli, BadRenderOptionsFailBeforeTheRun) {
  const fs::path d = temp_dir("video_bad");
  for (const std::string& opt :
       {std::string("--camera orbit"), std::string("--width 7"), "--video " + (d / "missing" / "v.mp4").string()}) {
    const Result r =
        run(std::string("run ") + HYPERDOG_SCENARIO_DIR "/stand_hold.yaml --out " + (d / "out").string() + " " + opt);
    EXPECT_EQ(r.code, 2) << opt << r.output;
    EXPECT_FALSE(fs::exists(d / "out" / "telemetry.csv")) << opt;
  }
}

// Out-of-range values, duplicate keys and an impossible start through the CLI: exit code 2 and
// the file, line, key, value and range; the value just inside runs.
TEST(Cli, OutOfRangeValuesAndDuplicateKeysExitTwoNamingFileLineKeyAndRange) {
  const fs::path d = temp_dir("ranges");
  const std::string model = std::string("model: ") + HYPERDOG_MODEL + "\n";
  const std::string push = model + "duration_s: 0.3\ninitial: {drop_m: 0.002}\ndisturbances:\n  - push: {t: 0.1, ";
  const std::pair<std::string, std::string> cases[] = {
      {":5: key 'disturbances[0].push.force_N': 1e+308 is outside [-5000, 5000] N",
       push + "force_N: [1e308, 0, 0], duration_s: 0.1}\n"},
      {":3: key 'seed': given twice (first at line 2)", model + "seed: 1\nseed: 2\nduration_s: 1\n"},
      {":4: key 'initial.base_position_m': the base at z -0.5 m is below the terrain under it",
       model + "duration_s: 1\ninitial:\n  base_position_m: [0, 0, -0.5]\n"},
      {":3: key 'timestep_s': 0.01 s does not divide the controller's period 0.001 s, the IMU's 0.002 s and "
       "the PWM frame's 0.02 s into whole steps: allowed 0.001, 0.0005,",
       model + "duration_s: 1\ntimestep_s: 0.01\ngamepad:\n  events:\n    - {t: 0.5, tap: start}\n"},
      {":2: key 'duration_s': 0.0005 is outside [0.001, 86400] s", model + "duration_s: 0.0005\n"},
      {":2: key 'duration_s': 1e+18 is outside [0.001, 86400] s", model + "duration_s: 1e18\n"},
      {":2: key 'duration_s': telemetry.csv would be about", model + "duration_s: 86400\n"},
      {":4: key 'disturbances[0].payload.mass_kg': 1000 is outside (0, 15] kg",
       model + "duration_s: 1\ndisturbances:\n  - payload: {mass_kg: 1000}\n"},
      {":4: key 'initial.joints_deg.*_upper_joint': 500 is outside [-360, 360] deg",
       model + "duration_s: 1\ninitial:\n  joints_deg: {\"*_upper_joint\": 500}\n"},
  };
  int i = 0;
  for (const auto& [expected, text] : cases) {
    const fs::path f = d / ("case" + std::to_string(i++) + ".yaml");
    std::ofstream(f) << text;
    const Result r = run("run " + f.string() + " --out " + (d / "out").string());
    EXPECT_EQ(r.code, 2) << text << r.output;
    EXPECT_NE(r.output.find("error: " + f.string() + expected), std::string::npos) << expected << "\n" << r.output;
    EXPECT_FALSE(fs::exists(d / "out" / "telemetry.csv")) << text;
  }
  // Just inside: the largest force and one step run (exit 0: no expectations).
  const fs::path ok = d / "inside.yaml";
  std::ofstream(ok) << push + "force_N: [5000, 0, 0], duration_s: 0.001}\n";
  Result r = run("run " + ok.string() + " --out " + (d / "inside").string());
  EXPECT_EQ(r.code, 0) << r.output;
  std::ofstream(ok) << model + "duration_s: 0.001\n";
  r = run("run " + ok.string() + " --out " + (d / "one_step").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find(": 0.001 s simulated"), std::string::npos) << r.output;
}

}  // namespace
