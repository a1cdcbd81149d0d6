#pragma once
// A video file's frames decoded in-process (libavformat + libavcodec, any pixel format ->
// RGB24 through libswscale), in presentation order with their times.

#include <memory>
#include <string>

#include "render/options.hpp"
#include "render/scene.hpp"

namespace hyperdog::render {

class VideoReader {
 public:
  /// Opens `path` and the decoder of its best video stream. Throws RenderError naming the
  /// path when the file is missing, is not a video or has no decodable video stream.
  explicit VideoReader(const std::string& path);
  ~VideoReader();
  VideoReader(const VideoReader&) = delete;
  VideoReader& operator=(const VideoReader&) = delete;

  /// Decodes the next frame into `image` (resized to width() x height()) and its
  /// presentation time into `t_s` [s], counted from the first frame. False at the end of the
  /// stream. Throws RenderError naming the path and frame on a read or decode failure.
  bool read(Image& image, double& t_s);

  int width() const;   // px
  int height() const;  // px
  /// The stream's average frame rate [frames/s] (its nominal rate when the average is unknown; 0 if neither).
  double fps() const;
  /// Frames returned by read() so far.
  int64_t frames_read() const;
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hyperdog::render
