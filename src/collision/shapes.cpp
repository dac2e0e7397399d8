#include "collision/shapes.hpp"

#include <algorithm>
#include <limits>

namespace sketchmimic {

double CollisionShape::BoundingRadius() const {
  switch (kind) {
    case Kind::kSphere:
      return radius;
    case Kind::kBox:
      return 0.5 * box_size.norm();
    case Kind::kCylinder:
      return std::hypot(radius, 0.5 * length);
    case Kind::kCapsule:
      return radius + 0.5 * length;
    case Kind::kConvex: {
      double r = 0.0;
      for (const Eigen::Vector3d& v : vertices) r = std::max(r, v.norm());
      return r;
    }
    case Kind::kPlane:
      break;
  }
  return std::numeric_limits<double>::infinity();
}

const char* ShapeKindName(CollisionShape::Kind kind) {
  switch (kind) {
    case CollisionShape::Kind::kSphere: return "sphere";
    case CollisionShape::Kind::kBox: return "box";
    case CollisionShape::Kind::kCylinder: return "cylinder";
    case CollisionShape::Kind::kCapsule: return "capsule";
    case CollisionShape::Kind::kConvex: return "mesh";
    case CollisionShape::Kind::kPlane: return "plane";
  }
  return "?";
}

}  // namespace sketchmimic
