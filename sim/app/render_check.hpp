#pragma once
// A model's visuals checked against its collision geometry in rendered images: each link's
// visual silhouette against its collision silhouette (side and top camera), and the robot's
// shadow on the ground cast by its visuals against the shadow of its collisions. Catches
// meshes loaded displaced, rotated or at the wrong unit (a Collada up axis or `<unit>`
// ignored, node transforms dropped, a wrong `<mesh scale>`).

#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <vector>

#include "sim/model/mesh.hpp"
#include "sim/model/urdf_model.hpp"

namespace hyperdog::sim {

struct RenderCheckOptions {
  double min_iou = 0.5;         // each link's visual and collision silhouettes: intersection over union at least this
  double min_shadow_iou = 0.5;  // the visuals' shadow against the collisions' shadow, the same
  double base_height_m = std::numeric_limits<double>::quiet_NaN();  // root height; NaN: lowest collision point 2 cm up
  int width_px = 320;                                               // image size of every view
  int height_px = 240;
  MeshFrame mesh_frame =
      MeshFrame::kSceneGraph;  // kRawVertices: meshes as a loader ignoring the scene graph reads them
  std::string out_dir;         // not empty: each view's images as PNG files there
};

/// One link seen by one camera: its visual and its collision silhouette.
struct LinkSilhouettes {
  std::string link;
  std::string camera;      // "side" or "top"
  int visual_px = 0;       // pixels covered by the link's visuals
  int collision_px = 0;    // by its collision shapes
  int overlap_px = 0;      // by both
  double iou = 0.0;        // overlap / union
  double offset_px = 0.0;  // distance between the two silhouettes' centroids
  bool pass = false;       // iou >= min_iou
};

struct RenderCheck {
  std::vector<LinkSilhouettes> views;  // per checked link, side then top
  std::vector<std::string> skipped;    // links without visuals or without collisions (nothing to compare)
  int visual_shadow_px = 0;            // ground pixels the visuals shade (top camera, outside either silhouette)
  int collision_shadow_px = 0;         // those the collision shapes shade
  double shadow_iou = 0.0;
  double shadow_offset_px = 0.0;                                           // between the two shadows' centroids
  Eigen::Vector2d visual_shadow_centroid_px = Eigen::Vector2d::Zero();     // top camera, pixels
  Eigen::Vector2d collision_shadow_centroid_px = Eigen::Vector2d::Zero();  // top camera, pixels
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();             // the root link where it was drawn
  bool shadow_pass = false;
  bool pass = false;  // every view and the shadow pass
};

/// Renders `model` with every joint at 0, its root upright at `base_height_m` (by default the
/// lowest collision point 2 cm above the ground), and compares as above. Throws ModelError or render::RenderError
/// (a mesh that does not load, no collision geometry at all).
RenderCheck check_render(const ModelSpec& model, const RenderCheckOptions& options = {});

/// The check as a table (one line per view, then the shadow and the verdict).
std::string format_render_check(const RenderCheck& check, const RenderCheckOptions& options);

}  // namespace hyperdog::sim
