// FCL through its plug-in (collision/fcl_plugin.cpp, loaded on first use),
// and the overlap refinement and plane distance of our own.
#include "collision/fcl_distance.hpp"
#include "collision/gjk.hpp"
#include "core/plugin.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace sketchmimic {

struct FclGeometry {
  void* handle = nullptr;
  void (*free)(void*) noexcept = nullptr;
  ~FclGeometry() {
    if (handle) free(handle);
  }
};

namespace {

// The plug-in's entry points, resolved once.
struct FclPlugin {
  using Make = void*(const CollisionShape&) noexcept;
  using Free = void(void*) noexcept;
  using Distance = void(const void*, const Transform&, const void*, const Transform&, ShapeDistance&) noexcept;
  Status status;
  Make* make = nullptr;
  Free* free = nullptr;
  Distance* distance = nullptr;
};

const FclPlugin& Fcl() {
  static const FclPlugin plugin = [] {
    FclPlugin p;
    auto make = PluginFunction<FclPlugin::Make>("fcl", "sketchmimic_fcl_make");
    auto free = PluginFunction<FclPlugin::Free>("fcl", "sketchmimic_fcl_free");
    auto distance = PluginFunction<FclPlugin::Distance>("fcl", "sketchmimic_fcl_distance");
    if (!make.ok()) p.status = make.status();
    else if (!free.ok()) p.status = free.status();
    else if (!distance.ok()) p.status = distance.status();
    else {
      p.make = *make;
      p.free = *free;
      p.distance = *distance;
    }
    return p;
  }();
  return plugin;
}

}  // namespace

Expected<std::shared_ptr<const FclGeometry>> MakeFclGeometry(const CollisionShape& shape) {
  if (shape.kind == CollisionShape::Kind::kPlane) {
    return InvalidInput("a plane has no FCL distance geometry (use PlaneDistance)");
  }
  const FclPlugin& fcl = Fcl();
  if (!fcl.status.ok()) return fcl.status;
  auto out = std::make_shared<FclGeometry>();
  out->handle = fcl.make(shape);
  out->free = fcl.free;
  if (!out->handle) return Internal("FCL could not build the geometry of a shape");
  return std::shared_ptr<const FclGeometry>(std::move(out));
}

ShapeDistance FclDistance(const FclGeometry& a, const Transform& world_from_a, const FclGeometry& b,
                          const Transform& world_from_b) {
  ShapeDistance out;
  Fcl().distance(a.handle, world_from_a, b.handle, world_from_b, out);  // a and b exist: the plug-in is loaded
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
