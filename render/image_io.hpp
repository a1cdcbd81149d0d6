#pragma once
// PNG output: single images and numbered frame sequences (libpng).

#include <cstdint>
#include <string>

#include "render/options.hpp"
#include "render/scene.hpp"

namespace hyperdog::render {

/// Writes an 8-bit RGB PNG. Throws RenderError naming the path.
void write_png(const std::string& path, const Image& image);

/// `--frames DIR`: frame k goes to DIR/frame_<k, 6 digits>.png.
class PngSequenceWriter {
 public:
  /// Creates `dir` if missing and proves it writable (a probe file, removed again), so a bad
  /// directory fails before the simulation starts. Throws RenderError naming the directory.
  explicit PngSequenceWriter(std::string dir);

  /// Writes the next frame; returns its path.
  std::string write(const Image& image);
  /// Path of frame k.
  std::string frame_path(int64_t k) const;
  int64_t frames_written() const { return next_; }

 private:
  std::string dir_;
  int64_t next_ = 0;
};

}  // namespace hyperdog::render
