// The MP4 writer, checked by reading the file back through libavformat/libavcodec (not our
// code): H.264, yuv420p, the requested size, duration x fps frames, pictures like the input.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include "render/frame_sampler.hpp"
#include "render/renderer.hpp"
#include "render/video_reader.hpp"
#include "render/video_writer.hpp"
#include "render_test_util.hpp"

namespace hyperdog::render {
namespace {

// What the FFmpeg libraries say about a video file.
struct VideoInfo {
  AVCodecID codec = AV_CODEC_ID_NONE;
  int width = 0, height = 0;
  int pix_fmt = -1;
  double fps = 0;
  double duration_s = 0;
  int64_t decoded_frames = 0;
  Image first;  // first decoded frame, back in RGB
};

VideoInfo read_video(const std::string& path) {
  VideoInfo info;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) return info;
  avformat_find_stream_info(fmt, nullptr);
  const int s = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (s < 0) {
    avformat_close_input(&fmt);
    return info;
  }
  // Stream parameters.
  const AVCodecParameters* par = fmt->streams[s]->codecpar;
  info.codec = par->codec_id;
  info.width = par->width;
  info.height = par->height;
  info.pix_fmt = par->format;
  info.fps = av_q2d(fmt->streams[s]->avg_frame_rate);
  info.duration_s = fmt->duration > 0 ? fmt->duration / static_cast<double>(AV_TIME_BASE) : 0;
  // Decode every packet, keep the first picture.
  const AVCodec* dec = avcodec_find_decoder(par->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(dec);
  avcodec_parameters_to_context(ctx, par);
  avcodec_open2(ctx, dec, nullptr);
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto take = [&] {
    while (avcodec_receive_frame(ctx, frame) == 0) {
      if (info.decoded_frames++ == 0) {
        info.first.width = frame->width;
        info.first.height = frame->height;
        info.first.rgb.resize(static_cast<size_t>(frame->width) * frame->height * 3);
        SwsContext* sws =
            sws_getContext(frame->width, frame->height, static_cast<AVPixelFormat>(frame->format), frame->width,
                           frame->height, AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr);
        uint8_t* dst[1] = {info.first.rgb.data()};
        const int stride[1] = {3 * frame->width};
        sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, stride);
        sws_freeContext(sws);
      }
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == s) avcodec_send_packet(ctx, pkt);
    av_packet_unref(pkt);
    take();
  }
  avcodec_send_packet(ctx, nullptr);
  take();
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&ctx);
  avformat_close_input(&fmt);
  return info;
}

std::string temp_path(const std::string& name) {
  // Per process: other build trees on the machine run this test at the same time.
  return (std::filesystem::temp_directory_path() / ("hyperdog_render_test_" + std::to_string(getpid()) + "_" + name))
      .string();
}

// Renders `duration_s` of the moving robot at `fps`, sampled as the run loop would
// (1 kHz physics), into `path`; returns the first frame.
Image record(const std::string& path, double duration_s, double fps, int w, int h) {
  const RobotScene robot = test::primitives_robot();
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.fps = fps;
  Renderer r(SceneStatic{robot, {make_ground()}}, o);
  VideoWriter writer(path, w, h, fps);
  const FrameSampler sampler(0.001, fps);
  const int64_t n = sampler.frame_count(duration_s), steps = static_cast<int64_t>(std::llround(duration_s / 0.001));
  Image first;
  for (int64_t step = 0; step <= steps; ++step) {
    const int64_t k = sampler.frame_at_step(step);
    if (k < 0 || k >= n) continue;
    const Image& img = r.render(test::moving_frame(robot, step * 0.001));
    if (k == 0) first = img;
    writer.write(img);
  }
  writer.close();
  return first;
}

TEST(VideoWriter, WritesH264Mp4OfTheRequestedSizeAndFrameCount) {
  const std::string path = temp_path("trot.mp4");
  const Image first = record(path, 2.0, 30, 320, 240);
  const VideoInfo v = read_video(path);
  EXPECT_EQ(v.codec, AV_CODEC_ID_H264);
  EXPECT_EQ(v.pix_fmt, AV_PIX_FMT_YUV420P);
  EXPECT_EQ(v.width, 320);
  EXPECT_EQ(v.height, 240);
  EXPECT_EQ(v.decoded_frames, 60);  // 2 s x 30 fps
  EXPECT_NEAR(v.fps, 30.0, 1e-6);
  EXPECT_NEAR(v.duration_s, 2.0, 0.05);
  // The decoded picture is the rendered one: small error overall, the sky (top rows, between
  // the HUD panel and badge) as blue as rendered (channel order), the sky still on top.
  ASSERT_EQ(v.first.rgb.size(), first.rgb.size());
  double err = 0, blue_src = 0, blue_dec = 0;
  for (size_t i = 0; i < first.rgb.size(); ++i) err += std::abs(first.rgb[i] - v.first.rgb[i]);
  for (int y = 0; y < 12; ++y) {
    for (int x = 150; x < 250; ++x) {
      blue_src += first.pixel(x, y)[2] - first.pixel(x, y)[0];
      blue_dec += v.first.pixel(x, y)[2] - v.first.pixel(x, y)[0];
    }
  }
  EXPECT_LT(err / first.rgb.size(), 6.0);
  EXPECT_GT(blue_src / 1200, 20.0);
  EXPECT_NEAR(blue_dec / 1200, blue_src / 1200, 5.0);
  EXPECT_GT(test::mean_luma(v.first, 160, 5, 4), test::mean_luma(v.first, 160, 235, 4));
  std::filesystem::remove(path);
}

