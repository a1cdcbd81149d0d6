#pragma once
// H.264 video in an MP4 file, encoded in-process (libavformat + libavcodec with libx264,
// RGB -> yuv420p through libswscale). Frames are written in order at a constant rate.

#include <memory>
#include <string>

#include "render/options.hpp"
#include "render/scene.hpp"

namespace hyperdog::render {

/// Encoder settings; the defaults are the tuned ones (render/README.md: benchmark).
struct VideoSettings {
  std::string preset = "ultrafast";  // x264 preset
  int crf = 23;                      // x264 constant rate factor (0 lossless .. 51)
  int threads = 0;                   // x264 threads, 0 = x264's choice
};

class VideoWriter {
 public:
  /// Opens `path` and the encoder for width x height (even) at fps frames per second. Throws
  /// RenderError naming the path (unwritable, unknown container) or the option.
  VideoWriter(const std::string& path, int width, int height, double fps, const VideoSettings& settings = {});
  ~VideoWriter();  // closes if still open; errors are swallowed (call close() to see them)
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Encodes the next frame (presentation time = frames written / fps). Throws RenderError
  /// naming the path and frame on a size mismatch or an encoder/muxer failure.
  void write(const Image& image);
  /// Flushes the encoder and finishes the file; idempotent. Throws RenderError on failure.
  void close();

  int64_t frames_written() const;
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hyperdog::render
