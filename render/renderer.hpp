#pragma once
// The off-screen renderer: OSMesa (Mesa's software rasterizer, llvmpipe), OpenGL 3.3 core,
// no display and no GPU. One OSMesa context per Renderer; a Renderer belongs to one thread.

#include <memory>

#include "render/camera.hpp"
#include "render/options.hpp"
#include "render/scene.hpp"

namespace hyperdog::render {

class Renderer {
 public:
  /// Validates the options and the scene, creates the context and buffers, uploads each
  /// robot mesh once and builds the primitives and terrain. Throws RenderError naming the
  /// option, visual or terrain item.
  Renderer(const SceneStatic& scene, const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders one frame (robot, terrain, shadows, sky, then the HUD) and returns the image,
  /// valid until the next call. Throws RenderError when the frame does not match the model.
  const Image& render(const FrameState& frame);

  /// The last frame's camera and its world -> clip transform.
  const CameraView& camera() const;
  const Eigen::Matrix4d& view_proj() const;
  /// A world point in the last frame's image (pixels, top-left origin).
  Projected project(const Eigen::Vector3d& p_world_m) const;
  /// Unit vector toward the sun (world); shadows fall along its opposite.
  static Eigen::Vector3d sun_direction();

  const RenderOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hyperdog::render
