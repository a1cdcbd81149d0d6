// Visual against collision geometry, in rendered silhouettes and shadows.

#include "sim/app/render_check.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>

#include "render/backend.hpp"
#include "sim/app/robot_scene.hpp"

namespace hyperdog::sim {
namespace {

// A link sent out of view: beyond the far plane of every camera, outside the shadow box.
constexpr double kAway_m = 1.0e4;
// Gap between the lowest collision point and the ground [m].
constexpr double kClearance_m = 0.02;
// A pixel is covered when its RGB differs from the empty view by more than this (sum of |d|, 0..765).
constexpr int kCoveredDiff = 40;
// A ground pixel is shaded when the shadow darkens it by more than this (luma, 0..255).
constexpr double kShadeLuma = 12.0;
// One colour for every shape, far from the sky's and the ground's.
const Eigen::Vector4d kCheckRgba(0.85, 0.10, 0.10, 1.0);

// Pixels of one view that something covers, with their count and centroid.
struct Mask {
  std::vector<uint8_t> on;
  int count = 0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
};

double luma(const uint8_t* p) {
  return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

Mask finish(Mask m, int width) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < m.on.size(); ++i) {
    if (!m.on[i]) continue;
    ++m.count;
    sum += Eigen::Vector2d(static_cast<double>(i % width), static_cast<double>(i / width));
  }
  if (m.count > 0) m.centroid = sum / m.count;
  return m;
}

// Where `img` differs from `empty`.
Mask covered(const render::Image& img, const render::Image& empty) {
  Mask m;
  m.on.assign(static_cast<size_t>(img.width) * img.height, 0);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d += std::abs(img.pixel(x, y)[c] - empty.pixel(x, y)[c]);
      m.on[static_cast<size_t>(y) * img.width + x] = d > kCoveredDiff;
    }
  return finish(std::move(m), img.width);
}

// Where `shadowed` is darker than `unshadowed`, outside `exclude_a` and `exclude_b`.
Mask shaded(const render::Image& shadowed, const render::Image& unshadowed, const Mask& exclude_a,
            const Mask& exclude_b) {
  Mask m;
  m.on.assign(static_cast<size_t>(shadowed.width) * shadowed.height, 0);
  for (int y = 0; y < shadowed.height; ++y)
    for (int x = 0; x < shadowed.width; ++x) {
      const size_t i = static_cast<size_t>(y) * shadowed.width + x;
      m.on[i] = !exclude_a.on[i] && !exclude_b.on[i] &&
                luma(unshadowed.pixel(x, y)) - luma(shadowed.pixel(x, y)) > kShadeLuma;
    }
  return finish(std::move(m), shadowed.width);
}

// Intersection over union of two masks, and the overlap count.
double iou(const Mask& a, const Mask& b, int& overlap) {
  overlap = 0;
  int either = 0;
  for (size_t i = 0; i < a.on.size(); ++i) {
    overlap += a.on[i] && b.on[i];
    either += a.on[i] || b.on[i];
  }
  return either > 0 ? static_cast<double>(overlap) / either : 0.0;
}

// A picture of two masks: `a` only red, `b` only blue, both white, neither black.
render::Image overlay(const Mask& a, const Mask& b, int width, int height) {
  render::Image img;
  img.width = width;
  img.height = height;
  img.rgb.assign(static_cast<size_t>(width) * height * 3, 0);
  for (size_t i = 0; i < a.on.size(); ++i) {
    uint8_t* p = img.rgb.data() + i * 3;
    p[0] = a.on[i] ? 255 : 0;
    p[1] = a.on[i] && b.on[i] ? 255 : 0;
    p[2] = b.on[i] ? 255 : 0;
  }
  return img;
}

