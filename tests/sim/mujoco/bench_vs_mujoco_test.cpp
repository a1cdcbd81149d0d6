// hyperdog_bench_vs_mujoco and `hyperdog bench --vs-mujoco`: a short run prints every workload
// with both rates and a ratio; bad input is exit code 2 with a message; the `hyperdog` program
// itself never loads MuJoCo.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "tests/common/run_command.hpp"

namespace {

using hyperdog::test::run_command;
namespace fs = std::filesystem;

const std::string kBench = HYPERDOG_BENCH_VS_MUJOCO;
const std::string kHyperdog = HYPERDOG_BIN;

void expect_every_workload(const std::string& out) {
  for (const char* key : {"stand", "step_in_place", "trot"}) {
    // "  stand          MuJoCo    64571 steps/s  twin    40534 steps/s  twin/MuJoCo 0.625 (min 0.554, max 0.636)"
    const size_t at = out.find(std::string("\n  ") + key + " ");
    ASSERT_NE(at, std::string::npos) << key << " row missing in:\n" << out;
    char name[32] = {};
    double mujoco = 0, twin = 0, ratio = 0, lo = 0, hi = 0;
    const int fields =
        std::sscanf(out.c_str() + at, " %31s MuJoCo %lf steps/s twin %lf steps/s twin/MuJoCo %lf (min %lf, max %lf)",
                    name, &mujoco, &twin, &ratio, &lo, &hi);
    EXPECT_EQ(fields, 6) << key << " row malformed in:\n" << out;
    EXPECT_GT(mujoco, 0.0) << key;
    EXPECT_GT(twin, 0.0) << key;
    EXPECT_LE(lo, ratio) << key;
    EXPECT_LE(ratio, hi) << key;
  }
  EXPECT_NE(out.find("forward MuJoCo"), std::string::npos) << out;
  EXPECT_NE(out.find("CPU: "), std::string::npos) << out;
  EXPECT_EQ(out.find("DOWN"), std::string::npos) << out;
}

TEST(BenchVsMujoco, ShortRunPrintsEveryWorkloadWithARatio) {
  const auto r = run_command(kBench + " --seconds 0.2 --repeat 1");
  EXPECT_EQ(r.code, 0) << r.output;
  expect_every_workload(r.output);
}

// The check that both robots stand: with MuJoCo's servos off its robot falls, and the run says so.
TEST(BenchVsMujoco, AFallenRobotIsDownAndExitCodeOne) {
  const auto r = run_command(kBench + " --seconds 0.2 --repeat 1 --servo-gain-scale 0");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("DOWN"), std::string::npos) << r.output;
}

TEST(BenchVsMujoco, HyperdogBenchRunsTheProgramBesideIt) {
  const auto r = run_command(kHyperdog + " bench --vs-mujoco --seconds 0.2 --repeat 2");
  EXPECT_EQ(r.code, 0) << r.output;
  expect_every_workload(r.output);
  EXPECT_NE(r.output.find("2 alternating pairs"), std::string::npos) << r.output;
}

TEST(BenchVsMujoco, WritesAnMjcfFile) {
  const fs::path file = fs::temp_directory_path() / ("hyperdog_mjcf_" + std::to_string(getpid()) + ".xml");
  const auto r = run_command(kBench + " --write-mjcf " + file.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("16 moving joints, 12 servo actuators"), std::string::npos) << r.output;
  EXPECT_GT(fs::file_size(file), 1000u);
  fs::remove(file);
}

TEST(BenchVsMujoco, BadInputIsExitCodeTwo) {
  auto r = run_command(kBench + " --seconds -1");
  EXPECT_EQ(r.code, 2) << r.output;
  r = run_command(kBench + " --model /nonexistent/robot.urdf --seconds 0.1 --repeat 1");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/robot.urdf"), std::string::npos) << r.output;
  r = run_command(kBench + " --write-mjcf /nonexistent/dir/model.xml");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/dir/model.xml"), std::string::npos) << r.output;
  r = run_command(kHyperdog + " bench --vs-mujoco --soak " + std::string(HYPERDOG_MODEL));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--vs-mujoco and --soak"), std::string::npos) << r.output;
}

// A hyperdog without the program beside it (a copy in another folder) says where it looked.
TEST(BenchVsMujoco, MissingProgramIsExitCodeTwo) {
  const fs::path dir = fs::temp_directory_path() / ("hyperdog_alone_" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::copy_file(kHyperdog, dir / "hyperdog", fs::copy_options::overwrite_existing);
  const auto r = run_command((dir / "hyperdog").string() + " bench --vs-mujoco --seconds 0.1");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find((dir / "hyperdog_bench_vs_mujoco").string()), std::string::npos) << r.output;
  fs::remove_all(dir);
}

// MuJoCo is linked into the benchmark program only.
TEST(BenchVsMujoco, HyperdogDoesNotLinkMujoco) {
  const auto main = run_command("ldd " + kHyperdog);
  ASSERT_EQ(main.code, 0) << main.output;
  EXPECT_EQ(main.output.find("libmujoco"), std::string::npos) << main.output;
  const auto bench = run_command("ldd " + kBench);
  EXPECT_NE(bench.output.find("libmujoco"), std::string::npos) << bench.output;
}

}  // namespace
