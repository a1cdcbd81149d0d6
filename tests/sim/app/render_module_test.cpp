// The renderer as a module (render/backend.hpp): a headless `hyperdog run` never loads OSMesa,
// Mesa's LLVM or FFmpeg, `run --video` does (through libhyperdog_render.so), a module that
// cannot be loaded is a clear error, and `bench --memory` reports sane figures.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/common/run_command.hpp"
#include "tests/common/test_files.hpp"

namespace {

namespace fs = std::filesystem;

using Result = hyperdog::test::CommandResult;

// The libraries only rendering needs: the module, the GL, Mesa's JIT and the codecs.
const std::vector<std::string> kRenderLibraries = {"libhyperdog_render.so", "libOSMesa.so",   "libLLVM",
                                                   "libavcodec.so",         "libavformat.so", "libswscale.so"};

const std::string kScenario = std::string(HYPERDOG_SUITE_SCENARIOS) + "/hold_short.yaml";

Result hyperdog(const std::string& env, const std::string& args) {
  return hyperdog::test::run_command(env + " " + HYPERDOG_BIN + " " + args);
}

fs::path temp_dir(const std::string& name) {
  return hyperdog::test::fresh_temp_dir("hyperdog_render_module_test_" + name);
}

// The dynamic loader's report (LD_DEBUG=libs) names every library it initialises.
bool loads(const Result& r, const std::string& library) {
  std::istringstream in(r.output);
  for (std::string line; std::getline(in, line);)
    if (line.find("calling init: ") != std::string::npos && line.find("/" + library) != std::string::npos) return true;
  return false;
}

const char* kVideoOptions = " --fps 5 --width 64 --height 48 --hud off";

TEST(RenderModule, HeadlessRunLoadsNoRenderingLibrary) {
  const fs::path d = temp_dir("headless");
  const Result r = hyperdog("LD_DEBUG=libs", "run " + kScenario + " --quiet --out " + (d / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_TRUE(loads(r, "libstdc++")) << "LD_DEBUG gave no report:\n" << r.output.substr(0, 2000);
  for (const std::string& lib : kRenderLibraries) EXPECT_FALSE(loads(r, lib)) << lib << " loaded by a headless run";
}

TEST(RenderModule, VideoRunLoadsTheModuleAndItsLibraries) {
  const fs::path d = temp_dir("video");
  const fs::path mp4 = d / "out" / "v.mp4";
  const Result r = hyperdog("LD_DEBUG=libs", "run " + kScenario + " --quiet --out " + (d / "out").string() +
                                                 " --video " + mp4.string() + kVideoOptions);
  ASSERT_EQ(r.code, 0) << r.output.substr(r.output.size() > 4000 ? r.output.size() - 4000 : 0);
  for (const std::string& lib : kRenderLibraries) EXPECT_TRUE(loads(r, lib)) << lib << " not loaded by run --video";
  std::error_code ec;
  EXPECT_GT(fs::file_size(mp4, ec), 0u) << mp4;
}

// A module that cannot be loaded: exit code 2 and a message naming the file, for every command
// that renders; a headless run does not need it.
TEST(RenderModule, MissingModuleIsExitTwoNamingTheFile) {
  const fs::path d = temp_dir("missing");
  const std::string missing = (d / "nowhere" / "libhyperdog_render.so").string();
  const std::string env = "HYPERDOG_RENDER_MODULE=" + missing;
  const std::string out = " --quiet --out " + (d / "out").string();

  const Result video = hyperdog(env, "run " + kScenario + out + " --video " + (d / "v.mp4").string() + kVideoOptions);
  EXPECT_EQ(video.code, 2) << video.output;
  EXPECT_NE(video.output.find("renderer module"), std::string::npos) << video.output;
  EXPECT_NE(video.output.find(missing), std::string::npos) << video.output;
  EXPECT_NE(video.output.find("cannot open shared object file"), std::string::npos) << video.output;

  const Result check = hyperdog(env, std::string("render-check ") + HYPERDOG_MODEL);
  EXPECT_EQ(check.code, 2) << check.output;
  EXPECT_NE(check.output.find(missing), std::string::npos) << check.output;

  const Result compare = hyperdog(env, "video-compare a.mp4 b.mp4 --out " + (d / "ab.mp4").string());
  EXPECT_EQ(compare.code, 2) << compare.output;
  EXPECT_NE(compare.output.find(missing), std::string::npos) << compare.output;

  const Result headless = hyperdog(env, "run " + kScenario + out);
  EXPECT_EQ(headless.code, 0) << headless.output;
}

// A file that is no module (here: a text file) is named with the loader's reason.
TEST(RenderModule, NotAModuleIsExitTwo) {
  const fs::path d = temp_dir("bad");
  const fs::path bad = d / "libhyperdog_render.so";
  { std::ofstream(bad) << "not a shared object\n"; }
  const Result r =
      hyperdog("HYPERDOG_RENDER_MODULE=" + bad.string(), "run " + kScenario + " --quiet --out " + (d / "out").string() +
                                                             " --video " + (d / "v.mp4").string() + kVideoOptions);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(bad.string()), std::string::npos) << r.output;
}

// The number after `label` ... "peak RSS" on the line starting with `label`, in MiB; -1 if absent.
double figure(const std::string& text, const std::string& label, const std::string& key) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.find(label) == std::string::npos) continue;
    const size_t at = line.find(key);
    if (at == std::string::npos) continue;
    return std::stod(line.substr(at + key.size()));
  }
  return -1.0;
}

// `bench --memory` on a short scenario and a small suite: the headless run smaller than the
// video run and with fewer shared objects mapped; the suite's figures consistent.
TEST(RenderModule, BenchMemoryReportsSaneFigures) {
  const Result r =
      hyperdog("", "bench --memory --memory-scenario " + kScenario + " --memory-suite " + HYPERDOG_SUITE_SCENARIOS);
  ASSERT_EQ(r.code, 0) << r.output;
  const double headless = figure(r.output, "(headless)", "peak RSS");
  const double video = figure(r.output, "--video", "peak RSS");
  const double headless_libs = figure(r.output, "(headless)", "shared objects mapped");
  const double video_libs = figure(r.output, "--video", "shared objects mapped");
  const double parent = figure(r.output, "parent", "peak RSS");
  const double largest = figure(r.output, "largest run", "peak RSS");
  const double sum = figure(r.output, "highest sum", "RSS");
  const double bound = figure(r.output, "upper bound", "bound");
  const double pss = figure(r.output, "highest sum", "Pss");
  EXPECT_GT(headless, 5.0) << r.output;
  EXPECT_LT(headless, 1000.0) << r.output;
  EXPECT_GT(video, headless) << r.output;
  EXPECT_GT(headless_libs, 5.0) << r.output;
  EXPECT_GE(video_libs, headless_libs + 20) << r.output;
  EXPECT_GT(parent, 1.0) << r.output;
  EXPECT_GT(largest, 1.0) << r.output;
  EXPECT_GT(sum, 1.0) << r.output;
  EXPECT_GT(pss, 1.0) << r.output;
  EXPECT_LE(pss, sum + 0.05) << r.output;
  EXPECT_GE(bound + 0.05, sum) << r.output;
  EXPECT_TRUE(r.output.find("at most 1 at once") != std::string::npos ||
              r.output.find("at most 2 at once") != std::string::npos)
      << r.output;

  const Result bad = hyperdog("", "bench --memory --memory-scenario /nonexistent.yaml");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("/nonexistent.yaml"), std::string::npos) << bad.output;
}

}  // namespace