// Lowest z [m] of a shape placed at `pose` (box corners, sphere, cylinder rims, mesh vertices).
double lowest_z(const ShapeSpec& s, const Eigen::Isometry3d& pose, MeshFrame frame) {
  const Eigen::Isometry3d at = pose * s.origin;
  switch (s.type) {
    case ShapeType::kBox: {
      double z = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d corner((k & 1 ? 0.5 : -0.5) * s.box_size_m.x(), (k & 2 ? 0.5 : -0.5) * s.box_size_m.y(),
                                     (k & 4 ? 0.5 : -0.5) * s.box_size_m.z());
        z = std::min(z, (at * corner).z());
      }
      return z;
    }
    case ShapeType::kSphere:
      return at.translation().z() - s.radius_m;
    case ShapeType::kCylinder: {
      // A rim's lowest point lies radius * |sin(tilt)| below its centre.
      const Eigen::Vector3d axis = at.linear().col(2);
      const double drop = s.radius_m * std::sqrt(std::max(0.0, 1.0 - axis.z() * axis.z()));
      const Eigen::Vector3d half = axis * (s.length_m / 2);
      return std::min((at.translation() + half).z(), (at.translation() - half).z()) - drop;
    }
    case ShapeType::kMesh: {
      double z = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3f& v : load_mesh(s.mesh_path, s.mesh_scale, frame).vertices)
        z = std::min(z, (at * v.cast<double>()).z());
      return z;
    }
  }
  return 0.0;
}

// Every shape in one colour (the check compares coverage, not looks).
render::RobotScene one_colour(render::RobotScene scene) {
  for (render::RobotVisual& v : scene.visuals) v.rgba = kCheckRgba;
  return scene;
}

// The frame with the links `home` says at their pose and the others out of view.
render::FrameState frame_with(const render::FrameState& pose, const std::vector<bool>& home) {
  render::FrameState f = pose;
  for (size_t i = 0; i < f.link_poses.size(); ++i)
    if (!home[i]) f.link_poses[i].translation().z() += kAway_m;
  return f;
}

std::string file_name(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return out;
}

}  // namespace

RenderCheck check_render(const ModelSpec& model, const RenderCheckOptions& options) {
  const size_t n = model.links.size();
  // The pose: joints at 0, root upright, the lowest collision point kClearance_m above z = 0.
  std::vector<Eigen::Isometry3d> in_root(n);
  double lowest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    in_root[i] = model.link_pose_in_root(static_cast<int>(i));
    for (const ShapeSpec& s : model.links[i].collisions)
      lowest = std::min(lowest, lowest_z(s, in_root[i], options.mesh_frame));
  }
  if (!std::isfinite(lowest))
    throw render::RenderError("model " + model.name +
                              " has no collision geometry: nothing to check its visuals against");
  render::FrameState pose;
  const double height_m = std::isnan(options.base_height_m) ? kClearance_m - lowest : options.base_height_m;
  pose.base_pose.translation() = Eigen::Vector3d(0, 0, height_m);
  for (size_t i = 0; i < n; ++i) pose.link_poses.push_back(pose.base_pose * in_root[i]);

  const render::RobotScene visual = one_colour(robot_scene(model, SceneGeometry::kVisual, options.mesh_frame));
  const render::RobotScene collision = one_colour(robot_scene(model, SceneGeometry::kCollision, options.mesh_frame));
  render::RenderOptions ro;
  ro.width = options.width_px;
  ro.height = options.height_px;
  ro.hud = false;
  ro.samples = 1;  // hard edges: a pixel is covered or not
  ro.shadows = false;
  if (!options.out_dir.empty()) std::filesystem::create_directories(options.out_dir);
  const render::Backend& backend = render::backend();  // the renderer module, loaded on first use
  const auto save = [&](const std::string& name, const render::Image& img) {
    if (!options.out_dir.empty()) backend.write_png((std::filesystem::path(options.out_dir) / name).string(), img);
  };

  RenderCheck out;
  const std::vector<bool> none(n, false), all(n, true);
  std::vector<size_t> checked;
  for (size_t i = 0; i < n; ++i) {
    const LinkSpec& l = model.links[i];
    if (l.visuals.empty() || l.collisions.empty())
      out.skipped.push_back(l.name + (l.visuals.empty() ? " (no visual)" : " (no collision)"));
    else
      checked.push_back(i);
  }
  // Per camera: each checked link alone, visual against collision, over an empty sky.
  Mask robot_visual, robot_collision;  // the whole robot from the top (excluded from the shadows)
  out.pass = true;
  for (const char* camera : {"side", "top"}) {
    ro.camera = camera;
    const std::unique_ptr<render::FrameRenderer> rv = backend.renderer({visual, {}}, ro);
    const std::unique_ptr<render::FrameRenderer> rc = backend.renderer({collision, {}}, ro);
    const render::Image empty_v = rv->render(frame_with(pose, none));
    const render::Image empty_c = rc->render(frame_with(pose, none));
    for (size_t i : checked) {
      std::vector<bool> home(n, false);
      home[i] = true;
      const Mask mv = covered(rv->render(frame_with(pose, home)), empty_v);
      const Mask mc = covered(rc->render(frame_with(pose, home)), empty_c);
      if (mv.count == 0 && mc.count == 0) {
        out.skipped.push_back(model.links[i].name + " (not in the " + camera + " view)");
        continue;
      }
      LinkSilhouettes v;
      v.link = model.links[i].name;
      v.camera = camera;
      v.visual_px = mv.count;
      v.collision_px = mc.count;
      v.iou = iou(mv, mc, v.overlap_px);
      v.offset_px =
          mv.count > 0 && mc.count > 0 ? (mv.centroid - mc.centroid).norm() : std::numeric_limits<double>::infinity();
      v.pass = v.iou >= options.min_iou;
      out.pass = out.pass && v.pass;
      save(file_name(v.link) + "." + camera + ".png", overlay(mv, mc, ro.width, ro.height));
      out.views.push_back(v);
    }
    if (std::string(camera) == "top") {
      robot_visual = covered(rv->render(pose), empty_v);
      robot_collision = covered(rc->render(pose), empty_c);
    }
  }

  // Shadows on the ground, top camera: shaded pixels outside either silhouette, visuals against collisions.
  ro.camera = "top";
  const auto shade_of = [&](const render::RobotScene& scene) {
    render::RenderOptions lit = ro;
    lit.shadows = true;
    const std::unique_ptr<render::FrameRenderer> with = backend.renderer({scene, {render::make_ground()}}, lit);
    const std::unique_ptr<render::FrameRenderer> without = backend.renderer({scene, {render::make_ground()}}, ro);
    return shaded(with->render(pose), without->render(pose), robot_visual, robot_collision);
  };
  const Mask sv = shade_of(visual), sc = shade_of(collision);
  int overlap = 0;
  out.visual_shadow_px = sv.count;
  out.collision_shadow_px = sc.count;
  out.shadow_iou = iou(sv, sc, overlap);
  out.shadow_offset_px =
      sv.count > 0 && sc.count > 0 ? (sv.centroid - sc.centroid).norm() : std::numeric_limits<double>::infinity();
  out.visual_shadow_centroid_px = sv.centroid;
  out.collision_shadow_centroid_px = sc.centroid;
  out.base_pose = pose.base_pose;
  out.shadow_pass = out.shadow_iou >= options.min_shadow_iou;
  out.pass = out.pass && out.shadow_pass;
  save("shadow.top.png", overlay(sv, sc, ro.width, ro.height));
  return out;
}

