// Collision proxies: a few spheres that enclose each bounded shape, fitted
// once when the collision world is built, and closed-form lower bounds on a
// point's distance to a shape. They screen pairs: two shapes whose proxies
// are farther apart than a threshold are farther apart too, so the exact
// query (FCL's GJK, collision/fcl_distance.hpp) runs only for pairs the
// proxies cannot rule out. Every distance a verdict or the optimizer uses is
// still the exact geometry's; the proxies only decide which to compute
// (cuRobo's sphere-set robot models are the idea, used here as a screen).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "collision/shapes.hpp"

namespace sketchmimic {

/// A sphere in a shape's own frame.
struct ProxySphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

struct ShapeProxy {
  /// Their union holds the shape (empty for a plane). A sphere is itself; a
  /// capsule or cylinder gets spheres along its axis; a box or convex hull is
  /// cut into slabs across its longest principal axis, each held by one
  /// sphere round the slab's vertices and edge crossings.
  std::vector<ProxySphere> spheres;
  /// Convex shapes: the face planes n . x <= d (unit n, as (n, d)), for
  /// PointLowerBound.
  std::vector<Eigen::Vector4d> planes;
};

/// The proxy of `shape`, at most `max_spheres` spheres.
ShapeProxy MakeShapeProxy(const CollisionShape& shape, int max_spheres = 12);

/// A lower bound on the signed distance from `point` (in the shape's frame)
/// to a bounded shape: exact for spheres, boxes, capsules and cylinders; for
/// a convex hull the largest face-plane distance (exact inside, at most the
/// true distance outside). -infinity for a plane (use its offset directly).
double PointLowerBound(const CollisionShape& shape, const ShapeProxy& proxy, const Eigen::Vector3d& point);

/// How far the proxy reaches beyond the shape at most, estimated on
/// `directions` directions from each sphere (m): what the screen costs in
/// extra exact queries, never in accuracy.
double ProxyOvershoot(const CollisionShape& shape, const ShapeProxy& proxy, int directions = 200);

}  // namespace sketchmimic
