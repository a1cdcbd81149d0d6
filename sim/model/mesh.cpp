// Mesh files through assimp.

#include "sim/model/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "sim/model/model_error.hpp"

namespace hyperdog::sim {

TriangleMesh load_mesh(const std::string& path, const Eigen::Vector3d& scale) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                     aiProcess_GenSmoothNormals | aiProcess_PreTransformVertices);
  if (!scene || !scene->mRootNode || scene->mNumMeshes == 0)
    throw ModelError(path + ": cannot load mesh: " + importer.GetErrorString());
  TriangleMesh out;
  const Eigen::Vector3f s = scale.cast<float>();
  for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
    const aiMesh* mesh = scene->mMeshes[mi];
    const auto base = static_cast<unsigned>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      out.vertices.emplace_back(p.x * s.x(), p.y * s.y(), p.z * s.z());
      if (mesh->HasNormals()) {
        const aiVector3D& n = mesh->mNormals[v];
        // Normals transform with the inverse scale.
        out.normals.push_back(Eigen::Vector3f(n.x / s.x(), n.y / s.y(), n.z / s.z()).normalized());
      } else {
        out.normals.emplace_back(0.f, 0.f, 1.f);
      }
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      for (unsigned k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
    }
  }
  if (out.indices.empty()) throw ModelError(path + ": mesh has no triangles");
  return out;
}

}  // namespace hyperdog::sim
