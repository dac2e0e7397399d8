#include "io/mesh_loader.hpp"

#include <filesystem>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "core/guard.hpp"
#include "core/file_util.hpp"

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

Expected<TriangleMesh> LoadMesh(const std::string& path, const Eigen::Vector3d& scale) {
  return GuardApi("loading a mesh", [&]() -> Expected<TriangleMesh> {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return InvalidInput(path + ": is a directory, not a mesh file");
    if (!FileExists(path)) return NotFound(path + ": mesh file not found");
    if (!scale.allFinite()) return InvalidInput(path + ": mesh scale is not finite");
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(
        path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                  aiProcess_SortByPType | aiProcess_FindInvalidData);
    if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode) {
      return InvalidInput(path + ": cannot read mesh: " + importer.GetErrorString());
    }
    TriangleMesh mesh;
    AppendNode(*scene, *scene->mRootNode, aiMatrix4x4(), scale, mesh);
    if (mesh.indices.empty()) return InvalidInput(path + ": mesh has no triangles");
    for (const auto& p : mesh.positions) {
      if (!p.allFinite()) return InvalidInput(path + ": mesh has non-finite vertex coordinates");
    }
    return mesh;
  });
}

}  // namespace sketchmimic
