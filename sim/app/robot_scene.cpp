// ModelSpec visuals (or collisions) -> render::RobotScene.

#include "sim/app/robot_scene.hpp"

#include <map>
#include <string>

#include "render/options.hpp"
#include "sim/model/model_error.hpp"

namespace hyperdog::sim {
namespace {

render::ShapeKind shape_kind(ShapeType type) {
  switch (type) {
    case ShapeType::kBox:
      return render::ShapeKind::kBox;
    case ShapeType::kCylinder:
      return render::ShapeKind::kCylinder;
    case ShapeType::kSphere:
      return render::ShapeKind::kSphere;
    case ShapeType::kMesh:
      return render::ShapeKind::kMesh;
  }
  return render::ShapeKind::kBox;
}

}  // namespace

render::RobotScene robot_scene(const ModelSpec& model, SceneGeometry geometry, MeshFrame mesh_frame) {
  render::RobotScene scene;
  scene.name = model.name;
  scene.link_count = static_cast<int>(model.links.size());
  const bool visual = geometry == SceneGeometry::kVisual;
  // Mesh files by path and scale: each is loaded once and shared by its visuals.
  std::map<std::string, int> mesh_by_key;
  const auto add = [&](size_t link, const ShapeSpec& shape, const Eigen::Vector4d& rgba) {
    render::RobotVisual r;
    r.link = static_cast<int>(link);
    r.origin = shape.origin;
    r.kind = shape_kind(shape.type);
    r.box_size_m = shape.box_size_m;
    r.radius_m = shape.radius_m;
    r.length_m = shape.length_m;
    r.rgba = rgba;
    if (shape.type == ShapeType::kMesh) {
      const Eigen::Vector3d& s = shape.mesh_scale;
      const std::string key =
          shape.mesh_path + "|" + std::to_string(s.x()) + "," + std::to_string(s.y()) + "," + std::to_string(s.z());
      auto it = mesh_by_key.find(key);
      if (it == mesh_by_key.end()) {
        TriangleMesh mesh;
        try {
          mesh = load_mesh(shape.mesh_path, s, mesh_frame);
        } catch (const ModelError& e) {
          throw render::RenderError(std::string("loading a ") + (visual ? "visual" : "collision") + " mesh of link " +
                                    model.links[link].name + ": " + e.what());
        }
        scene.meshes.push_back({std::move(mesh.vertices), std::move(mesh.normals), std::move(mesh.indices)});
        it = mesh_by_key.emplace(key, static_cast<int>(scene.meshes.size()) - 1).first;
      }
      r.mesh = it->second;
    }
    scene.visuals.push_back(r);
  };
  for (size_t link = 0; link < model.links.size(); ++link) {
    if (visual) {
      for (const VisualSpec& v : model.links[link].visuals) add(link, v.shape, v.rgba);
    } else {
      for (const ShapeSpec& c : model.links[link].collisions) add(link, c, Eigen::Vector4d(0.5, 0.5, 0.5, 1.0));
    }
  }
  return scene;
}

}  // namespace hyperdog::sim
