#pragma once
// A model's visual elements as the renderer draws them.

#include "render/scene.hpp"
#include "sim/model/urdf_model.hpp"

namespace hyperdog::sim {

/// Every `<visual>` of every link of `model`, in link then document order, with each mesh
/// file loaded (load_mesh) once per file and scale. A mesh that does not load is a
/// render::RenderError naming the link and the file.
render::RobotScene robot_scene(const ModelSpec& model);

}  // namespace hyperdog::sim
