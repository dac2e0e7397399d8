// The distance between two bounded convex shapes that are apart, by GJK on
// their support functions (Gilbert, Johnson and Keerthi 1988; the simplex
// reduction of Ericson's "Real-Time Collision Detection", 5.1 and 9.5), with
// no allocation and no FCL. It certifies its result by the duality gap of its
// last support point, and is nearer the truth than FCL 0.7 where they differ
// (FCL overestimates some box / hull distances by up to ~2 mm:
// tests/collision/gjk_test.cpp; on the G1's hull pairs FCL was up to 18 mm
// long, its own closest points inside the hulls). CollisionWorld measures
// every pair that is apart with it; overlap and touching are left to FCL
// (FclDistance), which gives their depth.
#pragma once

#include <Eigen/Core>

#include "collision/fcl_distance.hpp"
#include "collision/shapes.hpp"

namespace sketchmimic {

/// Support point of a bounded shape in its own frame: its farthest point
/// along `direction` (the origin for a zero direction on a round shape).
Eigen::Vector3d ShapeSupport(const CollisionShape& shape, const Eigen::Vector3d& direction);

/// The closest points of a and b (posed) when they are apart by more than
/// `min_distance`: true and `out` filled (normal along point_a - point_b; the
/// distance to 1e-10 relative, or, where rounding stalls GJK first, its
/// certified lower bound, which the witness points exceed by the gap). False
/// when they overlap, touch or come within `min_distance`: the caller asks
/// FCL then.
bool GjkDistance(const CollisionShape& a, const Transform& world_from_a, const CollisionShape& b,
                 const Transform& world_from_b, ShapeDistance* out, double min_distance = 1e-6);

}  // namespace sketchmimic
