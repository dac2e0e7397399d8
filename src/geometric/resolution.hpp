// How many control points a stroke needs, and why a path stays far from its
// sketch: the robot cannot get there (out of reach), or the path has too few
// control points to follow it (under-resolved).
#pragma once

#include <string>
#include <vector>

#include "collision/collision_world.hpp"
#include "robot/robot_model.hpp"
#include "sketch/parameterization.hpp"
#include "sketch/target.hpp"
#include "spline/bspline.hpp"

namespace sketchmimic {

/// The automatic count: 8 plus 6 per full turn (StrokeTurns) of the most
/// turning stroke, within [16, 64]. 16 for an arc, about 25 for three loops,
/// about 50 for a cursive word, 56 for a circle drawn 8 times round.
int AutomaticControlPoints(const std::vector<MimicTarget>& targets);
inline constexpr int kMinAutomaticControlPoints = 16;
inline constexpr int kMaxAutomaticControlPoints = 64;

/// How close inverse kinematics gets to the sketch (m, RMS over `samples`
/// parameters), started at each from the path's own configuration there.
/// With a collision world, a sample where that configuration breaks the
/// margin counts the path's own distance instead: the robot may not go there.
double ReachableRms(const RobotModel& model, const std::vector<MimicTarget>& targets,
                    const SketchParameterization& param, const JointPath& path, int samples = 60,
                    const CollisionWorld* world = nullptr);

/// A warning when the path stays far from its sketch (RMS over 2 % of the
/// sketch's extent and over 1 cm): "out of reach" where the robot cannot get
/// closer either, "under-resolved" (with a count to try) where it can while
/// keeping clear. Empty when the fit is close, and where only the collision
/// world keeps the robot from the sketch (a stroke through the floor: more
/// control points would not help; the solve's "kept clear of" warning says
/// which pair and where).
std::string ReachWarning(const RobotModel& model, const std::vector<MimicTarget>& targets,
                         const SketchParameterization& param, const JointPath& path, double geometric_mse,
                         const CollisionWorld* world = nullptr);

}  // namespace sketchmimic
