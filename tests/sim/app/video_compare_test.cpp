// Two videos side by side (sim/app/video_compare.hpp) and the run's video HUD (sizes, off,
// each expectation's live state) as `hyperdog run` draws it into PNG frames.

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "render/video_reader.hpp"
#include "render/video_writer.hpp"
#include "sim/app/commands.hpp"
#include "sim/app/video_compare.hpp"
#include "tests/common/run_command.hpp"
#include "tests/common/test_files.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  return hyperdog::test::fresh_temp_dir("hyperdog_video_compare_test_" + std::to_string(getpid()) + "_" + name);
}

// Frame k of a test video: smooth patterns that move with k (so frames differ) and differ
// between the two inputs (`seed`).
render::Image pattern(int w, int h, int k, int seed) {
  render::Image img;
  img.width = w;
  img.height = h;
  img.rgb.resize(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<uint8_t>(128 + 100 * std::sin(x / 9.0 + k / 2.0 + seed));
      p[1] = static_cast<uint8_t>(128 + 100 * std::cos(y / 7.0 - k / 3.0));
      p[2] = static_cast<uint8_t>(40 + (k * 7 + seed * 50) % 170);
    }
  }
  return img;
}

void make_video(const std::string& path, int w, int h, int frames, double fps, int seed) {
  render::VideoWriter v(path, w, h, fps);
  for (int k = 0; k < frames; ++k) v.write(pattern(w, h, k, seed));
  v.close();
}

std::vector<render::Image> decode(const std::string& path) {
  render::VideoReader r(path);
  std::vector<render::Image> frames;
  render::Image img;
  double t_s = 0;
  while (r.read(img, t_s)) frames.push_back(img);
  return frames;
}

// Mean |difference| per channel between `a`'s w x h region at (ax, ay) and `b` at (0, 0).
double region_error(const render::Image& a, int ax, int ay, const render::Image& b, int w, int h) {
  double sum = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) sum += std::abs(a.pixel(ax + x, ay + y)[c] - b.pixel(x, y)[c]);
  return sum / (3.0 * w * h);
}

constexpr double kCodecTolerance = 6.0;  // mean per channel after two H.264 encodes (CRF 23)
constexpr double kDifferent = 12.0;      // another frame of the pattern is at least this far

TEST(SideBySide, WidthIsTheSumFramesTheLongerAndEachHalfIsItsInput) {
  // Left 160 x 120, 1 s; right 96 x 64, 1.5 s; both 30 fps; no labels.
  const fs::path d = temp_dir("halves");
  const std::string left = (d / "left.mp4").string(), right = (d / "right.mp4").string();
  const std::string out = (d / "out.mp4").string();
  make_video(left, 160, 120, 30, 30, 0);
  make_video(right, 96, 64, 45, 30, 1);
  const SideBySideInfo info = write_side_by_side(left, right, out, "", "");
  EXPECT_EQ(info.width, 256);
  EXPECT_EQ(info.height, 120);
  EXPECT_EQ(info.label_bar_px, 0);
  EXPECT_EQ(info.frames, 45);
  EXPECT_NEAR(info.fps, 30.0, 1e-9);

  const std::vector<render::Image> l = decode(left), r = decode(right), o = decode(out);
  ASSERT_EQ(l.size(), 30u);
  ASSERT_EQ(r.size(), 45u);
  ASSERT_EQ(o.size(), 45u);
  ASSERT_EQ(o[0].width, 256);
  ASSERT_EQ(o[0].height, 120);
  // Frame 0: the left half is the left input's first frame, the right (centred: 28 rows of
  // black above) the right input's.
  EXPECT_LT(region_error(o[0], 0, 0, l[0], 160, 120), kCodecTolerance);
  EXPECT_GT(region_error(o[0], 0, 0, l[10], 160, 120), kDifferent);
  EXPECT_LT(region_error(o[0], 160, 28, r[0], 96, 64), kCodecTolerance);
  render::Image black = pattern(96, 28, 0, 0);
  std::fill(black.rgb.begin(), black.rgb.end(), 0);
  EXPECT_LT(region_error(o[0], 160, 0, black, 96, 28), kCodecTolerance);
  // Frame by frame: frame 20 shows both inputs' frame 20; past the left's end (frame 40) the
  // left holds its last frame while the right goes on.
  EXPECT_LT(region_error(o[20], 0, 0, l[20], 160, 120), kCodecTolerance);
  EXPECT_LT(region_error(o[20], 160, 28, r[20], 96, 64), kCodecTolerance);
  EXPECT_GT(region_error(o[20], 160, 28, r[19], 96, 64), kDifferent);  // one frame off
  EXPECT_GT(region_error(o[20], 160, 28, r[21], 96, 64), kDifferent);
  EXPECT_GT(region_error(o[20], 0, 0, l[21], 160, 120), kDifferent);
  EXPECT_LT(region_error(o[40], 0, 0, l[29], 160, 120), kCodecTolerance);
  EXPECT_LT(region_error(o[40], 160, 28, r[40], 96, 64), kCodecTolerance);
  EXPECT_GT(region_error(o[40], 160, 28, r[29], 96, 64), kDifferent);
}

