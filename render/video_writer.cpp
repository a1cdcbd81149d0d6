#include "render/video_writer.hpp"

#include <cmath>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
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

struct VideoWriter::Impl {
  std::string path;
  int width = 0, height = 0;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  int64_t frames = 0;
  bool open = false;  // header written, trailer not yet

  [[noreturn]] void fail(const std::string& what, int err) const {
    throw RenderError("video " + path + ": " + what + (err ? ": " + av_message(err) : std::string()));
  }
  void drain(bool flushing);
  void release();
};

void VideoWriter::Impl::drain(bool flushing) {
  // Hand every finished packet to the muxer, in the stream's time base.
  for (;;) {
    const int r = avcodec_receive_packet(codec, packet);
    if (r == AVERROR(EAGAIN) || (flushing && r == AVERROR_EOF)) return;
    if (r < 0) fail("encoding frame " + std::to_string(frames), r);
    av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
    packet->stream_index = stream->index;
    const int w = av_interleaved_write_frame(format, packet);
    if (w < 0) fail("writing frame " + std::to_string(frames), w);
  }
}

void VideoWriter::Impl::release() {
  sws_freeContext(sws);
  sws = nullptr;
  av_packet_free(&packet);
  av_frame_free(&frame);
  avcodec_free_context(&codec);
  if (format) {
    if (format->pb) avio_closep(&format->pb);
    avformat_free_context(format);
    format = nullptr;
  }
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps, const VideoSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  m.width = width;
  m.height = height;
  try {
    // Arguments: even sizes (4:2:0 chroma), a sane rate.
    if (width < 16 || height < 16 || width > 4096 || height > 4096 || width % 2 || height % 2) {
      m.fail("size " + std::to_string(width) + "x" + std::to_string(height) +
                 " is not an even number of pixels in 16..4096",
             0);
    }
    if (!std::isfinite(fps) || fps <= 0 || fps > 1000) m.fail("fps " + std::to_string(fps) + " not in (0, 1000]", 0);

    // FFmpeg's and x264's per-file chatter off, unless the caller asked for more.
    if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_ERROR);

    // Container and stream.
    int r = avformat_alloc_output_context2(&m.format, nullptr, "mp4", path.c_str());
    if (r < 0 || !m.format) m.fail("cannot set up an MP4 container", r);
    const AVCodec* encoder = avcodec_find_encoder_by_name("libx264");
    if (!encoder) m.fail("libavcodec has no libx264 encoder", 0);
    m.stream = avformat_new_stream(m.format, nullptr);
    if (!m.stream) m.fail("cannot add a video stream", 0);

    // Encoder: H.264, yuv420p, one tick per frame (rational for fractional rates).
    m.codec = avcodec_alloc_context3(encoder);
    if (!m.codec) m.fail("out of memory", 0);
    const AVRational rate = av_d2q(fps, 100000);
    m.codec->width = width;
    m.codec->height = height;
    m.codec->pix_fmt = AV_PIX_FMT_YUV420P;
    m.codec->color_range = AVCOL_RANGE_MPEG;  // what swscale's RGB -> YUV (BT.601) produces
    m.codec->colorspace = AVCOL_SPC_SMPTE170M;
    m.codec->time_base = av_inv_q(rate);
    m.codec->framerate = rate;
    m.codec->gop_size = std::max(1, static_cast<int>(std::lround(2 * fps)));
    m.codec->thread_count = settings.threads;
    if (m.format->oformat->flags & AVFMT_GLOBALHEADER) m.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    av_opt_set(m.codec->priv_data, "preset", settings.preset.c_str(), 0);
    av_opt_set_int(m.codec->priv_data, "crf", settings.crf, 0);
    r = avcodec_open2(m.codec, encoder, nullptr);
    if (r < 0) m.fail("cannot open the libx264 encoder (preset " + settings.preset + ")", r);
    r = avcodec_parameters_from_context(m.stream->codecpar, m.codec);
    if (r < 0) m.fail("cannot copy the encoder parameters", r);
    m.stream->time_base = m.codec->time_base;
    m.stream->avg_frame_rate = rate;

    // The file itself: the first place an unwritable path shows.
    r = avio_open(&m.format->pb, path.c_str(), AVIO_FLAG_WRITE);
    if (r < 0) m.fail("cannot open the file for writing", r);
    r = avformat_write_header(m.format, nullptr);
    if (r < 0) m.fail("cannot write the MP4 header", r);
    m.open = true;

    // Frame buffers and the RGB24 -> yuv420p converter (same size, so no scaling).
    m.frame = av_frame_alloc();
    m.packet = av_packet_alloc();
    if (!m.frame || !m.packet) m.fail("out of memory", 0);
    m.frame->format = AV_PIX_FMT_YUV420P;
    m.frame->width = width;
    m.frame->height = height;
    r = av_frame_get_buffer(m.frame, 0);
    if (r < 0) m.fail("cannot allocate a frame", r);
    m.sws = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr,
                           nullptr, nullptr);
    if (!m.sws) m.fail("cannot set up the RGB -> yuv420p conversion", 0);
  } catch (...) {
    m.release();
    throw;
  }
}

VideoWriter::~VideoWriter() {
  try {
    close();
  } catch (const RenderError&) {
    // A destructor cannot report; close() does.
  }
  impl_->release();
}

void VideoWriter::write(const Image& image) {
  Impl& m = *impl_;
  if (!m.open) m.fail("write after close", 0);
  if (image.width != m.width || image.height != m.height ||
      image.rgb.size() != static_cast<size_t>(m.width) * m.height * 3) {
    m.fail("frame " + std::to_string(m.frames) + " is " + std::to_string(image.width) + "x" +
               std::to_string(image.height) + ", the video is " + std::to_string(m.width) + "x" +
               std::to_string(m.height),
           0);
  }
  // Convert into the encoder's frame (it may still hold the previous one), then encode.
  int r = av_frame_make_writable(m.frame);
  if (r < 0) m.fail("frame buffer", r);
  const uint8_t* src[1] = {image.rgb.data()};
  const int src_stride[1] = {3 * m.width};
  sws_scale(m.sws, src, src_stride, 0, m.height, m.frame->data, m.frame->linesize);
  m.frame->pts = m.frames;
  r = avcodec_send_frame(m.codec, m.frame);
  if (r < 0) m.fail("encoding frame " + std::to_string(m.frames), r);
  m.drain(false);
  ++m.frames;
}

void VideoWriter::close() {
  Impl& m = *impl_;
  if (!m.open) return;
  m.open = false;
  // Flush the encoder's delayed frames, then the MP4 index.
  const int r = avcodec_send_frame(m.codec, nullptr);
  if (r < 0) m.fail("flushing the encoder", r);
  m.drain(true);
  const int t = av_write_trailer(m.format);
  if (t < 0) m.fail("writing the MP4 trailer", t);
  const int c = avio_closep(&m.format->pb);
  if (c < 0) m.fail("closing the file", c);
}

int64_t VideoWriter::frames_written() const {
  return impl_->frames;
}
const std::string& VideoWriter::path() const {
  return impl_->path;
}

}  // namespace hyperdog::render
