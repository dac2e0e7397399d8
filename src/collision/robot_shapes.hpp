// The robot's collision shapes from its URDF geometry: <collision> elements
// (boxes, cylinders, spheres as they are, meshes as their convex hulls), or a
// link's visual geometry where it has none.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "collision/shapes.hpp"
#include "core/status.hpp"

namespace sketchmimic {

/// Loads a mesh geometry's vertices (scaled, in the mesh's own frame). The
/// loader lives in io/ (assimp); the collision core only sees vertices.
using MeshVertexLoader = std::function<Expected<std::vector<Eigen::Vector3d>>(const Geometry& mesh)>;

/// Shapes of every link that has geometry, in the link frames. A link with
/// no <collision> but a <visual> uses the visual and gets a warning line; a
/// mesh that cannot be found or loaded is an error naming the link.
Expected<std::vector<LinkShapes>> RobotCollisionShapes(const RobotModel& model, const MeshVertexLoader& load,
                                                       std::vector<std::string>* warnings);

}  // namespace sketchmimic