TEST(SideBySide, FramesMatchOnPresentationTimeAcrossRates) {
  // Left 30 fps, right 15 fps, both 1 s: 30 output frames at 30 fps; the right's frame j
  // shows on output frames 2j and 2j + 1.
  const fs::path d = temp_dir("rates");
  const std::string left = (d / "l.mp4").string(), right = (d / "r.mp4").string(), out = (d / "o.mp4").string();
  make_video(left, 64, 48, 30, 30, 0);
  make_video(right, 64, 48, 15, 15, 1);
  const SideBySideInfo info = write_side_by_side(left, right, out, "", "");
  EXPECT_EQ(info.frames, 30);
  const std::vector<render::Image> r = decode(right), o = decode(out);
  ASSERT_EQ(o.size(), 30u);
  for (int k : {2, 3, 12, 13, 29}) {
    EXPECT_LT(region_error(o[k], 64, 0, r[k / 2], 64, 48), kCodecTolerance) << k;
    const int neighbour = k / 2 == 14 ? 13 : k / 2 + 1;  // one input frame off
    EXPECT_GT(region_error(o[k], 64, 0, r[neighbour], 64, 48), kDifferent) << k;
  }
}

TEST(SideBySide, LabelsGoInABarAboveTheirHalves) {
  // With labels: a dark bar above the videos, light text pixels in each half's part of it
  // (only where a label is given), the videos below it.
  const fs::path d = temp_dir("labels");
  const std::string left = (d / "l.mp4").string(), right = (d / "r.mp4").string();
  make_video(left, 160, 120, 10, 30, 0);
  make_video(right, 160, 120, 10, 30, 1);
  const auto lit_in = [](const render::Image& img, int x0, int x1, int bar_px) {
    int n = 0;
    for (int y = 0; y < bar_px; ++y)
      for (int x = x0; x < x1; ++x) n += img.pixel(x, y)[1] > 150;
    return n;
  };
  const std::string both = (d / "both.mp4").string(), one = (d / "one.mp4").string();
  const SideBySideInfo info = write_side_by_side(left, right, both, "baseline", "candidate");
  ASSERT_GT(info.label_bar_px, 8);
  EXPECT_EQ(info.height, 120 + info.label_bar_px);
  const std::vector<render::Image> o = decode(both), l = decode(left);
  EXPECT_GT(lit_in(o[0], 0, 160, info.label_bar_px), 30);
  EXPECT_GT(lit_in(o[0], 160, 320, info.label_bar_px), 30);
  EXPECT_LT(region_error(o[0], 0, info.label_bar_px, l[0], 160, 120), kCodecTolerance);
  write_side_by_side(left, right, one, "baseline", "");
  const std::vector<render::Image> o1 = decode(one);
  EXPECT_GT(lit_in(o1[0], 0, 160, info.label_bar_px), 30);
  EXPECT_EQ(lit_in(o1[0], 160, 320, info.label_bar_px), 0);
}

