// Signed distances between two bounded convex shapes through FCL (the only
// header of the adapter; FCL itself appears in its plug-in, fcl_plugin.cpp,
// alone).
#pragma once

#include <Eigen/Core>
#include <memory>

#include "collision/shapes.hpp"
#include "core/status.hpp"

namespace sketchmimic {

/// FCL's geometry for one shape, built once and shared between threads.
struct FclGeometry;

/// Closest points of two shapes, or their deepest points when they overlap.
struct ShapeDistance {
  double distance = 0.0;            ///< Signed: negative is the penetration depth.
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();  ///< On (or in) shape a, world frame.
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();
  /// Unit direction in which moving a (alone) increases the distance fastest:
  /// d(distance)/d(position of a) = normal and d/d(position of b) = -normal.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

/// FCL geometry for a sphere, box, cylinder or convex shape (kInvalidInput
/// for a plane: FCL 0.7 has no distance to a half-space; see PlaneDistance).
Expected<std::shared_ptr<const FclGeometry>> MakeFclGeometry(const CollisionShape& shape);

/// Signed distance of a (posed by world_from_a) and b. Thread-safe.
ShapeDistance FclDistance(const FclGeometry& a, const Transform& world_from_a, const FclGeometry& b,
                          const Transform& world_from_b);

/// An overlap's depth as the shortest translation of a that separates it from
/// b along any of a few directions: the estimate's normal, the world axes,
/// each shape's own axes and the line between their centres. Each is a true
/// separating translation, so the depth is never less than the exact one and
/// never more than the thinner shape is wide along it (MPR's own depth can be
/// several times either: 672 mm for a 0.1 m box). `estimate` (from
/// FclDistance, distance <= 0) is returned when it is shallower.
ShapeDistance RefineOverlap(const CollisionShape& a, const Transform& world_from_a, const CollisionShape& b,
                            const Transform& world_from_b, const ShapeDistance& estimate);

/// Signed distance of a bounded shape (posed by world_from_shape) to the free
/// side of a plane (normal . p >= offset): exact, from the shape's support
/// point in the direction -normal. point_b is that point projected on the plane.
ShapeDistance PlaneDistance(const CollisionShape& shape, const Transform& world_from_shape,
                            const CollisionShape& plane);

}  // namespace sketchmimic
