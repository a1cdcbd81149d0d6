#include "render/shaders.hpp"

namespace hyperdog::render::shaders {

namespace {

// The variant's #define lines after the version line.
std::string header(const LitFeatures& f) {
  std::string h = "#version 330 core\n";
  if (f.shadow) h += "#define SHADOW 1\n";
  if (f.checker) h += "#define CHECKER 1\n";
  if (f.specular) h += "#define SPECULAR 1\n";
  if (f.flat) h += "#define FLAT 1\n";
  return h;
}

// llvmpipe runs both sides of every branch (execution masks), so features are compiled in
// or out rather than switched by uniforms.
const char* const kLitVertexBody = R"(
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;       // object -> world
uniform mat3 u_normal;      // inverse transpose of u_model's 3x3
uniform mat4 u_view_proj;   // world -> clip
uniform mat4 u_shadow_vp;   // world -> shadow-map texture coordinates (0..1), orthographic
out vec3 v_pos;             // world
out vec3 v_normal;          // world
out vec3 v_shadow;
out float v_depth_m;        // view depth; affine in position, so interpolation is exact
void main() {
  vec4 p = u_model * vec4(a_pos, 1.0);
  v_pos = p.xyz;
  v_normal = u_normal * a_normal;
#ifdef SHADOW
  v_shadow = (u_shadow_vp * p).xyz;
#else
  v_shadow = vec3(0.0);
#endif
  gl_Position = u_view_proj * p;
  v_depth_m = gl_Position.w;
}
)";

const char* const kLitFragmentBody = R"(
in vec3 v_pos;
in vec3 v_normal;
in vec3 v_shadow;
in float v_depth_m;
uniform vec3 u_rgb;            // base colour
uniform vec3 u_plane_normal;   // FLAT: the plane's normal (world)
uniform float u_cell_m;        // checker cell edge
uniform vec3 u_sun;            // unit, toward the sun (world)
uniform vec3 u_eye;            // camera position (world)
uniform sampler2DShadow u_shadow_map;
uniform vec3 u_fog_rgb;
uniform vec2 u_fog_m;          // fog start and end view depth
out vec4 o_rgba;               // alpha: luma, for the anti-aliasing pass
const vec3 kLuma = vec3(0.299, 0.587, 0.114);

// Square wave, +1 on [0,1) and -1 on [1,2), box-filtered over width w: the difference of
// its integral (a triangle wave) across the filter, fading to its mean for wide filters.
float tri(float x) { return 1.0 - abs(mod(x, 2.0) - 1.0); }
float square(float x, float w) {
  w = max(w, 1e-4);
  return (tri(x + 0.5 * w) - tri(x - 0.5 * w)) / w * (1.0 - smoothstep(0.5, 1.5, w));
}
// Checker in [0, 1] on the world plane most facing the normal.
float checker(vec3 p, vec3 n) {
#ifdef FLAT
  vec2 uv = p.xy / u_cell_m;
#else
  vec3 a = abs(n);
  vec2 uv = ((a.z >= a.x && a.z >= a.y) ? p.xy : (a.x >= a.y ? p.yz : p.xz)) / u_cell_m;
#endif
  vec2 w = fwidth(uv);
  return 0.5 + 0.5 * square(uv.x, w.x) * square(uv.y, w.y);
}

void main() {
#ifdef FLAT
  vec3 n = u_plane_normal;
#else
  vec3 n = normalize(v_normal);
#endif
  vec3 base = u_rgb;
#ifdef CHECKER
  base *= mix(0.72, 1.0, checker(v_pos, n));
#endif
  // Sun visibility: one bilinear depth-compare tap (2x2 PCF); outside the map is lit.
  float ndl = max(dot(n, u_sun), 0.0);
  float lit = 1.0;
#ifdef SHADOW
  lit = texture(u_shadow_map, v_shadow);
#endif
  // Ambient from the sky above and the ground below, sun diffuse, a highlight on the robot.
  vec3 ambient = mix(vec3(0.26, 0.25, 0.23), vec3(0.42, 0.46, 0.52), 0.5 + 0.5 * n.z);
  vec3 rgb = base * (ambient + vec3(0.80, 0.77, 0.70) * (ndl * lit));
#ifdef SPECULAR
  vec3 h = normalize(normalize(u_eye - v_pos) + u_sun);
  rgb += vec3(0.18 * lit * step(1e-4, ndl) * pow(max(dot(n, h), 0.0), 40.0));
#endif
  // Fog by view depth into the horizon colour.
  float fog = clamp((v_depth_m - u_fog_m.x) / (u_fog_m.y - u_fog_m.x), 0.0, 1.0);
  rgb = mix(rgb, u_fog_rgb, fog);
  o_rgba = vec4(rgb, dot(rgb, kLuma));
}
)";

}  // namespace

std::string lit_vertex(const LitFeatures& f) {
  return header(f) + kLitVertexBody;
}
std::string lit_fragment(const LitFeatures& f) {
  return header(f) + kLitFragmentBody;
}

const char* const kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_mvp;   // object -> light clip
void main() { gl_Position = u_mvp * vec4(a_pos, 1.0); }
)";

const char* const kDepthFragment = R"(#version 330 core
void main() {}
)";

// One triangle covering the screen at the far plane (depth 1). The view ray is affine in
// screen position, so its corner values interpolate exactly.
const char* const kSkyVertex = R"(#version 330 core
uniform mat4 u_inv_view_proj;  // clip -> world
uniform vec3 u_eye;
out vec3 v_ray;
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  vec4 w = u_inv_view_proj * vec4(p, 1.0, 1.0);
  v_ray = w.xyz / w.w - u_eye;
  gl_Position = vec4(p, 1.0, 1.0);
}
)";

const char* const kSkyFragment = R"(#version 330 core
in vec3 v_ray;
uniform vec3 u_fog_rgb;        // horizon
uniform vec3 u_zenith_rgb;
out vec4 o_rgba;               // alpha: luma, for the anti-aliasing pass
void main() {
  float up = max(v_ray.z, 0.0) * inversesqrt(dot(v_ray, v_ray));
  vec3 rgb = mix(u_fog_rgb, u_zenith_rgb, sqrt(up));
  o_rgba = vec4(rgb, dot(rgb, vec3(0.299, 0.587, 0.114)));
}
)";

}  // namespace hyperdog::render::shaders