std::string format_render_check(const RenderCheck& check, const RenderCheckOptions& options) {
  std::string s;
  char line[256];
  std::snprintf(line, sizeof line, "%-24s %-6s %9s %12s %8s %6s %10s  %s\n", "link", "camera", "visual_px",
                "collision_px", "overlap", "IoU", "offset_px", "verdict");
  s += line;
  for (const LinkSilhouettes& v : check.views) {
    std::snprintf(line, sizeof line, "%-24s %-6s %9d %12d %8d %6.3f %10.1f  %s\n", v.link.c_str(), v.camera.c_str(),
                  v.visual_px, v.collision_px, v.overlap_px, v.iou, v.offset_px, v.pass ? "ok" : "MISMATCH");
    s += line;
  }
  std::snprintf(line, sizeof line, "shadow (top camera): visual %d px, collision %d px, IoU %.3f, offset %.1f px  %s\n",
                check.visual_shadow_px, check.collision_shadow_px, check.shadow_iou, check.shadow_offset_px,
                check.shadow_pass ? "ok" : "MISMATCH");
  s += line;
  if (!check.skipped.empty()) {
    s += "not compared:";
    for (size_t i = 0; i < check.skipped.size(); ++i) s += (i ? ", " : " ") + check.skipped[i];
    s += "\n";
  }
  int failed = 0;
  for (const LinkSilhouettes& v : check.views) failed += !v.pass;
  std::snprintf(line, sizeof line, "%s: %d of %zu views below IoU %.2f, shadow %s (IoU %.3f, at least %.2f)\n",
                check.pass ? "PASS" : "FAIL", failed, check.views.size(), options.min_iou,
                check.shadow_pass ? "ok" : "mismatch", check.shadow_iou, options.min_shadow_iou);
  s += line;
  return s;
}

}  // namespace hyperdog::sim
