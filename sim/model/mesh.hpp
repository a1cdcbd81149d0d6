#pragma once
// Triangle meshes from files (OBJ, STL, DAE, ... through assimp), for collision hulls and rendering.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hyperdog::sim {

/// All meshes of a file merged into one triangle list, in the file's units and frame.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;  // m (after scale)
  std::vector<Eigen::Vector3f> normals;   // unit, per vertex
  std::vector<unsigned> indices;          // three per triangle
};

/// Loads and triangulates a mesh file, scaling each vertex. Throws ModelError naming the file.
TriangleMesh load_mesh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace hyperdog::sim
