#pragma once
// Triangle meshes from files (OBJ, STL, DAE, ... through assimp), for collision hulls and rendering.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hyperdog::sim {

/// All meshes of a file merged into one triangle list, in metres, z up, in the frame the URDF
/// places the file in (its `<visual>`/`<collision>` origin).
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;  // m (after scale)
  std::vector<Eigen::Vector3f> normals;   // unit, per vertex
  std::vector<unsigned> indices;          // three per triangle, counter-clockwise seen from outside
};

/// Where a mesh's vertices are taken from.
enum class MeshFrame {
  /// Each mesh through its scene-graph node's accumulated transform (every node from the root
  /// down, so nested translations, rotations and mirrors), the file's unit (Collada `<unit
  /// meter>`) and up axis (Collada `<up_axis>`: a Y_UP or X_UP file is turned to z up, as
  /// Bullet's Collada importer does). What the simulator and renderer use.
  kSceneGraph,
  /// Each mesh's vertices as stored in the file, once per mesh, with no node transform, unit or
  /// up axis: what a loader that ignores the scene graph would give. For checks only.
  kRawVertices,
};

/// Loads and triangulates a mesh file, then scales each vertex per axis (URDF `<mesh
/// scale>`) in the URDF's frame, after the node transforms, unit and up axis. A transform that
/// mirrors (negative determinant) keeps the triangles facing out. Throws ModelError naming the file.
TriangleMesh load_mesh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones(),
                       MeshFrame frame = MeshFrame::kSceneGraph);

}  // namespace hyperdog::sim
