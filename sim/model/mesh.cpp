// Mesh files through assimp: every mesh of the scene graph through its node's accumulated
// transform, in metres, z up.

#include "sim/model/mesh.hpp"

#include <assimp/commonMetaData.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <string_view>
#include <utility>

#include "sim/model/model_error.hpp"

namespace hyperdog::sim {
namespace {

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return e;
}

// Whether assimp's Collada importer read the scene (it names itself in the metadata).
bool from_collada(const aiScene& scene) {
  aiString format;
  return scene.mMetaData && scene.mMetaData->Get(AI_METADATA_SOURCE_FORMAT, format) &&
         std::string_view(format.C_Str()).find("Collada") != std::string_view::npos;
}

// assimp's Collada importer scales the root node by the file's <unit meter> and turns a Z_UP or
// X_UP scene to y up (its own convention); URDF frames are z up. This rotation (+90 deg about x,
// y -> z) above the root undoes the turn for a Z_UP file and stands a Y_UP (or X_UP) file up.
Eigen::Matrix4d y_up_to_z_up() {
  Eigen::Matrix4d r = Eigen::Matrix4d::Identity();
  r.block<3, 3>(0, 0) << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return r;
}

// Appends one assimp mesh, its vertices through `transform` (file frame -> URDF frame) then `scale`.
void append(const aiMesh& mesh, const Eigen::Matrix4d& transform, const Eigen::Vector3f& scale, TriangleMesh& out) {
  const auto base = static_cast<unsigned>(out.vertices.size());
  const Eigen::Matrix3d linear = transform.block<3, 3>(0, 0);
  // Normals transform with the inverse transpose, then with the inverse scale.
  const Eigen::Matrix3d normal_map = linear.inverse().transpose();
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    const aiVector3D& p = mesh.mVertices[v];
    const Eigen::Vector3f q = (linear * Eigen::Vector3d(p.x, p.y, p.z) + transform.block<3, 1>(0, 3)).cast<float>();
    out.vertices.push_back(q.cwiseProduct(scale));
    if (mesh.HasNormals()) {
      const aiVector3D& n = mesh.mNormals[v];
      const Eigen::Vector3f m = (normal_map * Eigen::Vector3d(n.x, n.y, n.z)).cast<float>().cwiseQuotient(scale);
      // A degenerate (flattening) transform leaves no direction: up, as for a mesh without normals.
      const Eigen::Vector3f unit = m.normalized();
      out.normals.push_back(unit.allFinite() && unit.squaredNorm() > 0.5f ? unit : Eigen::Vector3f(0.f, 0.f, 1.f));
    } else {
      out.normals.emplace_back(0.f, 0.f, 1.f);
    }
  }
  // A mirroring transform turns the triangles inside out: swap two corners back.
  const bool mirrored = linear.determinant() * scale.cast<double>().prod() < 0.0;
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines carry no surface
    out.indices.push_back(base + face.mIndices[0]);
    out.indices.push_back(base + face.mIndices[mirrored ? 2 : 1]);
    out.indices.push_back(base + face.mIndices[mirrored ? 1 : 2]);
  }
}

}  // namespace

TriangleMesh load_mesh(const std::string& path, const Eigen::Vector3d& scale, MeshFrame frame) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals);
  if (!scene || !scene->mRootNode || scene->mNumMeshes == 0)
    throw ModelError(path + ": cannot load mesh: " + importer.GetErrorString());
  TriangleMesh out;
  const Eigen::Vector3f s = scale.cast<float>();
  if (frame == MeshFrame::kRawVertices) {
    for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi)
      append(*scene->mMeshes[mi], Eigen::Matrix4d::Identity(), s, out);
  } else {
    // Depth-first from the root, each node's transform after its parent's; a mesh that several
    // nodes instance is added once per node.
    const Eigen::Matrix4d root = from_collada(*scene) ? y_up_to_z_up() : Eigen::Matrix4d::Identity();
    std::vector<std::pair<const aiNode*, Eigen::Matrix4d>> stack{{scene->mRootNode, root}};
    while (!stack.empty()) {
      const auto [node, parent] = std::move(stack.back());
      stack.pop_back();
      const Eigen::Matrix4d transform = parent * to_eigen(node->mTransformation);
      for (unsigned k = 0; k < node->mNumMeshes; ++k) {
        if (node->mMeshes[k] >= scene->mNumMeshes)
          throw ModelError(path + ": cannot load mesh: node " + node->mName.C_Str() +
                           " names a mesh that is not there");
        append(*scene->mMeshes[node->mMeshes[k]], transform, s, out);
      }
      for (unsigned c = node->mNumChildren; c-- > 0;) stack.push_back({node->mChildren[c], transform});
    }
  }
  if (out.indices.empty()) throw ModelError(path + ": mesh has no triangles");
  if (!std::all_of(out.vertices.begin(), out.vertices.end(), [](const Eigen::Vector3f& v) { return v.allFinite(); }))
    throw ModelError(path + ": mesh has vertices that are not finite (a singular node transform?)");
  return out;
}

}  // namespace hyperdog::sim
