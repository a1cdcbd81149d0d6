// Two videos side by side: decode both, compose frame by frame on presentation time, encode.

#include "sim/app/video_compare.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "render/backend.hpp"
#include "render/font5x7.hpp"
#include "render/hud.hpp"
#include "sim/app/commands.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

constexpr double kFallbackFps = 30.0;  // for inputs that state no frame rate [frames/s]
constexpr render::Rgb kBarRgb = {32, 32, 36};
constexpr render::Rgb kLabelRgb = {240, 240, 240};

// One input: the frame on screen and the one read ahead.
struct Track {
  explicit Track(const std::string& path) : reader(render::backend().video_reader(path)) {}
  std::unique_ptr<render::VideoSource> reader;  // from the renderer module
  render::Image current, next;
  double current_t_s = 0.0, next_t_s = 0.0;
  bool has_next = false;
  double end_s = 0.0;  // known once the input is exhausted: last frame's time + one frame
  double fps = 0.0;

  void read_ahead() { has_next = reader->read(next, next_t_s); }
  // Shows every frame due by `t_s`; the last frame stays once the input is exhausted.
  void advance(double t_s) {
    while (has_next && next_t_s <= t_s) {
      std::swap(current, next);
      current_t_s = next_t_s;
      read_ahead();
      if (!has_next) end_s = current_t_s + 1.0 / fps;
    }
  }
};

int even_up(int v) {
  return v + (v & 1);
}

// Copies `src` into `dst` with its top-left corner at (x0, y0), clipped to w x h px (a
// stream whose size changes midway cannot spill into the other half).
void blit(render::Image& dst, const render::Image& src, int x0, int y0, int w, int h) {
  const int cols = std::min(src.width, w), rows = std::min(src.height, h);
  for (int y = 0; y < rows; ++y) std::memcpy(dst.pixel(x0, y0 + y), src.pixel(0, y), static_cast<size_t>(cols) * 3);
}

void draw_label(render::Image& image, const std::string& label, int x0, int w, int bar_px, int scale) {
  if (label.empty()) return;
  const int tw = render::text_width_px(label, scale);
  const int x = x0 + std::max(0, (w - tw) / 2);
  const int y = (bar_px - render::font::kGlyphHeight_px * scale) / 2;
  render::draw_text(image, x, y, label, kLabelRgb, scale);
}

// Splits "A,B" at its one comma; false if there is not exactly one.
bool split_labels(const std::string& text, std::string& a, std::string& b) {
  const size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) return false;
  a = text.substr(0, comma);
  b = text.substr(comma + 1);
  return true;
}

}  // namespace

SideBySideInfo write_side_by_side(const std::string& left_mp4, const std::string& right_mp4, const std::string& out_mp4,
                                  const std::string& left_label, const std::string& right_label) {
  // Inputs first (a missing or bad one fails before the output is touched), each with its first frame.
  std::error_code ec;
  for (const std::string& in : {left_mp4, right_mp4}) {
    if (fs::exists(out_mp4, ec) && fs::equivalent(in, out_mp4, ec))
      throw render::RenderError("video " + out_mp4 + ": the output is the input " + in);
  }
  Track tracks[2] = {Track(left_mp4), Track(right_mp4)};
  SideBySideInfo info;
  info.fps = std::max(tracks[0].reader->fps(), tracks[1].reader->fps());
  if (!(info.fps > 0.0)) info.fps = kFallbackFps;
  for (Track& t : tracks) {
    t.fps = t.reader->fps() > 0.0 ? t.reader->fps() : info.fps;
    t.read_ahead();
    if (!t.has_next) throw render::RenderError("video " + t.reader->path() + ": no frames");
  }

  // Layout: label bar on top, left and right side by side below it, each centred vertically.
  const int w0 = tracks[0].reader->width(), w1 = tracks[1].reader->width();
  const int video_h = std::max(tracks[0].reader->height(), tracks[1].reader->height());
  const int scale = render::hud_scale(video_h);
  info.label_bar_px =
      left_label.empty() && right_label.empty() ? 0 : even_up((render::font::kGlyphHeight_px + 6) * scale);
  info.width = even_up(w0 + w1);
  info.height = even_up(info.label_bar_px + video_h);
  render::Image canvas;
  canvas.width = info.width;
  canvas.height = info.height;
  canvas.rgb.assign(static_cast<size_t>(info.width) * info.height * 3, 0);
  render::fill_rect(canvas, 0, 0, info.width, info.label_bar_px, kBarRgb);
  draw_label(canvas, left_label, 0, w0, info.label_bar_px, scale);
  draw_label(canvas, right_label, w0, w1, info.label_bar_px, scale);

  // Frame k at k / fps until both inputs are exhausted and the longer one's last frame has had its time.
  std::unique_ptr<render::ImageSink> video;
  try {
    video = render::backend().video_writer(out_mp4, info.width, info.height, info.fps);
    const double half_frame_s = 0.5 / info.fps;
    for (int64_t k = 0;; ++k) {
      const double t_s = static_cast<double>(k) / info.fps;
      for (Track& t : tracks) t.advance(t_s + half_frame_s);
      if (!tracks[0].has_next && !tracks[1].has_next &&
          t_s + half_frame_s >= std::max(tracks[0].end_s, tracks[1].end_s))
        break;
      for (int i = 0; i < 2; ++i) {
        const render::Image& img = tracks[i].current;
        const int top = std::max(0, (video_h - img.height) / 2);
        blit(canvas, img, i == 0 ? 0 : w0, info.label_bar_px + top, i == 0 ? w0 : w1, video_h - top);
      }
      video->write(canvas);
    }
    video->close();
  } catch (...) {
    video.reset();
    fs::remove(out_mp4, ec);
    throw;
  }
  info.frames = video->frames_written();
  return info;
}

int video_compare_command(const VideoCompareArgs& args) {
  std::string left_label = fs::path(args.left).filename().string();
  std::string right_label = fs::path(args.right).filename().string();
  if (!args.labels.empty() && !split_labels(args.labels, left_label, right_label)) {
    std::fprintf(stderr, "error: --labels '%s': expected two labels separated by one comma (A,B)\n",
                 args.labels.c_str());
    return kExitBadInput;
  }
  try {
    const SideBySideInfo info = write_side_by_side(args.left, args.right, args.out, left_label, right_label);
    if (!args.quiet)
      std::printf("video: %s (%lld frames, %dx%d, %g fps)\n", args.out.c_str(), static_cast<long long>(info.frames),
                  info.width, info.height, info.fps);
    return kExitOk;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace hyperdog::sim
