// The FCL plug-in (libsketchmimic_fcl.so): the only code that sees FCL.
// Geometry for a shape, and the distance or (MPR) overlap of two posed
// shapes; collision/fcl_distance.cpp loads it on first use.
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <exception>
#include <memory>
#include <vector>

#include "collision/fcl_distance.hpp"
#include "core/plugin.hpp"

namespace {

using sketchmimic::CollisionShape;
using sketchmimic::ShapeDistance;
using sketchmimic::Transform;

fcl::Transform3d ToFcl(const Transform& t) {
  fcl::Transform3d out = fcl::Transform3d::Identity();
  out.linear() = t.rotation;
  out.translation() = t.translation;
  return out;
}

struct Geometry {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
};

}  // namespace

/// FCL's geometry of a sphere, box, cylinder, capsule or convex shape (null
/// for anything else, or if FCL threw); free it with sketchmimic_fcl_free.
SKETCHMIMIC_PLUGIN_EXPORT void* sketchmimic_fcl_make(const CollisionShape& shape) noexcept {
  try {
    using Kind = CollisionShape::Kind;
    auto out = std::make_unique<Geometry>();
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
      default:
        return nullptr;
    }
    out->geometry->computeLocalAABB();
    return out.release();
  } catch (const std::exception&) {
    return nullptr;
  }
}

SKETCHMIMIC_PLUGIN_EXPORT void sketchmimic_fcl_free(void* geometry) noexcept { delete static_cast<Geometry*>(geometry); }

/// The closest points of a and b apart, or MPR's contact where they overlap
/// (see FclDistance). Thread-safe.
SKETCHMIMIC_PLUGIN_EXPORT void sketchmimic_fcl_distance(const void* geometry_a, const Transform& world_from_a,
                                                        const void* geometry_b, const Transform& world_from_b,
                                                        ShapeDistance& out) noexcept {
  const Geometry& a = *static_cast<const Geometry*>(geometry_a);
  const Geometry& b = *static_cast<const Geometry*>(geometry_b);
  try {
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
  out = ShapeDistance();
  if (result.min_distance > 0) {
    out.distance = result.min_distance;
    out.point_a = result.nearest_points[0];
    out.point_b = result.nearest_points[1];
    Eigen::Vector3d direction = out.point_a - out.point_b;
    if (direction.norm() < 1e-12) direction = world_from_a.translation - world_from_b.translation;
    out.normal = direction.norm() < 1e-12 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(direction.normalized());
    return;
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
  } catch (const std::exception&) {  // FCL gave up: touching, as far as we know (the refinement takes over)
    out = ShapeDistance();
    out.point_a = out.point_b = 0.5 * (world_from_a.translation + world_from_b.translation);
  }
}
