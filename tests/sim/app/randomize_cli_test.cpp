// `randomize:` through the hyperdog command: the draws in summary.json and the run's report,
// the same seed giving the same run bit for bit, another seed other draws, and every kind of
// bad range exit code 2 naming the file, the line and the key.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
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
  return hyperdog::test::fresh_temp_dir("hyperdog_randomize_cli_test_" + name);
}

// summary.json without the lines that measure the wall clock.
std::string summary_without_wall_time(const fs::path& p) {
  std::istringstream in(read_file(p));
  std::string out, line;
  while (std::getline(in, line))
    if (line.find("wall_time_s") == std::string::npos && line.find("steps_per_second") == std::string::npos &&
        line.find("realtime_factor") == std::string::npos)
      out += line + "\n";
  return out;
}

// The "randomized": {...} block of a summary.json ("" if none).
std::string randomized_block(const fs::path& p) {
  const std::string s = read_file(p);
  const size_t at = s.find("\"randomized\"");
  return at == std::string::npos ? "" : s.substr(at, s.find('}', at) - at + 1);
}

// Standing up on the controller for 0.5 s with every kind of range.
std::string randomized_stand() {
  return std::string("model: ") + HYPERDOG_MODEL +
         "\nseed: 1\nduration_s: 0.5\ngamepad:\n  events:\n    - {t: 0.1, tap: start}\nrandomize:\n"
         "  ground_friction: [0.6, 1.0]\n  robot_friction: [0.8, 1.2]\n  payload_mass_kg: [0.2, 1.0]\n"
         "  payload_offset_m: [[-0.03, 0.03], [-0.02, 0.02], [0.03, 0.06]]\n  link_mass_scale: [0.95, 1.05]\n"
         "  servo_torque_scale: [0.85, 1.15]\n  servo_deadband_deg: [0.2, 0.5]\n  sensor_noise_scale: [0.5, 2.0]\n"
         "  pwm_phase_ms: [0, 19]\n  drop_m: [0.0, 0.01]\n  yaw_deg: [-20, 20]\n";
}

TEST(RandomizeCli, SameSeedSameRunBitForBitOtherSeedOtherDraws) {
  const fs::path d = temp_dir("determinism");
  const fs::path f = d / "stand.yaml";
  std::ofstream(f) << randomized_stand();
  std::string telemetry[2], summary[2];
  for (int k = 0; k < 2; ++k) {
    const Result r = run("run " + f.string() + " --seed 3 --out " + (d / "out").string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("  randomized: ground_friction 0."), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(" yaw_deg "), std::string::npos) << r.output;
    telemetry[k] = read_file(d / "out" / "telemetry.csv");
    summary[k] = summary_without_wall_time(d / "out" / "summary.json");
  }
  EXPECT_EQ(telemetry[0], telemetry[1]);
  EXPECT_EQ(summary[0], summary[1]);
  const std::string three = randomized_block(d / "out" / "summary.json");
  for (const char* key : {"ground_friction", "robot_friction", "payload_mass_kg", "payload_offset_m.x",
                          "payload_offset_m.y", "payload_offset_m.z", "link_mass_scale", "servo_torque_scale",
                          "servo_deadband_deg", "sensor_noise_scale", "pwm_phase_ms", "drop_m", "yaw_deg"})
    EXPECT_NE(three.find(std::string("\"") + key + "\": "), std::string::npos) << key << " in " << three;
  // Another seed: other draws, another run.
  ASSERT_EQ(run("run " + f.string() + " --seed 4 --out " + (d / "four").string()).code, 0);
  EXPECT_NE(randomized_block(d / "four" / "summary.json"), three);
  EXPECT_NE(read_file(d / "four" / "telemetry.csv"), telemetry[0]);
  // A scenario without the section has no "randomized" key.
  const fs::path plain = d / "plain.yaml";
  std::ofstream(plain) << "model: " << HYPERDOG_MODEL << "\nduration_s: 0.05\n";
  ASSERT_EQ(run("run " + plain.string() + " --out " + (d / "plain").string()).code, 0);
  EXPECT_EQ(read_file(d / "plain" / "summary.json").find("randomized"), std::string::npos);
}

TEST(RandomizeCli, BadRangesExitTwoNamingFileLineAndKey) {
  const fs::path d = temp_dir("bad");
  const std::string head = std::string("model: ") + HYPERDOG_MODEL + "\nduration_s: 0.1\nrandomize:\n";
  const std::pair<const char*, std::string> cases[] = {
      {":4: unknown key 'randomize.friction'", head + "  friction: [0.5, 1]\n"},
      {":4: key 'randomize.ground_friction': min 1 is above max 0.5", head + "  ground_friction: [1, 0.5]\n"},
      {":4: key 'randomize.ground_friction': min -0.2 is outside [0, 10]", head + "  ground_friction: [-0.2, 0.5]\n"},
      {":5: key 'randomize.link_mass_scale': min 0 is outside (0, 10]",
       head + "  ground_friction: [0.5, 1]\n  link_mass_scale: [0, 1]\n"},
      {":4: key 'randomize.servo_torque_scale': must be a range [min, max] of two numbers",
       head + "  servo_torque_scale: 1.1\n"},
      // Found when the run is built: a deadband the servo model cannot have.
      {":4: key 'randomize.servo_deadband_deg': a deadband of 6 deg is not below",
       head + "  servo_deadband_deg: [6, 6]\n"},
  };
  int i = 0;
  for (const auto& [expected, text] : cases) {
    const fs::path f = d / ("case" + std::to_string(i++) + ".yaml");
    std::ofstream(f) << text;
    const Result r = run("run " + f.string() + " --out " + (d / "out").string());
    EXPECT_EQ(r.code, 2) << text << r.output;
    EXPECT_NE(r.output.find(f.string() + expected), std::string::npos) << expected << " in: " << r.output;
    EXPECT_FALSE(fs::exists(d / "out" / "summary.json")) << text;
  }
}

}  // namespace