TEST(VideoWriter, OtherRatesGiveDurationTimesFpsFrames) {
  const std::string path = temp_path("rate.mp4");
  record(path, 1.0, 24, 160, 120);
  const VideoInfo v = read_video(path);
  EXPECT_EQ(v.decoded_frames, 24);
  EXPECT_NEAR(v.fps, 24.0, 1e-6);
  std::filesystem::remove(path);
}

TEST(VideoWriter, SameInputGivesTheSameFile) {
  const std::string a = temp_path("a.mp4"), b = temp_path("b.mp4");
  record(a, 0.5, 30, 160, 120);
  record(b, 0.5, 30, 160, 120);
  auto bytes = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_FALSE(bytes(a).empty());
  EXPECT_EQ(bytes(a), bytes(b));
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(VideoWriter, UnwritablePathIsAnErrorNamingIt) {
  const std::string path = "/nonexistent_hyperdog_dir/out.mp4";
  try {
    VideoWriter w(path, 320, 240, 30);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(VideoWriter, BadSizesAndFramesAreErrors) {
  EXPECT_THROW(VideoWriter(temp_path("odd.mp4"), 321, 240, 30), RenderError);
  EXPECT_THROW(VideoWriter(temp_path("rate0.mp4"), 320, 240, 0), RenderError);
  const std::string path = temp_path("mismatch.mp4");
  VideoWriter w(path, 64, 48, 30);
  Image wrong;
  wrong.width = 32;
  wrong.height = 24;
  wrong.rgb.assign(32 * 24 * 3, 0);
  try {
    w.write(wrong);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 0"), std::string::npos) << e.what();
  }
  w.close();
  EXPECT_THROW(w.write(wrong), RenderError);
  std::filesystem::remove(path);
}

TEST(VideoReader, ReadsBackWhatTheWriterWroteWithItsTimes) {
  // 1 s at 30 fps: 30 frames at k / 30 s, the size and rate, each picture like the one the
  // FFmpeg libraries decode directly (read_video above), the first like the rendered one.
  const std::string path = temp_path("read.mp4");
  const Image first = record(path, 1.0, 30, 160, 120);
  const VideoInfo direct = read_video(path);
  VideoReader reader(path);
  EXPECT_EQ(reader.width(), 160);
  EXPECT_EQ(reader.height(), 120);
  EXPECT_NEAR(reader.fps(), 30.0, 1e-9);
  Image img;
  double t_s = -1;
  int64_t n = 0;
  while (reader.read(img, t_s)) {
    EXPECT_NEAR(t_s, n / 30.0, 1e-6) << n;
    ASSERT_EQ(img.width, 160);
    ASSERT_EQ(img.rgb.size(), 160u * 120 * 3);
    if (n == 0) {
      EXPECT_EQ(img.rgb, direct.first.rgb);
      double err = 0;
      for (size_t i = 0; i < first.rgb.size(); ++i) err += std::abs(first.rgb[i] - img.rgb[i]);
      EXPECT_LT(err / first.rgb.size(), 6.0);
    }
    ++n;
  }
  EXPECT_EQ(n, 30);
  EXPECT_EQ(reader.frames_read(), 30);
  EXPECT_FALSE(reader.read(img, t_s));  // stays at the end
  std::filesystem::remove(path);
}

TEST(VideoReader, MissingFileAndNotAVideoAreErrorsNamingTheFile) {
  const std::string text = temp_path("not_a_video.mp4");
  std::ofstream(text) << "this is not a video\n";
  for (const std::string& path : {temp_path("missing.mp4"), text}) {
    try {
      VideoReader reader(path);
      FAIL() << "no error for " << path;
    } catch (const RenderError& e) {
      EXPECT_NE(std::string(e.what()).find("video " + path + ": "), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove(text);
}

}  // namespace
}  // namespace hyperdog::render
