#include "render/video_reader.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libswscale/swscale.h>
}

namespace hyperdog::render {

namespace {

std::string av_message(int err) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(err, buf, sizeof buf);
  return buf;
}

}  // namespace

struct VideoReader::Impl {
  std::string path;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  int stream = -1;
  double time_base_s = 0.0;  // seconds per stream tick
  double fps = 0.0;
  int64_t first_pts = AV_NOPTS_VALUE;  // the first frame's timestamp, time 0
  int64_t frames = 0;
  bool flushing = false;  // end of file: the decoder's delayed frames remain
  bool done = false;

  [[noreturn]] void fail(const std::string& what, int err) const {
    throw RenderError("video " + path + ": " + what + (err ? ": " + av_message(err) : std::string()));
  }
  void release();
  bool next_frame();
};

void VideoReader::Impl::release() {
  sws_freeContext(sws);
  sws = nullptr;
  av_packet_free(&packet);
  av_frame_free(&frame);
  avcodec_free_context(&codec);
  avformat_close_input(&format);
}

// Receives the next decoded frame into `frame`, feeding packets as the decoder asks; false at the end.
bool VideoReader::Impl::next_frame() {
  for (;;) {
    const int r = avcodec_receive_frame(codec, frame);
    if (r == 0) return true;
    if (r == AVERROR_EOF) return false;
    if (r != AVERROR(EAGAIN)) fail("decoding frame " + std::to_string(frames), r);
    if (flushing) return false;
    // The next packet of our stream; at the end of the file, the flush.
    int rd = av_read_frame(format, packet);
    while (rd >= 0 && packet->stream_index != stream) {
      av_packet_unref(packet);
      rd = av_read_frame(format, packet);
    }
    if (rd == AVERROR_EOF) {
      flushing = true;
      const int s = avcodec_send_packet(codec, nullptr);
      if (s < 0) fail("flushing the decoder", s);
      continue;
    }
    if (rd < 0) fail("reading frame " + std::to_string(frames), rd);
    const int s = avcodec_send_packet(codec, packet);
    av_packet_unref(packet);
    if (s < 0 && s != AVERROR_INVALIDDATA) fail("decoding frame " + std::to_string(frames), s);
  }
}

VideoReader::VideoReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  try {
    if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_ERROR);

    // Container, its best video stream and that stream's decoder.
    int r = avformat_open_input(&m.format, path.c_str(), nullptr, nullptr);
    if (r < 0) m.fail("cannot open it as a video file", r);
    r = avformat_find_stream_info(m.format, nullptr);
    if (r < 0) m.fail("cannot read its stream information", r);
    const AVCodec* decoder = nullptr;
    m.stream = av_find_best_stream(m.format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
    if (m.stream < 0 || !decoder) m.fail("no decodable video stream", m.stream < 0 ? m.stream : 0);
    const AVStream* st = m.format->streams[m.stream];
    m.codec = avcodec_alloc_context3(decoder);
    if (!m.codec) m.fail("out of memory", 0);
    r = avcodec_parameters_to_context(m.codec, st->codecpar);
    if (r < 0) m.fail("cannot copy the stream parameters", r);
    m.codec->thread_count = 0;  // the decoder's choice
    r = avcodec_open2(m.codec, decoder, nullptr);
    if (r < 0) m.fail(std::string("cannot open the ") + decoder->name + " decoder", r);
    if (m.codec->width <= 0 || m.codec->height <= 0) m.fail("the video stream has no picture size", 0);
    m.time_base_s = av_q2d(st->time_base);
    const AVRational rate = st->avg_frame_rate.num > 0 ? st->avg_frame_rate : st->r_frame_rate;
    m.fps = rate.num > 0 && rate.den > 0 ? av_q2d(rate) : 0.0;

    m.frame = av_frame_alloc();
    m.packet = av_packet_alloc();
    if (!m.frame || !m.packet) m.fail("out of memory", 0);
  } catch (...) {
    m.release();
    throw;
  }
}

VideoReader::~VideoReader() {
  impl_->release();
}

bool VideoReader::read(Image& image, double& t_s) {
  Impl& m = *impl_;
  if (m.done) return false;
  if (!m.next_frame()) {
    m.done = true;
    return false;
  }
  // Time from the first frame, in seconds; frames without a timestamp follow at the frame rate.
  const int64_t pts = m.frame->best_effort_timestamp;
  if (m.first_pts == AV_NOPTS_VALUE && pts != AV_NOPTS_VALUE) m.first_pts = pts;
  if (pts != AV_NOPTS_VALUE) {
    t_s = static_cast<double>(pts - m.first_pts) * m.time_base_s;
  } else {
    t_s = m.fps > 0 ? static_cast<double>(m.frames) / m.fps : 0.0;
  }

  // Any pixel format and size (it may change mid-stream) to RGB24 of the stream's size.
  const int w = m.codec->width, h = m.codec->height;
  m.sws = sws_getCachedContext(m.sws, m.frame->width, m.frame->height, static_cast<AVPixelFormat>(m.frame->format), w,
                               h, AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (!m.sws) m.fail("cannot convert frame " + std::to_string(m.frames) + " to RGB", 0);
  image.width = w;
  image.height = h;
  image.rgb.resize(static_cast<size_t>(w) * h * 3);
  uint8_t* dst[1] = {image.rgb.data()};
  const int dst_stride[1] = {3 * w};
  sws_scale(m.sws, m.frame->data, m.frame->linesize, 0, m.frame->height, dst, dst_stride);
  av_frame_unref(m.frame);
  ++m.frames;
  return true;
}

int VideoReader::width() const {
  return impl_->codec->width;
}
int VideoReader::height() const {
  return impl_->codec->height;
}
double VideoReader::fps() const {
  return impl_->fps;
}
int64_t VideoReader::frames_read() const {
  return impl_->frames;
}
const std::string& VideoReader::path() const {
  return impl_->path;
}

}  // namespace hyperdog::render
