// Triangle meshes for drawing and picking: plain data, no GL.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "robot/robot_model.hpp"

namespace sketchmimic {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;   ///< One per position.
  std::vector<uint32_t> indices;          ///< Three per triangle.

  size_t num_triangles() const { return indices.size() / 3; }
  /// Axis-aligned bounds (min, max); zero box for an empty mesh.
  std::pair<Eigen::Vector3f, Eigen::Vector3f> Bounds() const;
};

/// Primitive shapes centred on their frame origin (cylinder along z), as URDF defines them.
TriangleMesh MakeBoxMesh(const Eigen::Vector3d& size);
TriangleMesh MakeCylinderMesh(double radius, double length, int segments = 32);
TriangleMesh MakeSphereMesh(double radius, int rings = 16, int segments = 32);

/// Mesh for a primitive Geometry (box, cylinder, sphere); empty for kMesh.
TriangleMesh MakePrimitiveMesh(const Geometry& geometry);

/// Closest intersection of the ray origin + t * direction (t > 0) with the
/// mesh's triangles transformed by `pose` (Moller-Trumbore). Returns t.
std::optional<double> IntersectRay(const TriangleMesh& mesh, const Transform& pose, const Eigen::Vector3d& origin,
                                   const Eigen::Vector3d& direction);

}  // namespace sketchmimic
