// The soles of a standing robot: the points of its stance links' collision
// shapes that rest on the floor in the neutral pose (where FloorObstacle
// puts the floor), and the stance they support (robot/stance.hpp).
#pragma once

#include <string>
#include <vector>

#include "collision/shapes.hpp"
#include "core/status.hpp"
#include "robot/robot_model.hpp"
#include "robot/stance.hpp"

namespace sketchmimic {

/// A shape point counts as on the floor within this height of it (m).
inline constexpr double kSoleTolerance = 0.002;

/// The stance of `settings.links` on `floor` (a plane): per link, the lowest
/// points of its shapes (a sphere's bottom, a box's or convex hull's
/// corners, a cylinder's or capsule's lowest rim or end points) within
/// kSoleTolerance of the floor in the neutral pose. kInvalidInput names the
/// link that is unknown, has no collision shape, or does not rest on the
/// floor (and how high its lowest point is).
Expected<Stance> BuildStance(const RobotModel& model, const std::vector<LinkShapes>& shapes, const Obstacle& floor,
                             const StanceSettings& settings);

/// The links but the root whose collision shapes rest on `floor` in the
/// neutral pose (a humanoid's feet): what a stance would name.
std::vector<std::string> LinksOnFloor(const RobotModel& model, const std::vector<LinkShapes>& shapes,
                                      const Obstacle& floor);

}  // namespace sketchmimic
