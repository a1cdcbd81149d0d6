#pragma once
// Render settings shared by the renderer and the video writer, and their validation.

#include <stdexcept>
#include <string>

namespace hyperdog::render {

/// Any rendering, PNG or video failure: bad options, an unwritable path, an encoder error.
/// The message names the option or the file.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Camera modes (render/README.md describes each).
enum class CameraMode { kFollow, kFixed, kSide, kTop };

/// What to render and how. Constant for a run.
struct RenderOptions {
  int width = 640;                 // image width [px], even, 16..4096
  int height = 480;                // image height [px], even, 16..4096
  std::string camera = "follow";   // follow | fixed | side | top
  bool shadows = true;             // sun shadow map
  int samples = 4;                 // anti-aliasing: 0 or 1 off, 4 on (4x, by the method below)
  std::string antialias = "fxaa";  // fxaa: post-process edge filter (cheap); msaa: 4x multisampling
  double fps = 30;                 // video / frame rate [frames per simulated second], 0 < fps <= 1000
  int shadow_map_px = 1024;        // shadow-map edge [px], power of two, 256..4096
  bool hud = true;                 // draw the HUD overlay
  double hud_scale = 1.0;          // HUD size against the automatic one (render/README.md: HUD), 0.25..8
};

/// Throws RenderError naming the first bad option (its name and value).
void validate(const RenderOptions& options);

/// HUD size names of the CLI's --hud: "off" -> 0 (no HUD), "small" -> 0.5, "normal" -> 1,
/// "large" -> 1.5 (RenderOptions::hud_scale); throws RenderError listing the names.
double parse_hud_size(const std::string& name);

/// "follow" -> kFollow, ...; throws RenderError listing the known modes.
CameraMode parse_camera_mode(const std::string& name);
const char* to_string(CameraMode mode);

}  // namespace hyperdog::render
