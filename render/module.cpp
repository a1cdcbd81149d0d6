// libhyperdog_render.so: render/backend.hpp's interfaces on Renderer, VideoWriter,
// PngSequenceWriter, VideoReader and write_png. The only symbol it exports is the entry point.

#include <memory>
#include <string>

#include "render/backend.hpp"
#include "render/image_io.hpp"
#include "render/renderer.hpp"
#include "render/video_reader.hpp"
#include "render/video_writer.hpp"

namespace hyperdog::render {
namespace {

class ModuleRenderer final : public FrameRenderer {
 public:
  ModuleRenderer(const SceneStatic& scene, const RenderOptions& options) : renderer_(scene, options) {}
  const Image& render(const FrameState& frame) override { return renderer_.render(frame); }

 private:
  Renderer renderer_;
};

class ModuleVideoWriter final : public ImageSink {
 public:
  ModuleVideoWriter(const std::string& path, int width, int height, double fps) : writer_(path, width, height, fps) {}
  void write(const Image& image) override { writer_.write(image); }
  void close() override { writer_.close(); }
  int64_t frames_written() const override { return writer_.frames_written(); }

 private:
  VideoWriter writer_;
};

class ModulePngSequence final : public ImageSink {
 public:
  explicit ModulePngSequence(const std::string& dir) : writer_(dir) {}
  void write(const Image& image) override { writer_.write(image); }
  void close() override {}
  int64_t frames_written() const override { return writer_.frames_written(); }

 private:
  PngSequenceWriter writer_;
};

class ModuleVideoReader final : public VideoSource {
 public:
  explicit ModuleVideoReader(const std::string& path) : reader_(path) {}
  bool read(Image& image, double& t_s) override { return reader_.read(image, t_s); }
  int width() const override { return reader_.width(); }
  int height() const override { return reader_.height(); }
  double fps() const override { return reader_.fps(); }
  int64_t frames_read() const override { return reader_.frames_read(); }
  const std::string& path() const override { return reader_.path(); }

 private:
  VideoReader reader_;
};

class ModuleBackend final : public Backend {
 public:
  std::unique_ptr<FrameRenderer> renderer(const SceneStatic& scene, const RenderOptions& options) const override {
    return std::make_unique<ModuleRenderer>(scene, options);
  }
  std::unique_ptr<ImageSink> video_writer(const std::string& path, int width, int height, double fps) const override {
    return std::make_unique<ModuleVideoWriter>(path, width, height, fps);
  }
  std::unique_ptr<ImageSink> png_sequence(const std::string& dir) const override {
    return std::make_unique<ModulePngSequence>(dir);
  }
  std::unique_ptr<VideoSource> video_reader(const std::string& path) const override {
    return std::make_unique<ModuleVideoReader>(path);
  }
  void write_png(const std::string& path, const Image& image) const override { render::write_png(path, image); }
};

}  // namespace
}  // namespace hyperdog::render

/// The module's entry point (render/backend.hpp): the backend, or null for another interface version.
extern "C" __attribute__((visibility("default"))) const hyperdog::render::Backend* hyperdog_render_backend(
    int abi_version) {
  static const hyperdog::render::ModuleBackend backend;
  return abi_version == hyperdog::render::kBackendAbiVersion ? &backend : nullptr;
}
