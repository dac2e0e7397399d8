#include "io/mesh_loader.hpp"

#include <filesystem>

#include "core/file_util.hpp"
#include "core/guard.hpp"
#include "core/plugin.hpp"

namespace sketchmimic {

Expected<TriangleMesh> LoadMesh(const std::string& path, const Eigen::Vector3d& scale) {
  return GuardApi("loading a mesh", [&]() -> Expected<TriangleMesh> {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return InvalidInput(path + ": is a directory, not a mesh file");
    if (!FileExists(path)) return NotFound(path + ": mesh file not found");
    if (!scale.allFinite()) return InvalidInput(path + ": mesh scale is not finite");
    using ReadMesh = bool(const std::string&, const Eigen::Vector3d&, TriangleMesh&, std::string&) noexcept;
    static const Expected<ReadMesh*> read = PluginFunction<ReadMesh>("assimp", "sketchmimic_read_mesh");
    if (!read.ok()) return Status(read.status().code(), path + ": " + read.status().message());
    TriangleMesh mesh;
    std::string error;
    if (!(**read)(path, scale, mesh, error)) return InvalidInput(path + ": cannot read mesh: " + error);
    if (mesh.indices.empty()) return InvalidInput(path + ": mesh has no triangles");
    for (const auto& p : mesh.positions) {
      if (!p.allFinite()) return InvalidInput(path + ": mesh has non-finite vertex coordinates");
    }
    return mesh;
  });
}

}  // namespace sketchmimic
