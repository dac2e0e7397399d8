// Loading triangle meshes (STL, DAE, OBJ, ...) through assimp, in its plug-in
// (io/assimp_plugin.cpp, loaded on the first mesh).
#pragma once

#include <string>

#include "core/status.hpp"
#include "robot/mesh.hpp"

namespace sketchmimic {

/// Loads every triangle of a mesh file, scaled per axis, with per-vertex
/// normals, in the file's own frame (COLLADA files' up-axis is honoured).
/// Errors name the file and what assimp reported.
Expected<TriangleMesh> LoadMesh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace sketchmimic
