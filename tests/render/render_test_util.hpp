#pragma once
// Helpers shared by the render tests: the HyperDog model, small inline models, pixel maths.

#include <cstdint>
#include <string>

#include "render/scene.hpp"
#include "sim/model/urdf_model.hpp"

namespace hyperdog::render::test {

/// The bundled model, loaded once.
inline const sim::ModelSpec& hyperdog_model() {
  static const sim::ModelSpec model = sim::load_urdf(HYPERDOG_MODEL);
  return model;
}

/// A one-link model: a box, a cylinder and a sphere side by side along y (red, green, blue),
/// each 0.10 m, centred at y = -0.2, 0, +0.2 in the link frame.
constexpr char kPrimitivesUrdf[] = R"(<robot name="primitives">
  <material name="red"><color rgba="0.9 0.1 0.1 1"/></material>
  <material name="green"><color rgba="0.1 0.8 0.1 1"/></material>
  <material name="blue"><color rgba="0.1 0.2 0.9 1"/></material>
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 -0.2 0"/><geometry><box size="0.1 0.1 0.1"/></geometry><material name="red"/></visual>
    <visual><origin xyz="0 0 0"/><geometry><cylinder radius="0.05" length="0.1"/></geometry><material name="green"/></visual>
    <visual><origin xyz="0 0.2 0"/><geometry><sphere radius="0.05"/></geometry><material name="blue"/></visual>
  </link>
</robot>)";

inline const sim::ModelSpec& primitives_model() {
  static const sim::ModelSpec model = sim::parse_urdf(kPrimitivesUrdf, "primitives.urdf");
  return model;
}

/// The one-link model's frame with its link at `base`.
inline FrameState frame_at(const sim::ModelSpec& model, const Eigen::Isometry3d& base) {
  FrameState f;
  f.base_pose = base;
  f.link_poses.assign(model.links.size(), base);
  return f;
}

inline double luma(const uint8_t* p) {
  return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

/// Mean luma of a (2r+1)^2 square around (x, y), clipped to the image.
inline double mean_luma(const Image& img, int x, int y, int r) {
  double sum = 0;
  int n = 0;
  for (int py = std::max(0, y - r); py <= std::min(img.height - 1, y + r); ++py) {
    for (int px = std::max(0, x - r); px <= std::min(img.width - 1, x + r); ++px, ++n) sum += luma(img.pixel(px, py));
  }
  return n ? sum / n : 0.0;
}

/// FNV-1a over the pixels.
inline uint64_t hash(const Image& img) {
  uint64_t h = 1469598103934665603ull;
  for (uint8_t b : img.rgb) h = (h ^ b) * 1099511628211ull;
  return h;
}

}  // namespace hyperdog::render::test
