// The assimp plug-in (libsketchmimic_assimp.so): the only code that sees
// assimp. It reads a mesh file's triangles into the core's TriangleMesh;
// io/mesh_loader.cpp loads it on first use and checks the result.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <exception>
#include <string>

#include "core/plugin.hpp"
#include "robot/mesh.hpp"

namespace sketchmimic {
namespace {

void AppendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, const Eigen::Vector3d& scale,
                TriangleMesh& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  aiMatrix3x3 normal_matrix(transform);
  normal_matrix.Inverse().Transpose();
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const uint32_t base = static_cast<uint32_t>(out.positions.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.positions.emplace_back(static_cast<float>(p.x * scale.x()), static_cast<float>(p.y * scale.y()),
                                 static_cast<float>(p.z * scale.z()));
      aiVector3D n = mesh.HasNormals() ? normal_matrix * mesh.mNormals[v] : aiVector3D(0, 0, 1);
      Eigen::Vector3f nf(static_cast<float>(n.x / scale.x()), static_cast<float>(n.y / scale.y()),
                         static_cast<float>(n.z / scale.z()));
      const float len = nf.norm();
      out.normals.push_back(len > 0 ? Eigen::Vector3f(nf / len) : Eigen::Vector3f(0, 0, 1));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) AppendNode(scene, *node.mChildren[c], transform, scale, out);
}

}  // namespace
}  // namespace sketchmimic

/// Every triangle of `path` scaled per axis, with per-vertex normals, into
/// out; false with assimp's words in error when it cannot be read.
SKETCHMIMIC_PLUGIN_EXPORT bool sketchmimic_read_mesh(const std::string& path, const Eigen::Vector3d& scale,
                                                     sketchmimic::TriangleMesh& out, std::string& error) noexcept {
  try {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(
        path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                  aiProcess_SortByPType | aiProcess_FindInvalidData);
    if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode) {
      error = importer.GetErrorString();
      return false;
    }
    sketchmimic::AppendNode(*scene, *scene->mRootNode, aiMatrix4x4(), scale, out);
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
}
