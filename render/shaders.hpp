#pragma once
// Internal to render/: GLSL 3.30 core sources.
//   lit:   one source compiled in variants (robot, terrain, flat ground; with or without the
//          shadow map): sun diffuse, sky/ground ambient, optional world checker, Blinn
//          highlight (robot), fog by view depth into the horizon colour
//   depth: the shadow pass (depth only)
//   sky:   a full-screen triangle behind everything, a gradient by view elevation

#include <string>

namespace hyperdog::render::shaders {

/// Features of a lit-program variant (each one a #define in front of the source).
struct LitFeatures {
  bool shadow = false;    // sample the sun's shadow map
  bool checker = false;   // modulate with the world checker
  bool specular = false;  // Blinn highlight (robot)
  bool flat = false;      // constant normal u_plane_normal, checker in world xy (the ground)
};

std::string lit_vertex(const LitFeatures& f);
std::string lit_fragment(const LitFeatures& f);
extern const char* const kDepthVertex;
extern const char* const kDepthFragment;
extern const char* const kSkyVertex;
extern const char* const kSkyFragment;

}  // namespace hyperdog::render::shaders