// The RenderError message of write_side_by_side, or "" without one.
std::string error_of(const std::string& left, const std::string& right, const std::string& out) {
  try {
    write_side_by_side(left, right, out, "a", "b");
  } catch (const render::RenderError& e) {
    return e.what();
  }
  return "";
}

TEST(SideBySide, BadInputsAreErrorsNamingTheFile) {
  const fs::path d = temp_dir("bad");
  const std::string good = (d / "good.mp4").string(), out = (d / "out.mp4").string();
  make_video(good, 64, 48, 5, 30, 0);
  const std::string missing = (d / "missing.mp4").string(), text = (d / "text.mp4").string();
  std::ofstream(text) << "not a video\n";
  for (const std::string& bad : {missing, text}) {
    for (int side = 0; side < 2; ++side) {
      const std::string e = side == 0 ? error_of(bad, good, out) : error_of(good, bad, out);
      EXPECT_NE(e.find("video " + bad + ": "), std::string::npos) << e;
      EXPECT_FALSE(fs::exists(out)) << e;  // inputs are checked before the output is made
    }
  }
  // The output may not be an input; an unwritable output is named and nothing is left.
  EXPECT_NE(error_of(good, good, good).find("the output is the input"), std::string::npos);
  EXPECT_GT(fs::file_size(good), 100u);
  const std::string unwritable = (d / "no_such_dir" / "out.mp4").string();
  EXPECT_NE(error_of(good, good, unwritable).find("video " + unwritable + ": "), std::string::npos);
  EXPECT_EQ(error_of(good, good, out), "");
  EXPECT_TRUE(fs::exists(out));
}

hyperdog::test::CommandResult run_cli(const std::string& args) {
  return hyperdog::test::run_command(std::string(HYPERDOG_BIN) + " " + args);
}

TEST(SideBySide, CliWritesTheVideoAndExitsTwoOnBadInput) {
  const fs::path d = temp_dir("cli");
  const std::string a = (d / "a.mp4").string(), b = (d / "b.mp4").string(), out = (d / "ab.mp4").string();
  make_video(a, 64, 48, 10, 30, 0);
  make_video(b, 64, 48, 20, 30, 1);
  hyperdog::test::CommandResult r = run_cli("video-compare " + a + " " + b + " --out " + out + " --labels base,cand");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("20 frames, 128x"), std::string::npos) << r.output;
  EXPECT_EQ(decode(out).size(), 20u);
  const std::string missing = (d / "nope.mp4").string();
  r = run_cli("video-compare " + missing + " " + b + " --out " + (d / "x.mp4").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("error: video " + missing + ": "), std::string::npos) << r.output;
  r = run_cli("video-compare " + a + " " + b + " --out " + (d / "x.mp4").string() + " --labels onlyone");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--labels 'onlyone'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "x.mp4"));
}

// The run's HUD, in PNG frames of `hyperdog run --frames` (320 x 240: glyphs 1x).

render::Image read_png(const fs::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  render::Image img;
  if (!png_image_begin_read_from_file(&png, path.c_str())) return img;
  png.format = PNG_FORMAT_RGB;
  img.width = static_cast<int>(png.width);
  img.height = static_cast<int>(png.height);
  img.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, img.rgb.data(), 0, nullptr)) img = {};
  return img;
}

