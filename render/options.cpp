#include "render/options.hpp"

#include <cmath>

namespace hyperdog::render {

namespace {

// Image size limits [px]: below 16 the HUD does not fit; 4096 keeps buffers reasonable.
constexpr int kMinSize_px = 16;
constexpr int kMaxSize_px = 4096;
constexpr double kMaxFps = 1000.0;
// HUD size factor limits: a quarter of the automatic size to eight times it.
constexpr double kMinHudScale = 0.25;
constexpr double kMaxHudScale = 8.0;

std::string option_error(const std::string& option, const std::string& value, const std::string& expected) {
  return "render option " + option + " = " + value + ": " + expected;
}

void check_size(const char* name, int value_px) {
  if (value_px < kMinSize_px || value_px > kMaxSize_px || value_px % 2 != 0) {
    throw RenderError(option_error(name, std::to_string(value_px),
                                   "expected an even number of pixels in 16..4096 (H.264 4:2:0 needs even sizes)"));
  }
}

}  // namespace

CameraMode parse_camera_mode(const std::string& name) {
  if (name == "follow") return CameraMode::kFollow;
  if (name == "fixed") return CameraMode::kFixed;
  if (name == "side") return CameraMode::kSide;
  if (name == "top") return CameraMode::kTop;
  throw RenderError(
      option_error("camera", "'" + name + "'", "unknown camera mode (expected follow, fixed, side or top)"));
}

double parse_hud_size(const std::string& name) {
  if (name == "off") return 0.0;
  if (name == "small") return 0.5;
  if (name == "normal") return 1.0;
  if (name == "large") return 1.5;
  throw RenderError(option_error("hud", "'" + name + "'", "unknown HUD size (expected off, small, normal or large)"));
}

const char* to_string(CameraMode mode) {
  switch (mode) {
    case CameraMode::kFollow:
      return "follow";
    case CameraMode::kFixed:
      return "fixed";
    case CameraMode::kSide:
      return "side";
    case CameraMode::kTop:
      return "top";
  }
  return "?";
}

void validate(const RenderOptions& o) {
  // Size, camera and anti-aliasing.
  check_size("width", o.width);
  check_size("height", o.height);
  parse_camera_mode(o.camera);
  if (o.samples != 0 && o.samples != 1 && o.samples != 4) {
    throw RenderError(option_error("samples", std::to_string(o.samples), "expected 0 or 1 (off) or 4 (on)"));
  }
  if (o.antialias != "fxaa" && o.antialias != "msaa") {
    throw RenderError(option_error("antialias", "'" + o.antialias + "'", "expected fxaa or msaa"));
  }
  // Frame rate and shadow map.
  if (!std::isfinite(o.fps) || o.fps <= 0.0 || o.fps > kMaxFps) {
    throw RenderError(option_error("fps", std::to_string(o.fps), "expected a frame rate in (0, 1000]"));
  }
  const int s = o.shadow_map_px;
  if (s < 256 || s > 4096 || (s & (s - 1)) != 0) {
    throw RenderError(option_error("shadow_map_px", std::to_string(s), "expected a power of two in 256..4096"));
  }
  if (!std::isfinite(o.hud_scale) || o.hud_scale < kMinHudScale || o.hud_scale > kMaxHudScale) {
    throw RenderError(option_error("hud_scale", std::to_string(o.hud_scale), "expected a factor in 0.25..8"));
  }
}

}  // namespace hyperdog::render
