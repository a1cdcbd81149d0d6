#pragma once
// A model's visual (or collision) elements as the renderer draws them.

#include "render/scene.hpp"
#include "sim/model/mesh.hpp"
#include "sim/model/urdf_model.hpp"

namespace hyperdog::sim {

/// Which of a link's shapes a scene draws.
enum class SceneGeometry {
  kVisual,     // its <visual> elements, in their colours (what a run's video shows)
  kCollision,  // its <collision> elements, grey (what the physics sees; for checks)
};

/// Every `<visual>` (or `<collision>`) of every link of `model`, in link then document order,
/// with each mesh file loaded (load_mesh, `mesh_frame`) once per file and scale. A mesh that
/// does not load is a render::RenderError naming the link and the file.
render::RobotScene robot_scene(const ModelSpec& model, SceneGeometry geometry = SceneGeometry::kVisual,
                               MeshFrame mesh_frame = MeshFrame::kSceneGraph);

}  // namespace hyperdog::sim
