#pragma once
// The renderer as a loadable module: the classes that need OSMesa (and with it Mesa's LLVM),
// FFmpeg's libraries and libpng live in libhyperdog_render.so, which a program loads with
// dlopen the first time it draws, encodes or decodes (render::backend()). A program that
// never renders, such as a headless `hyperdog run`, never maps those libraries.
//
// Everything here uses only the plain types of render/options.hpp and render/scene.hpp; the
// module implements the interfaces with Renderer, VideoWriter, VideoReader and write_png.

#include <cstdint>
#include <memory>
#include <string>

#include "render/options.hpp"
#include "render/scene.hpp"

namespace hyperdog::render {

/// A Renderer behind an interface (render/renderer.hpp).
class FrameRenderer {
 public:
  virtual ~FrameRenderer() = default;
  /// The frame's image, valid until the next call; throws RenderError.
  virtual const Image& render(const FrameState& frame) = 0;
};

/// Where images go one after another: an H.264 MP4 (VideoWriter) or numbered PNG files
/// (PngSequenceWriter).
class ImageSink {
 public:
  virtual ~ImageSink() = default;
  /// Appends one image; throws RenderError naming the file.
  virtual void write(const Image& image) = 0;
  /// Finishes the output (flushes the encoder); throws RenderError. Idempotent.
  virtual void close() = 0;
  virtual int64_t frames_written() const = 0;
};

/// A video file's frames back as images with their presentation times (VideoReader).
class VideoSource {
 public:
  virtual ~VideoSource() = default;
  /// The next frame and its time [s]; false after the last. Throws RenderError.
  virtual bool read(Image& image, double& t_s) = 0;
  virtual int width() const = 0;   // px
  virtual int height() const = 0;  // px
  virtual double fps() const = 0;  // frames per second of the stream
  virtual int64_t frames_read() const = 0;
  virtual const std::string& path() const = 0;
};

/// What the module provides. Every factory throws RenderError as the class it wraps does.
class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::unique_ptr<FrameRenderer> renderer(const SceneStatic& scene, const RenderOptions& options) const = 0;
  /// An H.264 MP4 of `width` x `height` px at `fps` (the VideoWriter's default settings).
  virtual std::unique_ptr<ImageSink> video_writer(const std::string& path, int width, int height, double fps) const = 0;
  /// PNG files frame_000000.png, ... in `dir` (created if missing).
  virtual std::unique_ptr<ImageSink> png_sequence(const std::string& dir) const = 0;
  virtual std::unique_ptr<VideoSource> video_reader(const std::string& path) const = 0;
  virtual void write_png(const std::string& path, const Image& image) const = 0;
};

/// The interface's version: the module's entry point returns null for any other.
constexpr int kBackendAbiVersion = 1;
/// The module's entry point, looked up by this name (extern "C" in render/module.cpp).
inline constexpr const char* kBackendEntryPoint = "hyperdog_render_backend";

/// Environment variable naming the module file to load instead of the default places.
inline constexpr const char* kBackendPathVariable = "HYPERDOG_RENDER_MODULE";

/// The module, loaded on the first call (thread-safe; never unloaded). Looks for it at
/// $HYPERDOG_RENDER_MODULE when that is set (and only there), else next to the running
/// program (/proc/self/exe's folder), else at the path the build wrote it to. Throws
/// RenderError naming every file tried and why each failed to load.
const Backend& backend();

}  // namespace hyperdog::render
