#pragma once
// The renderer's triangle mesh: what primitives are generated into and what a caller hands
// over for a mesh visual (already loaded from its file and scaled).

#include <Eigen/Core>
#include <vector>

namespace hyperdog::render {

/// A triangle list with per-vertex normals, counter-clockwise seen from outside.
struct Mesh {
  std::vector<Eigen::Vector3f> vertices;  // m, in the mesh's own frame
  std::vector<Eigen::Vector3f> normals;   // unit, one per vertex
  std::vector<unsigned> indices;          // three per triangle, into vertices
};

}  // namespace hyperdog::render
