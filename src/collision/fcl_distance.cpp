// The only file that sees FCL.
#include "collision/fcl_distance.hpp"
#include "collision/gjk.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>
#include <limits>
#include <vector>

namespace sketchmimic {

struct FclGeometry {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
};

namespace {

fcl::Transform3d ToFcl(const Transform& t) {
  fcl::Transform3d out = fcl::Transform3d::Identity();
  out.linear() = t.rotation;
  out.translation() = t.translation;
  return out;
}

}  // namespace

Expected<std::shared_ptr<const FclGeometry>> MakeFclGeometry(const CollisionShape& shape) {
  using Kind = CollisionShape::Kind;
  auto out = std::make_shared<FclGeometry>();
  switch (shape.kind) {
    case Kind::kSphere:
      out->geometry = std::make_shared<fcl::Sphered>(shape.radius);
      break;
    case Kind::kBox:
      out->geometry = std::make_shared<fcl::Boxd>(shape.box_size);
      break;
    case Kind::kCylinder:
      out->geometry = std::make_shared<fcl::Cylinderd>(shape.radius, shape.length);
      break;
    case Kind::kCapsule:
      out->geometry = std::make_shared<fcl::Capsuled>(shape.radius, shape.length);
      break;
    case Kind::kConvex: {
      auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(shape.vertices.begin(), shape.vertices.end());
      auto faces = std::make_shared<std::vector<int>>(shape.faces);
      const int num_faces = static_cast<int>(shape.faces.size() / 4);
      out->geometry = std::make_shared<fcl::Convexd>(vertices, num_faces, faces);
      break;
    }
    case Kind::kPlane:
      return InvalidInput("a plane has no FCL distance geometry (use PlaneDistance)");
  }
  out->geometry->computeLocalAABB();
  return std::shared_ptr<const FclGeometry>(std::move(out));
}

ShapeDistance FclDistance(const FclGeometry& a, const Transform& world_from_a, const FclGeometry& b,
                          const Transform& world_from_b) {
  const fcl::Transform3d ta = ToFcl(world_from_a), tb = ToFcl(world_from_b);
  // Apart: GJK's distance and closest points. FCL's signed distance (EPA) is
  // not used for overlaps: on touching hulls it trips an assertion inside
  // libfcl 0.7; the contact query (MPR) gives depth and normal robustly.
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.enable_signed_distance = false;
  request.distance_tolerance = 1e-10;
  request.gjk_solver_type = fcl::GST_INDEP;
  fcl::DistanceResultd result;
  fcl::distance(a.geometry.get(), ta, b.geometry.get(), tb, request, result);
  ShapeDistance out;
  if (result.min_distance > 0) {
    out.distance = result.min_distance;
    out.point_a = result.nearest_points[0];
    out.point_b = result.nearest_points[1];
    Eigen::Vector3d direction = out.point_a - out.point_b;
    if (direction.norm() < 1e-12) direction = world_from_a.translation - world_from_b.translation;
    out.normal = direction.norm() < 1e-12 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(direction.normalized());
    return out;
  }
  fcl::CollisionRequestd contact_request(1, true);
  contact_request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::CollisionResultd contacts;
  fcl::collide(a.geometry.get(), ta, b.geometry.get(), tb, contact_request, contacts);
  out.distance = 0.0;
  out.point_a = out.point_b = 0.5 * (world_from_a.translation + world_from_b.translation);
  Eigen::Vector3d direction = world_from_a.translation - world_from_b.translation;
  out.normal = direction.norm() < 1e-12 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(direction.normalized());
  if (contacts.numContacts() > 0) {
    const fcl::Contactd& c = contacts.getContact(0);
    // c.normal points from a to b: a gets out by moving against it.
    out.distance = -c.penetration_depth;
    out.normal = -c.normal.normalized();
    out.point_a = c.pos + 0.5 * c.penetration_depth * c.normal;
    out.point_b = c.pos - 0.5 * c.penetration_depth * c.normal;
  }
  return out;
}

ShapeDistance RefineOverlap(const CollisionShape& a, const Transform& world_from_a, const CollisionShape& b,
                            const Transform& world_from_b, const ShapeDistance& estimate) {
  if (estimate.distance > 0.0) return estimate;
  ShapeDistance best = estimate;
  // MPR found no contact where GJK found no gap: the depth is not known yet.
  double best_depth = estimate.distance < 0.0 ? -estimate.distance : std::numeric_limits<double>::infinity();
  // Support point in world direction u of a posed shape.
  const auto support = [](const CollisionShape& shape, const Transform& pose, const Eigen::Vector3d& u) {
    return Eigen::Vector3d(pose * ShapeSupport(shape, pose.rotation.transpose() * u));
  };
  std::vector<Eigen::Vector3d> directions = {estimate.normal, world_from_a.translation - world_from_b.translation};
  for (int axis = 0; axis < 3; ++axis) {
    directions.push_back(Eigen::Vector3d::Unit(axis));
    directions.push_back(world_from_a.rotation.col(axis));
    directions.push_back(world_from_b.rotation.col(axis));
  }
  for (Eigen::Vector3d u : directions) {
    if (!(u.norm() > 1e-12)) continue;
    u.normalize();
    for (const double sign : {1.0, -1.0}) {
      const Eigen::Vector3d dir = sign * u;
      // Moving a by depth along dir puts its lowest point (along dir) past b's highest.
      const Eigen::Vector3d deepest_a = support(a, world_from_a, -dir), farthest_b = support(b, world_from_b, dir);
      const double depth = std::max(0.0, dir.dot(farthest_b - deepest_a));
      if (depth < best_depth) {
        best_depth = depth;
        best.distance = -depth;
        best.normal = dir;
        best.point_a = deepest_a;
        best.point_b = deepest_a + depth * dir;
      }
    }
  }
  return best;
}

ShapeDistance PlaneDistance(const CollisionShape& shape, const Transform& world_from_shape,
                            const CollisionShape& plane) {
  const Eigen::Vector3d local_dir = world_from_shape.rotation.transpose() * (-plane.normal);
  ShapeDistance out;
  out.point_a = world_from_shape * ShapeSupport(shape, local_dir);
  out.distance = plane.normal.dot(out.point_a) - plane.offset;
  out.point_b = out.point_a - out.distance * plane.normal;
  out.normal = plane.normal;
  return out;
}

}  // namespace sketchmimic
