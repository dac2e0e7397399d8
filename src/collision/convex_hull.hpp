// Convex hulls of point sets (qhull): a mesh becomes the convex shape the
// distance queries use.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "collision/shapes.hpp"
#include "core/status.hpp"

namespace sketchmimic {

/// The convex hull of `points` (in some frame) as a kConvex shape with
/// identity placement. kInvalidInput when there are fewer than four points,
/// a non-finite point, or the points are flat (no volume); `what` names the
/// source in the message (e.g. "mesh 'part.stl'").
Expected<CollisionShape> ConvexHullShape(const std::vector<Eigen::Vector3d>& points, const std::string& what);

}  // namespace sketchmimic
