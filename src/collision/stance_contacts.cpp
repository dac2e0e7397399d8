#include "collision/stance_contacts.hpp"

#include <algorithm>
#include <cmath>

#include "core/text.hpp"
#include "robot/kinematics.hpp"
#include "robot/robot_data.hpp"

namespace sketchmimic {

namespace {

// Candidate lowest points of a shape, in the shape's frame, for a floor whose
// normal is `n` in that frame.
std::vector<Eigen::Vector3d> Candidates(const CollisionShape& s, const Eigen::Vector3d& n) {
  using Kind = CollisionShape::Kind;
  std::vector<Eigen::Vector3d> out;
  switch (s.kind) {
    case Kind::kSphere: out.push_back(-s.radius * n); break;
    case Kind::kBox:
      for (int k = 0; k < 8; ++k) {
        out.emplace_back((k & 1 ? 0.5 : -0.5) * s.box_size.x(), (k & 2 ? 0.5 : -0.5) * s.box_size.y(),
                         (k & 4 ? 0.5 : -0.5) * s.box_size.z());
      }
      break;
    case Kind::kConvex: out = s.vertices; break;
    case Kind::kCapsule:
      for (double z : {-0.5 * s.length, 0.5 * s.length}) out.push_back(Eigen::Vector3d(0, 0, z) - s.radius * n);
      break;
    case Kind::kCylinder:
      for (double z : {-0.5 * s.length, 0.5 * s.length}) {
        for (int k = 0; k < 16; ++k) {
          const double a = k * M_PI / 8.0;
          out.emplace_back(s.radius * std::cos(a), s.radius * std::sin(a), z);
        }
      }
      break;
    case Kind::kPlane: break;
  }
  return out;
}

// Each candidate lowest point of a link's shapes: its height above the floor
// and where it is in the world (posed `data`).
std::vector<std::pair<double, Eigen::Vector3d>> LowPoints(const Transform& world_from_link, const LinkShapes& link,
                                                          const Obstacle& floor) {
  const Eigen::Vector3d n = floor.shape.normal.normalized();
  std::vector<std::pair<double, Eigen::Vector3d>> candidates;
  for (const CollisionShape& s : link.shapes) {
    const Transform world_from_shape = world_from_link * s.frame_from_shape;
    const Eigen::Vector3d n_shape = world_from_shape.rotation.transpose() * n;
    for (const Eigen::Vector3d& c : Candidates(s, n_shape)) {
      const Eigen::Vector3d w = world_from_shape * c;
      candidates.push_back({n.dot(w) - floor.shape.offset, w});
    }
  }
  return candidates;
}

double Lowest(const std::vector<std::pair<double, Eigen::Vector3d>>& candidates) {
  double lowest = INFINITY;
  for (const auto& c : candidates) lowest = std::min(lowest, c.first);
  return lowest;
}

}  // namespace

std::vector<std::string> LinksOnFloor(const RobotModel& model, const std::vector<LinkShapes>& shapes,
                                      const Obstacle& floor) {
  std::vector<std::string> names;
  if (floor.shape.kind != CollisionShape::Kind::kPlane) return names;
  RobotData data(model);
  if (!ForwardKinematics(model, data, model.NeutralConfiguration()).ok()) return names;
  const int root = model.root_link();
  for (const LinkShapes& l : shapes) {
    if (l.link == root || l.shapes.empty()) continue;
    if (std::abs(Lowest(LowPoints(LinkPose(model, data, l.link), l, floor))) <= kSoleTolerance) {
      names.push_back(model.links()[l.link].name);
    }
  }
  return names;
}

Expected<Stance> BuildStance(const RobotModel& model, const std::vector<LinkShapes>& shapes, const Obstacle& floor,
                             const StanceSettings& settings) {
  SM_RETURN_IF_ERROR(ValidateStanceSettings(settings));
  if (settings.links.empty()) return InvalidInput("--stance names no link");
  if (floor.shape.kind != CollisionShape::Kind::kPlane) return InvalidInput("a stance needs a flat floor");
  const Eigen::Vector3d n = floor.shape.normal.normalized();
  RobotData data(model);
  SM_RETURN_IF_ERROR(ForwardKinematics(model, data, model.NeutralConfiguration()));
  std::vector<int> links;
  std::vector<StanceContact> contacts;
  std::vector<Eigen::Vector3d> points;
  for (const std::string& name : settings.links) {
    const std::optional<int> link = model.FindLink(name);
    if (!link) return InvalidInput("--stance: robot '" + model.name() + "' has no link '" + name + "'");
    const auto it = std::find_if(shapes.begin(), shapes.end(), [&](const LinkShapes& l) { return l.link == *link; });
    if (it == shapes.end() || it->shapes.empty()) {
      return InvalidInput("--stance: link '" + name + "' has no collision geometry to stand on");
    }
    const Transform world_from_link = LinkPose(model, data, *link);
    const auto candidates = LowPoints(world_from_link, *it, floor);  // (height above the floor, world point)
    const double lowest = Lowest(candidates);
    if (!(std::abs(lowest) <= kSoleTolerance)) {
      return InvalidInput("--stance: link '" + name + "' does not rest on the floor in the neutral pose (its lowest "
                          "point is " + FormatNumber(std::round(lowest * 1e4) / 10.0) + " mm from it)");
    }
    links.push_back(*link);
    const Transform link_from_world = world_from_link.Inverse();
    for (const auto& c : candidates) {
      if (c.first > lowest + kSoleTolerance) continue;
      contacts.push_back({*link, link_from_world * c.second, link_from_world.rotation * n});
      points.push_back(c.second);
    }
  }
  return MakeStance(model, settings, std::move(links), std::move(contacts), std::move(points), n);
}

}  // namespace sketchmimic