// Frame 0 of a 0.1 s run at 10 fps with `expect` (YAML list items) and `options`.
render::Image first_frame(const fs::path& d, const std::string& name, const std::string& expect,
                          render::RenderOptions options) {
  const fs::path scenario = d / (name + ".yaml");
  std::ofstream(scenario) << "model: " << HYPERDOG_MODEL << "\nduration_s: 0.1\ninitial: {drop_m: 0.01}\n"
                          << (expect.empty() ? "" : "expect:\n" + expect);
  RunArgs args;
  args.scenario = scenario.string();
  args.out_dir = (d / name).string();
  args.quiet = true;
  args.video.frames_dir = (d / name / "png").string();
  options.width = 320;
  options.height = 240;
  options.fps = 10;
  args.video.render = options;
  const int code = run_command(args);
  EXPECT_TRUE(code == kExitOk || code == kExitFailed) << name << ": exit " << code;
  return read_png(d / name / "png" / "frame_000000.png");
}

TEST(RunHud, EachExpectationsLiveStateIsColouredAtTheBottomLeft) {
  // Three expectations at t = 0: a height band the robot is below (failed for good), one it is
  // in (passing), a distance not yet covered (pending). Their tags' top rows (pure fill) at
  // x = 5, y = 208, 218, 228; without expectations the same pixels are the scene.
  const fs::path d = temp_dir("hud_expect");
  const render::Image img = first_frame(d, "three",
                                        "  - height: {min_m: 1.0}\n  - height: {min_m: 0.01}\n"
                                        "  - distance: {min_m: 1.0}\n",
                                        {});
  const render::Image none = first_frame(d, "none", "", {});
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(none.width, 320);
  const uint8_t* failed = img.pixel(5, 208);
  const uint8_t* passing = img.pixel(5, 218);
  const uint8_t* pending = img.pixel(5, 228);
  EXPECT_GT(failed[0], 150);
  EXPECT_LT(failed[1], 80);
  EXPECT_GT(passing[1], 120);
  EXPECT_LT(passing[0], 80);
  EXPECT_LT(std::abs(pending[0] - pending[1]), 20);
  EXPECT_LT(pending[0], 120);
  for (int y : {208, 218, 228})
    EXPECT_NE(std::vector<uint8_t>(img.pixel(5, y), img.pixel(5, y) + 3),
              std::vector<uint8_t>(none.pixel(5, y), none.pixel(5, y) + 3))
        << y;
}

// Rows from the top where column 1 of `on` is `off` darkened by the HUD panel (x 0.45).
int panel_rows(const render::Image& on, const render::Image& off) {
  int rows = 0;
  while (rows < on.height && off.pixel(1, rows)[0] > 4 &&
         on.pixel(1, rows)[0] == static_cast<uint8_t>(off.pixel(1, rows)[0] * 0.45f))
    ++rows;
  return rows;
}

TEST(RunHud, OffNormalAndLarge) {
  // --hud off draws nothing: the normal HUD's panel is the off frame darkened, and that
  // panel is twice as tall with --hud large (1.5 x 1 rounds to 2x glyphs); away from the HUD
  // all three frames are the same.
  const fs::path d = temp_dir("hud_size");
  render::RenderOptions off, normal, large;
  off.hud = false;
  large.hud_scale = render::parse_hud_size("large");
  const render::Image a = first_frame(d, "off", "", off);
  const render::Image b = first_frame(d, "normal", "", normal);
  const render::Image c = first_frame(d, "large", "", large);
  ASSERT_EQ(a.width, 320);
  const int rows_normal = panel_rows(b, a), rows_large = panel_rows(c, a);
  EXPECT_GT(rows_normal, 40);
  EXPECT_EQ(rows_large, 2 * rows_normal);
  EXPECT_EQ(panel_rows(a, a), 0);
  for (const render::Image* img : {&b, &c})
    EXPECT_EQ(std::vector<uint8_t>(img->pixel(300, 200), img->pixel(300, 200) + 3),
              std::vector<uint8_t>(a.pixel(300, 200), a.pixel(300, 200) + 3));
}

}  // namespace
}  // namespace hyperdog::sim
